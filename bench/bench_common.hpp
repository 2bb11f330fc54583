// @file bench_common.hpp: the machinery of impactgen_bench, Google Benchmark timings of every way
// impactgen computes an impact (one translation unit per model, bench_model.cpp.in; main and the
// generation timings in bench_main.cpp).
//
// For every example model (models/*.toml; CMake writes one bench_model_<stem>.cpp each):
//   impact/<model>/<first contact>/<method>/<scalar>   one-contact impact, time per impact
//     generated_cofactor, generated_qr   the generated routine of each strategy
//     generic_qr_dynamic, generic_qr_fixed   impactgen::generic_impact on Eigen objects of
//                                         dynamic / fixed sizes
//     dense_kkt_lu                        impactgen::kkt_impact (equilibrated FullPivLU)
//     dense_kkt_partial_lu                the plain (n + k + 1) KKT matrix, PartialPivLU
//     model_data                          only the evaluation of C, b, masses into Eigen objects
//                                         (part of every generic_* and dense_* time)
//   set/<model>/<set>/<method>/<scalar>   impact sets ([impacts]), the two-phase law
//     generated_cofactor, generated_qr    the generated set routine (enumeration)
//     generic_lemke                       impactgen::multi_contact_impact (Lemke)
//     law_enumeration, law_lemke          the law alone on the same data (D, q1, R, u_free):
//                                         impactgen::two_phase_law vs two solve_lcp calls
//     sympy                               the peer: the paper's closed form from sympy (cse,
//                                         ccode; bench/sympy_closed_form.py), velocities only,
//                                         checked once against the default routine first
//   generate/<model>/<strategy>           load_model + build_symbolic_model + emit_header, with
//                                         the op counts of the header as counters
// The generic and dense paths are timed from the same inputs as the generated routine (q, t,
// v0, parameters): they include the evaluation of C, b, the masses and dphi/dt by the generated
// routines, which model_data times alone. Each benchmark cycles through kStates admissible
// states (positions on the constraint manifold with the contact(s) closed, velocities
// admissible, C v + c = 0, and approaching), the same for every method.
#pragma once

#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "impactgen/generic_impact.hpp"
#include "impactgen/lcp_solver.hpp"
#include "impactgen/multi_contact.hpp"
#include "impactgen/small_lcp.hpp"
#include "running_error.hpp"  // tests/support: the peer check

namespace impactgen_bench {

constexpr std::size_t kStates = 16;  // admissible states per benchmark, cycled through
constexpr double kTime = 0.25;       // t of every state (models with moving constraints)

using Eigen::Dynamic;

// ---------------------------------------------------------------------------------------------
// Uniform calls: routines take t after q only when the model uses time.

// f(q, t, rest...) or f(q, rest...)
template <class M, class F, class S, class... A>
decltype(auto) at(F&& f, const S* q, S t, A&&... rest) {
  if constexpr (M::kUsesTime) {
    return f(q, t, std::forward<A>(rest)...);
  } else {
    (void)t;
    return f(q, std::forward<A>(rest)...);
  }
}

template <std::size_t N>
struct State {
  std::array<double, N> q{}, v0{};
  double t = kTime;
};

// a state converted to scalar S
template <class S, std::size_t N>
struct StateAs {
  std::array<S, N> q{}, v0{};
  S t{};
};

template <class S, std::size_t N>
std::vector<StateAs<S, N>> convert(const std::vector<State<N>>& states) {
  std::vector<StateAs<S, N>> out(states.size());
  for (std::size_t s = 0; s < states.size(); ++s) {
    for (std::size_t i = 0; i < N; ++i) {
      out[s].q[i] = static_cast<S>(states[s].q[i]);
      out[s].v0[i] = static_cast<S>(states[s].v0[i]);
    }
    out[s].t = static_cast<S>(states[s].t);
  }
  return out;
}

// The numeric data of the generic paths: G = C (all bilateral rows), b, masses, v0 and
// gamma_offset = dphi/dt; Eigen objects of fixed (NE, KE) or dynamic sizes.
template <class S, int NE, int KE>
struct Data {
  Eigen::Matrix<S, KE, NE> G;
  Eigen::Matrix<S, NE, 1> b, masses, v0;
  S offset{};
};

template <class M, int NE, int KE, class S>
Data<S, NE, KE> model_data(std::size_t contact, const StateAs<S, M::kNumCoordinates>& s,
                           const typename M::template Parameters<S>& p) {
  constexpr std::size_t n = M::kNumCoordinates, k = M::kNumBilateralRows;
  const auto c = static_cast<typename M::Contact>(contact);
  Data<S, NE, KE> d;
  std::array<S, k * n + 1> rows{};
  at<M>([](auto... x) { M::bilateral_rows(x...); }, s.q.data(), s.t, p, rows.data());
  d.G.resize(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(n));
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t i = 0; i < n; ++i)
      d.G(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i)) = rows[a * n + i];
  d.b.resize(static_cast<Eigen::Index>(n));
  at<M>([c](auto... x) { M::contact_jacobian(c, x...); }, s.q.data(), s.t, p, d.b.data());
  d.masses.resize(static_cast<Eigen::Index>(n));
  M::masses(p, d.masses.data());
  d.v0 = Eigen::Map<const Eigen::Matrix<S, NE, 1>>(s.v0.data(), static_cast<Eigen::Index>(n));
  d.offset = at<M>([c](auto... x) { return M::contact_offset(c, x...); }, s.q.data(), s.t, p);
  return d;
}

// the impact through the plain KKT matrix [[M, G^T, b], [G, 0, 0], [b^T, 0, 0]] and
// PartialPivLU: (v - v0, lambda, mu) = K^-1 (0, 0, -2 gamma0); v0 when not approaching
// (bench_support.cpp, for float and double)
template <class S>
Eigen::Matrix<S, Dynamic, 1> plain_kkt_partial_lu(const Data<S, Dynamic, Dynamic>& d);
extern template Eigen::VectorXf plain_kkt_partial_lu(const Data<float, Dynamic, Dynamic>&);
extern template Eigen::VectorXd plain_kkt_partial_lu(const Data<double, Dynamic, Dynamic>&);

// ---------------------------------------------------------------------------------------------
// Admissible states.

// Geometry of a set of closed contacts at one state (double, dynamic sizes).
struct Geometry {
  Eigen::MatrixXd C;   // bilateral rows (r x n)
  Eigen::VectorXd c;   // their offsets: admissible velocities satisfy C v + c = 0
  Eigen::MatrixXd B;   // contact gradients (p x n)
  Eigen::VectorXd b0;  // dphi_j/dt
  Eigen::VectorXd masses;
  Eigen::VectorXd e;  // restitutions
};

// Dynamic-size numerics, compiled once in bench_support.cpp (they are costly to instantiate).

// the minimum-norm least-squares solution x of A x = b (complete orthogonal decomposition)
Eigen::VectorXd min_norm_solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b);

// sigma_max / sigma_min of A (rows <= columns), +inf when rank deficient
double condition_number(const Eigen::MatrixXd& A);

// The data of the two-phase law (theory.md section 3) from the geometry and v0: with
// P = M^-1 - M^-1 C^T a^+ C M^-1, R_j = -P b_j (columns of R), D = B P B^T, u_free (v0 made to
// satisfy C v + c = 0), q1 = B u_free + b0, gamma0 = B v0 + b0.
struct LawMatrices {
  Eigen::MatrixXd R, D;
  Eigen::VectorXd u_free, q1, gamma0;
};
LawMatrices law_matrices(const Geometry& g, const Eigen::VectorXd& v0);

// The two-phase law with Lemke's method (solve_lcp) for both LCPs, on row-major D (p x p),
// R (p x n), q1, e, u_free; the velocities after as two_phase_law forms them (empty when an LCP
// fails) and the pivots of both LCPs.
struct LemkeLaw {
  Eigen::VectorXd v;
  int iterations = 0;
};
LemkeLaw lemke_law(const double* D, const double* R, const double* q1, const double* e,
                   const double* u_free, std::size_t n, std::size_t p);

// the models whose states could not close the contact (see admissible_states)
std::vector<std::string>& open_contact_models();

// "model: reason" of every model whose sympy peer is unavailable (its header says why)
std::vector<std::string>& sympy_unavailable_models();

// true when impactgen's default strategy (auto) is qr for this many bilateral rows
// (impactgen::resolve_strategy, so that the bench follows the generator's rule)
bool default_is_qr(std::size_t bilateral_rows);

template <class M>
Geometry geometry(const std::vector<std::size_t>& contacts, const double* q, double t) {
  constexpr std::size_t n = M::kNumCoordinates, r = M::kNumBilateralRows;
  const typename M::template Parameters<double> p{};
  Geometry g;
  std::array<double, r * n + 1> rows{};
  std::array<double, r + 1> offsets{};
  at<M>([](auto... x) { M::bilateral_rows(x...); }, q, t, p, rows.data());
  at<M>([](auto... x) { M::bilateral_offsets(x...); }, q, t, p, offsets.data());
  g.C.resize(r, n);  // element loops: Eigen::Map copies of the r = 0 case trip -Warray-bounds
  g.c.resize(r);
  for (std::size_t a = 0; a < r; ++a) {
    g.c(static_cast<Eigen::Index>(a)) = offsets[a];
    for (std::size_t i = 0; i < n; ++i)
      g.C(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i)) = rows[a * n + i];
  }
  const auto p_count = static_cast<Eigen::Index>(contacts.size());
  g.B.resize(p_count, n);
  g.b0.resize(p_count);
  g.e.resize(p_count);
  for (Eigen::Index j = 0; j < p_count; ++j) {
    const auto c = static_cast<typename M::Contact>(contacts[static_cast<std::size_t>(j)]);
    Eigen::VectorXd b(n);
    at<M>([c](auto... x) { M::contact_jacobian(c, x...); }, q, t, p, b.data());
    g.B.row(j) = b.transpose();
    g.b0(j) = at<M>([c](auto... x) { return M::contact_offset(c, x...); }, q, t, p);
    g.e(j) = M::restitution(c, p);
  }
  g.masses.resize(n);
  M::masses(p, g.masses.data());
  return g;
}

// Draws up to kStates admissible states of model M with the contacts `contacts` closed,
// reproducibly: positions from N(0, s^2), s = 1.5, 3, 6, 12 in turn, projected onto
// {f = 0, phi_j = 0} by minimum-norm Gauss-Newton, no other contact penetrated,
// cond(C M^-1/2) <= 1e3; velocities from N(0, I) in the kinetic metric projected M-orthogonally
// onto {C v + c = 0}, at least one contact approaching with |b.v + b0| >= 0.05 |M^-1/2 b| |v|_M
// (not grazing; a receding draw with c = 0 and b0 = 0 is negated). `accept` has the last word
// (the impact must be computable by every method). Where the contacts cannot close at the
// default parameters (e.g. a constraint curve that misses the contact surface), the positions
// are projected onto {f = 0} only and the model is recorded in open_contact_models(): the
// routines do not read phi, so the time per impact is the same.
template <class M, class Accept>
std::vector<State<M::kNumCoordinates>> admissible_states(const std::vector<std::size_t>& contacts,
                                                         std::uint64_t seed, Accept&& accept,
                                                         bool close) {
  constexpr std::size_t n = M::kNumCoordinates, h = M::kNumConstraints;
  const typename M::template Parameters<double> p{};
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<State<n>> out;
  for (int attempt = 0; attempt < 20000 && out.size() < kStates; ++attempt) {
    State<n> s;
    Eigen::Map<Eigen::VectorXd> q(s.q.data(), n);
    const double spread = 1.5 * static_cast<double>(1 << (attempt % 4));
    for (std::size_t i = 0; i < n; ++i) s.q[i] = spread * normal(rng);
    const std::size_t closed_count = close ? contacts.size() : 0;
    const auto rows = static_cast<Eigen::Index>(h + closed_count);
    bool converged = false;
    for (int it = 0; it < 100 && !converged; ++it) {
      Eigen::VectorXd r(rows);
      Eigen::MatrixXd jac(rows, n);
      std::array<double, h + 1> f{};
      std::array<double, h * n + 1> G{};
      at<M>([](auto... x) { M::constraint_residuals(x...); }, s.q.data(), s.t, p, f.data());
      at<M>([](auto... x) { M::constraint_jacobian(x...); }, s.q.data(), s.t, p, G.data());
      for (std::size_t a = 0; a < h; ++a) {
        r(static_cast<Eigen::Index>(a)) = f[a];
        for (std::size_t i = 0; i < n; ++i) jac(static_cast<Eigen::Index>(a), i) = G[a * n + i];
      }
      for (std::size_t j = 0; j < closed_count; ++j) {
        const auto c = static_cast<typename M::Contact>(contacts[j]);
        const auto row = static_cast<Eigen::Index>(h + j);
        r(row) = at<M>([c](auto... x) { return M::phi(c, x...); }, s.q.data(), s.t, p);
        Eigen::VectorXd b(n);
        at<M>([c](auto... x) { M::contact_jacobian(c, x...); }, s.q.data(), s.t, p, b.data());
        jac.row(row) = b.transpose();
      }
      converged = r.norm() <= 1e-14 * (1 + q.norm());
      if (!converged) q -= min_norm_solve(jac, r);
      if (!q.allFinite() || q.norm() > 1e3) break;
    }
    if (!converged) continue;
    bool penetrating = false;
    for (std::size_t c = 0; c < M::kNumContacts && close; ++c) {
      bool closed = false;
      for (std::size_t j : contacts) closed |= j == c;
      const auto contact = static_cast<typename M::Contact>(c);
      if (!closed &&
          at<M>([contact](auto... x) { return M::phi(contact, x...); }, s.q.data(), s.t, p) < 0)
        penetrating = true;
    }
    if (penetrating) continue;
    const Geometry g = geometry<M>(contacts, s.q.data(), s.t);
    const Eigen::VectorXd inv_sqrt_m = g.masses.cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd J = g.C * inv_sqrt_m.asDiagonal();
    if (J.rows() > 0 && !(condition_number(J) <= 1e3)) continue;
    Eigen::VectorXd w(n);  // M^1/2 v
    for (std::size_t i = 0; i < n; ++i) w(static_cast<Eigen::Index>(i)) = normal(rng);
    if (J.rows() > 0) w -= min_norm_solve(J, J * w + g.c);
    Eigen::VectorXd v = inv_sqrt_m.cwiseProduct(w);
    Eigen::VectorXd gamma = g.B * v + g.b0;
    const Eigen::VectorXd normal_scale =
        (g.B * inv_sqrt_m.asDiagonal()).rowwise().norm() * w.norm();
    if (g.c.isZero(0) && g.b0.isZero(0) && (gamma + 0.05 * normal_scale).minCoeff() >= 0) {
      v = -v;
      gamma = -gamma;
    }
    if (!((gamma + 0.05 * normal_scale).minCoeff() < 0)) continue;
    Eigen::Map<Eigen::VectorXd>(s.v0.data(), n) = v;
    if (accept(s)) out.push_back(s);
  }
  return out;
}

// kStates states of admissible_states, closed where the contacts can close (else open)
template <class M, class Accept>
std::vector<State<M::kNumCoordinates>> draw_states(const std::string& stem,
                                                   const std::vector<std::size_t>& contacts,
                                                   std::uint64_t seed, Accept&& accept) {
  auto states = admissible_states<M>(contacts, seed, accept, true);
  if (states.size() < kStates) {
    states = admissible_states<M>(contacts, seed, accept, false);
    open_contact_models().push_back(stem);
  }
  if (states.size() < kStates) {
    throw std::runtime_error(std::string(M::kName) + ": could not draw enough admissible states");
  }
  return states;
}

// ---------------------------------------------------------------------------------------------
// Benchmark bodies.

// runs body(state index) once per iteration, cycling through `count` states
template <class F>
void cycle(benchmark::State& st, std::size_t count, F&& body) {
  std::size_t i = 0;
  for (auto _ : st) {
    body(i);
    benchmark::ClobberMemory();
    if (++i == count) i = 0;
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()));
}

template <class M, class S>
void bench_generated(benchmark::State& st, std::vector<StateAs<S, M::kNumCoordinates>> states) {
  const typename M::template Parameters<S> p{};
  const auto c = static_cast<typename M::Contact>(0);
  typename M::template ImpactResult<S> out;
  cycle(st, states.size(), [&](std::size_t i) {
    const auto& s = states[i];
    const impactgen::ImpactStatus status =
        at<M>([c](auto... x) { return M::impact(c, x...); }, s.q.data(), s.t, s.v0.data(), p, &out);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(out);
  });
}

// Method: what bench_generic times on the data of one state.
enum class Generic { qr, kkt, partial_lu, data_only };

template <class M, int NE, int KE, Generic method, class S>
void bench_generic(benchmark::State& st, std::vector<StateAs<S, M::kNumCoordinates>> states) {
  const typename M::template Parameters<S> p{};
  cycle(st, states.size(), [&](std::size_t i) {
    const Data<S, NE, KE> d = model_data<M, NE, KE>(0, states[i], p);
    if constexpr (method == Generic::qr) {
      const auto r = impactgen::generic_impact<S, NE, KE>(d.G, d.b, d.masses, d.v0, d.offset);
      benchmark::DoNotOptimize(r);
    } else if constexpr (method == Generic::kkt) {
      const auto r = impactgen::kkt_impact<S, NE, KE>(d.G, d.b, d.masses, d.v0, d.offset);
      benchmark::DoNotOptimize(r);
    } else if constexpr (method == Generic::partial_lu) {
      const auto v = plain_kkt_partial_lu(d);
      benchmark::DoNotOptimize(v.data());
      benchmark::DoNotOptimize(v);
    } else {
      benchmark::DoNotOptimize(d);
    }
  });
}

inline std::string scalar_name(float) { return "float"; }
inline std::string scalar_name(double) { return "double"; }

// registers every one-contact benchmark of a model in scalar S
template <class Cof, class Qr, class S>
void register_contact(const std::string& prefix,
                      const std::vector<State<Cof::kNumCoordinates>>& states) {
  constexpr int n = static_cast<int>(Cof::kNumCoordinates);
  constexpr int k = static_cast<int>(Cof::kNumBilateralRows);
  const auto as = convert<S>(states);
  const std::string suffix = "/" + scalar_name(S{});
  benchmark::RegisterBenchmark((prefix + "generated_cofactor" + suffix).c_str(),
                               bench_generated<Cof, S>, as);
  benchmark::RegisterBenchmark((prefix + "generated_qr" + suffix).c_str(), bench_generated<Qr, S>,
                               as);
  benchmark::RegisterBenchmark((prefix + "generic_qr_dynamic" + suffix).c_str(),
                               bench_generic<Cof, Dynamic, Dynamic, Generic::qr, S>, as);
  benchmark::RegisterBenchmark((prefix + "generic_qr_fixed" + suffix).c_str(),
                               bench_generic<Cof, n, k, Generic::qr, S>, as);
  benchmark::RegisterBenchmark((prefix + "dense_kkt_lu" + suffix).c_str(),
                               bench_generic<Cof, Dynamic, Dynamic, Generic::kkt, S>, as);
  benchmark::RegisterBenchmark((prefix + "dense_kkt_partial_lu" + suffix).c_str(),
                               bench_generic<Cof, Dynamic, Dynamic, Generic::partial_lu, S>, as);
  if constexpr (std::is_same_v<S, double>) {
    benchmark::RegisterBenchmark((prefix + "model_data" + suffix).c_str(),
                                 bench_generic<Cof, Dynamic, Dynamic, Generic::data_only, S>, as);
  }
}

// true when every method computes the impact of contact 0 at s (status ok)
template <class Cof, class Qr>
bool computable(const State<Cof::kNumCoordinates>& s) {
  const auto as = convert<double>(std::vector<State<Cof::kNumCoordinates>>{s})[0];
  const auto c = static_cast<typename Cof::Contact>(0);
  const auto cq = static_cast<typename Qr::Contact>(0);
  typename Cof::template ImpactResult<double> out_c;
  typename Qr::template ImpactResult<double> out_q;
  const auto status_c = at<Cof>([c](auto... x) { return Cof::impact(c, x...); }, as.q.data(), as.t,
                                as.v0.data(), typename Cof::template Parameters<double>{}, &out_c);
  const auto status_q = at<Qr>([cq](auto... x) { return Qr::impact(cq, x...); }, as.q.data(), as.t,
                               as.v0.data(), typename Qr::template Parameters<double>{}, &out_q);
  const auto d = model_data<Cof, Dynamic, Dynamic>(0, as, {});
  const auto generic = impactgen::generic_impact<double>(d.G, d.b, d.masses, d.v0, d.offset);
  const auto kkt = impactgen::kkt_impact<double>(d.G, d.b, d.masses, d.v0, d.offset);
  using impactgen::ImpactStatus;
  return status_c == ImpactStatus::ok && status_q == ImpactStatus::ok &&
         generic.status == ImpactStatus::ok && kkt.status == ImpactStatus::ok;
}

// ---------------------------------------------------------------------------------------------
// The sympy peer (Peer: SympyPeer of bench_model.cpp.in).

// Factor of the default routine's part of the peer check tolerance, in units of
// n conditioning eps: the accuracy tests hold the default routine to 16 n kappa u = 8 n kappa eps
// (tests/models/test_model_properties.cpp) and its conditioning is within a factor 2 of kappa
// (tests/models/test_hard_cases.cpp), hence 16.
constexpr double kPeerCheckFactor = 16;

// |x|_M with the masses m (n values)
inline double m_norm(const double* x, const double* m, std::size_t n) {
  double s = 0;
  for (std::size_t i = 0; i < n; ++i) s += m[i] * x[i] * x[i];
  return std::sqrt(s);
}

// What check_peer found over the states (counters of the sympy benchmarks).
struct PeerCheck {
  double worst_ratio = 0;  // max |v_sympy - v_default|_M / tolerance (<= 1)
  double worst_bound = 0;  // max |running-error bound of v_sympy|_M / V
};

// Checks the peer on every state before it is timed: |v_sympy - v_default|_M <= |e|_M +
// kPeerCheckFactor n cond_default eps V, with V = |v0|_M + |v_default|_M (>= the tests' velocity
// scale, also with moving constraints and e < 1) and e the running-error bound of the peer's
// double evaluation (the peer instantiated with impactgen_test::Bounded, which computes the same
// operations in the same order and bounds their rounding; sympy's expanded polynomials can lose
// far more than the cofactor form's estimate, e.g. (x_b - x_a)^2 expanded far from the origin,
// and that bound follows them). The two sides are each within their bound of the exact impact,
// so a correct peer passes; a wrong one (a sign, a parameter out of order, a missing row) is off
// by O(1). Throws with the state and both results otherwise.
template <class Cof, class Qr, class Peer>
PeerCheck check_peer(const std::string& stem,
                     const std::vector<State<Cof::kNumCoordinates>>& states) {
  using impactgen_test::Bounded;
  constexpr std::size_t n = Cof::kNumCoordinates, p = Peer::kNumParameters;
  const bool qr = default_is_qr(Cof::kNumBilateralRows);
  const double eps = std::numeric_limits<double>::epsilon();
  std::array<double, p + 1> params{};
  Peer::default_parameters(params.data());
  std::array<Bounded, p + 1> bounded_params{};
  for (std::size_t j = 0; j < p; ++j) bounded_params[j] = Bounded(params[j]);
  std::array<double, n> m{};
  Cof::masses(typename Cof::template Parameters<double>{}, m.data());
  PeerCheck check;
  for (std::size_t s = 0; s < states.size(); ++s) {
    const auto as = convert<double>(std::vector<State<n>>{states[s]})[0];
    typename Cof::template ImpactResult<double> cof;
    typename Qr::template ImpactResult<double> q;
    const auto c = static_cast<typename Cof::Contact>(0);
    const auto cq = static_cast<typename Qr::Contact>(0);
    at<Cof>([c](auto... x) { return Cof::impact(c, x...); }, as.q.data(), as.t, as.v0.data(),
            typename Cof::template Parameters<double>{}, &cof);
    at<Qr>([cq](auto... x) { return Qr::impact(cq, x...); }, as.q.data(), as.t, as.v0.data(),
           typename Qr::template Parameters<double>{}, &q);
    const std::array<double, n>& v_default = qr ? q.velocities_after : cof.velocities_after;
    const double cond_default = qr ? q.conditioning : cof.conditioning;
    std::array<double, n> v{}, diff{}, bound{};
    Peer::impact(as.q.data(), as.t, as.v0.data(), params.data(), v.data());
    std::array<Bounded, n> bq{}, bv0{}, bv{};
    for (std::size_t i = 0; i < n; ++i) {
      bq[i] = Bounded(as.q[i]);
      bv0[i] = Bounded(as.v0[i]);
    }
    Peer::impact(bq.data(), Bounded(as.t), bv0.data(), bounded_params.data(), bv.data());
    for (std::size_t i = 0; i < n; ++i) {
      diff[i] = v[i] - v_default[i];
      bound[i] = bv[i].error();
    }
    const double scale = m_norm(as.v0.data(), m.data(), n) + m_norm(v_default.data(), m.data(), n);
    const double peer_bound = m_norm(bound.data(), m.data(), n);
    const double tolerance =
        peer_bound + kPeerCheckFactor * static_cast<double>(n) * cond_default * eps * scale;
    const double ratio = m_norm(diff.data(), m.data(), n) / tolerance;
    if (!(ratio <= 1) || !std::isfinite(tolerance)) {
      char line[240];
      std::snprintf(line, sizeof line,
                    ": the sympy peer disagrees with the default routine at state %zu: |dv|_M = "
                    "%.3e > %.3e = |running-error bound of sympy|_M %.3e + %g n cond_default eps "
                    "V (cond_default %.3g, V %.3g)\n",
                    s, ratio * tolerance, tolerance, peer_bound, kPeerCheckFactor, cond_default,
                    scale);
      std::string text = stem + line;
      for (std::size_t i = 0; i < n; ++i) {
        std::snprintf(line, sizeof line, "  q %.17g  v0 %.17g  default %.17g  sympy %.17g\n",
                      as.q[i], as.v0[i], v_default[i], v[i]);
        text += line;
      }
      throw std::runtime_error(text);
    }
    check.worst_ratio = std::max(check.worst_ratio, ratio);
    check.worst_bound = std::max(check.worst_bound, peer_bound / scale);
  }
  return check;
}

// times the peer alone on the states, with the check's findings as counters
template <class M, class Peer, class S>
void bench_sympy(benchmark::State& st, std::vector<StateAs<S, M::kNumCoordinates>> states,
                 PeerCheck check) {
  std::array<S, Peer::kNumParameters + 1> params{};
  Peer::default_parameters(params.data());
  std::array<S, M::kNumCoordinates> v{};
  cycle(st, states.size(), [&](std::size_t i) {
    const auto& s = states[i];
    Peer::impact(s.q.data(), s.t, s.v0.data(), params.data(), v.data());
    benchmark::DoNotOptimize(v);
  });
  st.counters["ops"] = static_cast<double>(Peer::kOps);
  st.counters["check_ratio"] = check.worst_ratio;
  st.counters["check_bound"] = check.worst_bound;
}

// checks the peer, then registers its benchmarks next to the generated ones (same states)
template <class Cof, class Qr, class Peer>
void register_peer(const std::string& stem, const std::string& prefix,
                   const std::string& first_contact,
                   const std::vector<State<Cof::kNumCoordinates>>& states) {
  if constexpr (!Peer::kAvailable) {
    sympy_unavailable_models().push_back(stem + ": " + Peer::kUnavailable);
  } else if constexpr (!Peer::kElementaryCalls) {
    // unchecked is not timed: a wrong peer is worse than none
    sympy_unavailable_models().push_back(
        stem + ": not checked (calls a function without a running-error rule in Bounded)");
  } else {
    if (first_contact != Peer::kContact)
      throw std::runtime_error(stem + ": the sympy header is for contact " + Peer::kContact +
                               ", the benchmark for " + first_contact);
    const PeerCheck check = check_peer<Cof, Qr, Peer>(stem, states);
    benchmark::RegisterBenchmark((prefix + "sympy/double").c_str(), bench_sympy<Cof, Peer, double>,
                                 convert<double>(states), check);
    benchmark::RegisterBenchmark((prefix + "sympy/float").c_str(), bench_sympy<Cof, Peer, float>,
                                 convert<float>(states), check);
  }
}

template <class Cof, class Qr, class Peer>
void register_model(const std::string& stem, const std::string& first_contact) {
  const auto states =
      draw_states<Cof>(stem, {0}, std::hash<std::string>{}(stem) ^ 1u, computable<Cof, Qr>);
  const std::string prefix = "impact/" + stem + "/" + first_contact + "/";
  register_contact<Cof, Qr, double>(prefix, states);
  register_contact<Cof, Qr, float>(prefix, states);
  register_peer<Cof, Qr, Peer>(stem, prefix, first_contact, states);
}

// ---------------------------------------------------------------------------------------------
// Impact sets.

// The data of the two-phase law at one state (theory.md section 3), as the generated set
// routine forms it: R_j = -P b_j, D = B P B^T, u_free, q1 = B u_free + b0, gamma0 = B v0 + b0.
template <std::size_t N, std::size_t P>
struct LawData {
  double u_free[N], R[P][N], D[P][P], q1[P], e[P], masses[N], gamma0[P], v0[N];
};

template <std::size_t N, std::size_t P>
LawData<N, P> law_data(const Geometry& g, const double* v0) {
  const LawMatrices m =
      law_matrices(g, Eigen::Map<const Eigen::VectorXd>(v0, static_cast<Eigen::Index>(N)));
  LawData<N, P> d;
  for (std::size_t i = 0; i < N; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    d.u_free[i] = m.u_free(ii);
    d.masses[i] = g.masses(ii);
    d.v0[i] = v0[i];
    for (std::size_t j = 0; j < P; ++j) d.R[j][i] = m.R(ii, static_cast<Eigen::Index>(j));
  }
  for (std::size_t j = 0; j < P; ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    d.q1[j] = m.q1(jj);
    d.e[j] = g.e(jj);
    d.gamma0[j] = m.gamma0(jj);
    for (std::size_t l = 0; l < P; ++l) d.D[j][l] = m.D(jj, static_cast<Eigen::Index>(l));
  }
  return d;
}

template <std::size_t N, std::size_t P>
LemkeLaw lemke_law(const LawData<N, P>& d) {
  return lemke_law(&d.D[0][0], &d.R[0][0], d.q1, d.e, d.u_free, N, P);
}

template <class Set, class S>
void bench_set_generated(benchmark::State& st, bool qr,
                         std::vector<StateAs<S, Set::Cof::kNumCoordinates>> states) {
  typename Set::template Result<S> out;
  cycle(st, states.size(), [&](std::size_t i) {
    const auto& s = states[i];
    const impactgen::ImpactStatus status =
        qr ? Set::template qr<S>(s.q.data(), s.t, s.v0.data(), &out)
           : Set::template cofactor<S>(s.q.data(), s.t, s.v0.data(), &out);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(out);
  });
}

template <class Set>
void bench_set_generic(benchmark::State& st, std::vector<State<Set::Cof::kNumCoordinates>> states) {
  const std::vector<std::size_t> contacts(Set::contacts(), Set::contacts() + Set::kP);
  double iterations = 0;
  cycle(st, states.size(), [&](std::size_t i) {
    const auto& s = states[i];
    const Geometry g = geometry<typename Set::Cof>(contacts, s.q.data(), s.t);
    const auto r = impactgen::multi_contact_impact(
        g.C, g.c, g.B, g.b0, g.masses,
        Eigen::Map<const Eigen::VectorXd>(s.v0.data(), Set::Cof::kNumCoordinates), g.e);
    iterations += r.iterations;
    benchmark::DoNotOptimize(r);
  });
  st.counters["lemke_pivots"] = iterations / static_cast<double>(st.iterations());
}

template <std::size_t N, std::size_t P>
void bench_law(benchmark::State& st, bool lemke, std::vector<LawData<N, P>> data) {
  impactgen::MultiImpactResult<double, N, P> out;
  double pivots = 0;
  cycle(st, data.size(), [&](std::size_t i) {
    const LawData<N, P>& d = data[i];
    if (lemke) {
      const LemkeLaw r = lemke_law(d);
      pivots += r.iterations;
      benchmark::DoNotOptimize(r);
    } else {
      const impactgen::ImpactStatus status =
          impactgen::two_phase_law(d.u_free, d.R, d.D, d.q1, d.e, d.masses, d.gamma0, d.v0, &out);
      benchmark::DoNotOptimize(status);
      benchmark::DoNotOptimize(out);
    }
  });
  if (lemke) st.counters["lemke_pivots"] = pivots / static_cast<double>(st.iterations());
  st.counters["contacts"] = static_cast<double>(P);
}

template <class Set>
void register_set() {
  using Cof = typename Set::Cof;
  constexpr std::size_t n = Cof::kNumCoordinates, p = Set::kP;
  const std::vector<std::size_t> contacts(Set::contacts(), Set::contacts() + p);
  // every method computes the impact, and enumeration and Lemke agree on the velocities
  auto accept = [&](const State<n>& s) {
    typename Set::template Result<double> out_c, out_q;
    if (Set::template cofactor<double>(s.q.data(), s.t, s.v0.data(), &out_c) !=
            impactgen::ImpactStatus::ok ||
        Set::template qr<double>(s.q.data(), s.t, s.v0.data(), &out_q) !=
            impactgen::ImpactStatus::ok)
      return false;
    const Geometry g = geometry<Cof>(contacts, s.q.data(), s.t);
    const auto generic = impactgen::multi_contact_impact(
        g.C, g.c, g.B, g.b0, g.masses, Eigen::Map<const Eigen::VectorXd>(s.v0.data(), n), g.e);
    const LemkeLaw lemke = lemke_law(law_data<n, p>(g, s.v0.data()));
    if (generic.status != impactgen::ImpactStatus::ok || lemke.v.size() == 0) return false;
    const Eigen::Map<const Eigen::VectorXd> v(out_c.velocities_after.data(), n);
    const double scale = 1e-9 * (1 + v.norm());
    return (generic.velocities_after - v).norm() <= scale && (lemke.v - v).norm() <= scale;
  };
  const auto states =
      draw_states<Cof>(std::string(Set::kModel) + "/" + Set::kSet, contacts,
                       std::hash<std::string>{}(std::string(Set::kModel) + Set::kSet), accept);
  std::vector<LawData<n, p>> data;
  for (const auto& s : states)
    data.push_back(law_data<n, p>(geometry<Cof>(contacts, s.q.data(), s.t), s.v0.data()));
  const std::string prefix = std::string("set/") + Set::kModel + "/" + Set::kSet + "/";
  const auto as_double = convert<double>(states);
  const auto as_float = convert<float>(states);
  benchmark::RegisterBenchmark((prefix + "generated_cofactor/double").c_str(),
                               bench_set_generated<Set, double>, false, as_double);
  benchmark::RegisterBenchmark((prefix + "generated_qr/double").c_str(),
                               bench_set_generated<Set, double>, true, as_double);
  benchmark::RegisterBenchmark((prefix + "generated_cofactor/float").c_str(),
                               bench_set_generated<Set, float>, false, as_float);
  benchmark::RegisterBenchmark((prefix + "generated_qr/float").c_str(),
                               bench_set_generated<Set, float>, true, as_float);
  benchmark::RegisterBenchmark((prefix + "generic_lemke/double").c_str(), bench_set_generic<Set>,
                               states);
  benchmark::RegisterBenchmark((prefix + "law_enumeration/double").c_str(), bench_law<n, p>, false,
                               data);
  benchmark::RegisterBenchmark((prefix + "law_lemke/double").c_str(), bench_law<n, p>, true, data);
}

}  // namespace impactgen_bench

// An impact set of model `stem` as a type for register_set: Cof / Qr (the two strategies' Model),
// kP, the contacts and the set routine of each strategy.
#define IMPACTGEN_BENCH_SET_TYPE(stem, set)                                                        \
  struct stem##_##set##_set {                                                                      \
    using Cof = stem##_cofactor::Model;                                                            \
    using Qr = stem##_qr::Model;                                                                   \
    static constexpr const char* kModel = #stem;                                                   \
    static constexpr const char* kSet = #set;                                                      \
    static constexpr std::size_t kP = std::size(stem##_cofactor::kImpactSet_##set);                \
    static const std::size_t* contacts() { return stem##_cofactor::kImpactSet_##set; }             \
    template <class S>                                                                             \
    using Result = stem##_cofactor::MultiImpactResult_##set<S>;                                    \
    template <class S>                                                                             \
    static impactgen::ImpactStatus cofactor(const S* q, S t, const S* v0, Result<S>* out) {        \
      return ::impactgen_bench::at<Cof>(                                                           \
          [](auto... x) { return stem##_cofactor::impact_##set(x...); }, q, t, v0,                 \
          stem##_cofactor::Parameters<S>{}, out);                                                  \
    }                                                                                              \
    template <class S>                                                                             \
    static impactgen::ImpactStatus qr(const S* q, S t, const S* v0, Result<S>* out) {              \
      return ::impactgen_bench::at<Qr>([](auto... x) { return stem##_qr::impact_##set(x...); }, q, \
                                       t, v0, stem##_qr::Parameters<S>{}, out);                    \
    }                                                                                              \
  };
