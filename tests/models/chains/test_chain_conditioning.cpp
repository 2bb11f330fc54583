// @file test_chain_conditioning.cpp: the conditioning estimate of the generated routines on
// N-link planar pendulum chains (format v2, dense M(q); tests/models/chains/pendulum_chains.cmake
// writes the models, N = 4, 12, 20, 30), at random typical states, against the 80-digit truth.
//
// Issue 20, finding 7: the estimate's M factor was 1 / det(H) = prod M_ii / D_i (H = diag(M)^-1/2
// M diag(M)^-1/2), a product of N pivot ratios that grows exponentially with the chain's length
// while cond(H) does not: a 20-link chain at cond(H) ~ 500 was `degenerate` at a third of its
// states in double, and float never answered `ok` from 12 links up. The factor is now
// kappa_M = |H|_F tr(H^-1), with cond2(H) <= kappa_M <= N^1.5 cond2(H) (docs/theory.md, "Format
// v2 (dense M)").
//
// A state (every other one nearly straight with a heavy tip, see random_state): angles uniform in
// [-pi, pi), masses and lengths uniform in [1/2, 2], rates uniform in [-1, 1] with the sign that
// approaches the wall, d the tip's x (so phi = 0), every value rounded to the precision run; the
// truth is computed from the rounded values, exactly converted. With no
// bilateral rows the strategy's part of the conditioning is 1 (d = nr = 1), so the routine's
// conditioning is kappa_M as computed. Per state, from H at 80 digits (M_ij = (sum_{p >=
// max(i,j)} m_p) l_i l_j cos(th_i - th_j)):
//   - the exact kappa_M within [1, N^1.5] of cond2(H) (the derivation's bounds);
//   - the status band of test_hard_cases.cpp with x = N kappa_M eps: degenerate where x >= 4,
//     ok where x <= 1/4 with the returned conditioning within a factor 2 of kappa_M, where its
//     rounding error, 2 N (N + 1) cond(H) u relative to first order, is <= 1/2;
//   - an ok result within the v2 bound of test_hard_cases.cpp: |v - v_ref|_M / |v0|_M <=
//     16 N cond(H) kappa_v1 u with kappa_v1 = 2 for no bilateral rows, v_ref the exact impact
//     v0 - 2 gamma0 M^-1 b / (b^T M^-1 b) at 80 digits.
// IMPACTGEN_CHAIN_STATES=<k> runs k times as many states; IMPACTGEN_TEST_VERBOSE=1 prints the
// counts and the worst ratios.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "impactgen/reference/state_file.hpp"  // exact_value_of
#include "jacobi_eigen.hpp"
#include "pendulum_chain_12.hpp"
#include "pendulum_chain_20.hpp"
#include "pendulum_chain_30.hpp"
#include "pendulum_chain_4.hpp"
#include "seeds.hpp"

namespace {

using GiNaC::numeric;
using impactgen::ImpactStatus;
using impactgen_hard::JacobiMatrix;

constexpr int kDigits = 80;
constexpr double kBand = 4;  // degenerate for x >= 4, ok for x <= 1/4 (test_hard_cases.cpp)
constexpr double kC = 16;    // tol = kC n kappa u (test_hard_cases.cpp)

// One state of an N-link chain, in the precision it is run in (stored as double: exact).
struct ChainState {
  std::vector<double> q, v0, masses, lengths;
  double d = 0;
};

// how many times the default number of states (IMPACTGEN_CHAIN_STATES, default 1)
int state_multiplier() {
  const char* text = std::getenv("IMPACTGEN_CHAIN_STATES");
  const int k = text ? std::atoi(text) : 1;
  return k > 0 ? k : 1;
}

bool verbose() { return std::getenv("IMPACTGEN_TEST_VERBOSE") != nullptr; }

// A random state of an N-link chain, every value rounded to Scalar: typical (angles uniform in
// [-pi, pi)) or nearly straight (angles th0 + bend r_i, r_i uniform in [-1, 1], bend = 10^-U(0, 4),
// and the tip's mass 10^U(0, 6) times the others': H tends to the all-ones matrix, cond(H) to
// infinity), so that the status band's both sides are reached.
template <typename Scalar>
ChainState random_state(std::size_t n, bool nearly_straight, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi), size(0.5, 2.0),
      rate(-1.0, 1.0), exponent(0.0, 1.0);
  auto rounded = [](double x) { return static_cast<double>(static_cast<Scalar>(x)); };
  const double th0 = angle(rng), bend = std::pow(10.0, -4 * exponent(rng));
  const double tip_mass_ratio = std::pow(10.0, 6 * exponent(rng));
  ChainState s;
  for (std::size_t i = 0; i < n; ++i) {
    s.q.push_back(rounded(nearly_straight ? th0 + bend * rate(rng) : angle(rng)));
    const double m = size(rng);
    s.masses.push_back(rounded(nearly_straight && i + 1 == n ? tip_mass_ratio * m : m));
    s.lengths.push_back(rounded(size(rng)));
    s.v0.push_back(rounded(rate(rng)));
  }
  double gamma0 = 0, tip = 0;  // gamma0 = -sum l_i cos(th_i) v_i
  for (std::size_t i = 0; i < n; ++i) {
    gamma0 -= s.lengths[i] * std::cos(s.q[i]) * s.v0[i];
    tip += s.lengths[i] * std::sin(s.q[i]);
  }
  if (gamma0 > 0)
    for (double& v : s.v0) v = -v;
  s.d = rounded(tip);
  return s;
}

// the exact value of x at kDigits digits
numeric exact(double x) { return impactgen::exact_value_of(x); }

// M(q) of the chain at kDigits digits
JacobiMatrix chain_mass_matrix(const ChainState& s) {
  const std::size_t n = s.q.size();
  std::vector<numeric> below(n + 1, 0);  // below[i] = sum_{p >= i} m_p
  for (std::size_t i = n; i-- > 0;) below[i] = below[i + 1] + exact(s.masses[i]);
  JacobiMatrix M(n, std::vector<numeric>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      M[i][j] =
          GiNaC::ex_to<numeric>((below[std::max(i, j)] * exact(s.lengths[i]) * exact(s.lengths[j]) *
                                 GiNaC::cos(exact(s.q[i]) - exact(s.q[j])))
                                    .evalf());
  return M;
}

// |v - v_ref|_M / |v0|_M with v_ref the exact elastic impact, at kDigits digits
double relative_error(const ChainState& s, const JacobiMatrix& M, const std::vector<double>& v) {
  const std::size_t n = s.q.size();
  // y = M^-1 b by Gaussian elimination without pivoting (M is positive definite)
  JacobiMatrix a = M;
  std::vector<numeric> b(n), y(n);
  for (std::size_t i = 0; i < n; ++i)
    b[i] = GiNaC::ex_to<numeric>((-exact(s.lengths[i]) * GiNaC::cos(exact(s.q[i]))).evalf());
  y = b;
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t r = p + 1; r < n; ++r) {
      const numeric factor = a[r][p] / a[p][p];
      for (std::size_t c = p; c < n; ++c) a[r][c] -= factor * a[p][c];
      y[r] -= factor * y[p];
    }
  for (std::size_t p = n; p-- > 0;) {
    for (std::size_t c = p + 1; c < n; ++c) y[p] -= a[p][c] * y[c];
    y[p] /= a[p][p];
  }
  numeric gamma0 = 0, bmb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    gamma0 += b[i] * exact(s.v0[i]);
    bmb += b[i] * y[i];
  }
  std::vector<numeric> dv(n);
  for (std::size_t i = 0; i < n; ++i)
    dv[i] = exact(v[i]) - (exact(s.v0[i]) - 2 * gamma0 / bmb * y[i]);
  numeric err2 = 0, norm2 = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      err2 += M[i][j] * dv[i] * dv[j];
      norm2 += M[i][j] * exact(s.v0[i]) * exact(s.v0[j]);
    }
  return std::sqrt(err2.to_double() / norm2.to_double());
}

// the model's Parameters from values in model-file order (m1..mN, l1..lN, d)
template <typename Params, typename Scalar, std::size_t... I>
Params parameters_from(const std::vector<Scalar>& values, std::index_sequence<I...>) {
  return Params{values[I]...};
}

// What the generated routine returned.
struct Run {
  ImpactStatus status = ImpactStatus::degenerate;
  std::vector<double> v;
  double conditioning = 0;
};

template <typename Model, typename Scalar>
Run run_generated(const ChainState& s) {
  std::vector<Scalar> values;
  for (double m : s.masses) values.push_back(static_cast<Scalar>(m));
  for (double l : s.lengths) values.push_back(static_cast<Scalar>(l));
  values.push_back(static_cast<Scalar>(s.d));
  const auto params = parameters_from<typename Model::template Parameters<Scalar>>(
      values, std::make_index_sequence<Model::kNumParameters>{});
  std::vector<Scalar> q(s.q.begin(), s.q.end()), v0(s.v0.begin(), s.v0.end());
  typename Model::template ImpactResult<Scalar> out;
  Run r;
  r.status = Model::impact(std::size_t{0}, q.data(), v0.data(), params, &out);
  if (r.status == ImpactStatus::ok) {
    r.v.assign(out.velocities_after.begin(), out.velocities_after.end());
    r.conditioning = static_cast<double>(out.conditioning());
  }
  return r;
}

// Runs `states` random states of Model in Scalar and checks them (see the file comment).
template <typename Model, typename Scalar>
void check_chain(int states) {
  const std::size_t n = Model::kNumCoordinates;
  const double eps = std::numeric_limits<Scalar>::epsilon();
  const double u = eps / 2, spread = std::pow(static_cast<double>(n), 1.5);
  std::mt19937_64 rng(impactgen_test::name_seed(std::string(Model::kName) + "/" +
                                                (sizeof(Scalar) == 4 ? "float" : "double")));
  int ok = 0, degenerate = 0, must_be_degenerate = 0, must_be_ok = 0;
  double worst_kappa_ratio = 0, worst_returned_ratio = 0, worst_error = 0, max_cond = 0;
  for (int k = 0; k < states * state_multiplier(); ++k) {
    const ChainState s = random_state<Scalar>(n, k % 2 == 1, rng);
    const JacobiMatrix M = chain_mass_matrix(s);
    const impactgen_hard::ScaledMassConditioning truth =
        impactgen_hard::scaled_mass_conditioning(M, kDigits);
    ASSERT_TRUE(std::isfinite(truth.cond_h)) << "state " << k;
    max_cond = std::max(max_cond, truth.cond_h);
    // (both rounded to double once: 2 eps apart at most)
    EXPECT_GE(truth.kappa, truth.cond_h * (1 - 2 * std::numeric_limits<double>::epsilon()));
    EXPECT_LE(truth.kappa, spread * truth.cond_h);
    worst_kappa_ratio = std::max(worst_kappa_ratio, truth.kappa / truth.cond_h);
    const Run r = run_generated<Model, Scalar>(s);
    const double x = static_cast<double>(n) * truth.kappa * eps;
    std::ostringstream where;
    where << Model::kName << " state " << k << ": cond(H) " << truth.cond_h << ", kappa_M "
          << truth.kappa << ", x " << x;
    ok += r.status == ImpactStatus::ok;
    degenerate += r.status == ImpactStatus::degenerate;
    // the computed kappa_M is within a factor 1 +- 2 n (n + 1) cond(H) u of the exact one to
    // first order (docs/theory.md): ok and a factor 2 are demanded where that is <= 1/2
    const bool accurate = 2.0 * n * (n + 1) * truth.cond_h * u <= 0.5;
    if (x >= kBand) {
      ++must_be_degenerate;
      EXPECT_EQ(r.status, ImpactStatus::degenerate) << where.str();
    } else if (x <= 1 / kBand && accurate) {
      ++must_be_ok;
      ASSERT_EQ(r.status, ImpactStatus::ok) << where.str();
      EXPECT_LE(r.conditioning, 2 * truth.kappa) << where.str();
      EXPECT_GE(r.conditioning, truth.kappa / 2) << where.str();
    }
    if (r.status != ImpactStatus::ok) continue;
    worst_returned_ratio = std::max(worst_returned_ratio, r.conditioning / truth.cond_h);
    const double error = relative_error(s, M, r.v);
    const double tol = kC * static_cast<double>(n) * truth.cond_h * 2 * u;
    EXPECT_LE(error, tol) << where.str();
    worst_error = std::max(worst_error, error / tol);
  }
  if (verbose())
    std::printf(
        "  %-18s %-6s %d ok (%d demanded), %d degenerate (%d demanded); max cond(H) %.3g, "
        "kappa_M / cond(H) <= %.3g, returned / cond(H) <= %.3g, err / tol <= %.3g\n",
        Model::kName, sizeof(Scalar) == 4 ? "float" : "double", ok, must_be_ok, degenerate,
        must_be_degenerate, max_cond, worst_kappa_ratio, worst_returned_ratio, worst_error);
}

TEST(ChainConditioning, FourLinks) {
  check_chain<pendulum_chain_4::Model, double>(200);
  check_chain<pendulum_chain_4::Model, float>(200);
}

TEST(ChainConditioning, TwelveLinks) {
  check_chain<pendulum_chain_12::Model, double>(60);
  check_chain<pendulum_chain_12::Model, float>(60);
}

TEST(ChainConditioning, TwentyLinks) {
  check_chain<pendulum_chain_20::Model, double>(40);
  check_chain<pendulum_chain_20::Model, float>(40);
}

// double only: the 30-link header is the slowest to compile, and float's threshold is reached
// already by the shorter chains
TEST(ChainConditioning, ThirtyLinks) { check_chain<pendulum_chain_30::Model, double>(12); }

}  // namespace
