// @file test_impact_set_properties.cpp: properties of the generated two-phase routines of every
// [impacts] set of every model of models/ and tests/models/scenes/ (SetsOf<SetModels>: the
// Model::ImpactSets of the configure-time list model_lists.hpp) over random admissible states
// with every contact of the set closed (tests/support/impact_set_states.hpp), their restitution
// (sets whose restitutions are parameters, and each scene <base>_restitution against its <base>),
// and every one-contact set against the core one-contact routine. docs/theory.md "Several
// contacts" states the law and the properties.
//
// Error bounds: docs/theory.md, "Error bounds of the impact-set tests".
//
// Long on purpose (~1,250 lines): 16 typed tests of one subject over one fixture (the set's
// states, the generic two-phase law as the oracle, the error bounds); apart, each file would
// repeat the fixture.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "admissible_states.hpp"
#include "fixture.hpp"
#include "impact_set_states.hpp"
#include "impactgen/analysis/front_end.hpp"
#include "impactgen/multi_contact.hpp"
#include "impactgen/reference/reference_impact.hpp"
#include "mass_metric.hpp"
#include "metric_paths.hpp"
#include "model_adapter.hpp"
#include "model_lists.hpp"
#include "plain_routine_reference.hpp"
#include "running_error.hpp"
#include "seeds.hpp"
#include "type_lists.hpp"
#include "worst_ratio.hpp"

namespace {

using impactgen::ImpactStatus;
using namespace impactgen_test;

constexpr std::size_t kStates = 256;  // per set and family
constexpr double kU = std::numeric_limits<double>::epsilon() / 2;

// a fixed seed per set and family
std::uint64_t seed_of(const std::string& name, std::uint64_t salt) {
  return name_seed(name) ^ (0x9e3779b97f4a7c15ull * (salt + 1));
}

// the states of the set's family, generated once
template <typename Set>
const SetStateSet<Set>& states_of(Family family) {
  static const SetStateSet<Set> mixed =
      set_states<Set>(Family::mixed, kStates, seed_of(Set::name(), 1));
  static const SetStateSet<Set> approaching =
      set_states<Set>(Family::approaching, kStates, seed_of(Set::name(), 2));
  return family == Family::mixed ? mixed : approaching;
}

constexpr Family kFamilies[] = {Family::mixed, Family::approaching};

// ---------------------------------------------------------------------------------------------
// Small helpers.

// |w|_M (v1: sqrt(sum m w^2) in double, as before format v2)
double m_norm(const MassMetric<double>& metric, const Eigen::VectorXd& w) {
  if (metric.diagonal()) return std::sqrt((metric.masses().array() * w.array().square()).sum());
  return static_cast<double>(metric.norm(w));
}

// E(x) = 1/2 |x - v*|_M^2 with the generated kinetic energy: T(x) itself without offsets
// (v* = 0); in w = x - v* the set's law is the scleronomic one (impact_set_states.hpp)
template <typename Set>
double energy(const SetState<Set>& s, const Eigen::VectorXd& x) {
  std::array<double, Set::kN> w{};
  for (std::size_t i = 0; i < Set::kN; ++i)
    w[i] = x(static_cast<Eigen::Index>(i)) - s.v_star(static_cast<Eigen::Index>(i));
  return Set::energy(s.q.data(), s.t, w.data(), s.params);
}

// the rounding of the energy T(w) = 1/2 w^T M w of a v2 model, absolute: the running error of
// the generated M entries (Bounded) and gamma_{2n+2} |w|^T |M| |w| / 2 for the quadratic form
template <typename Set>
double quadratic_form_rounding(const SetState<Set>& s, const Eigen::VectorXd& w) {
  constexpr std::size_t n = Set::kN;
  const auto q = convert<Bounded>(s.q);
  const auto params = convert_parameters<Set, Bounded, double>(s.params);
  std::array<Bounded, n * n> M{};
  Set::mass_matrix_at(q.data(), Bounded(s.t), params, M.data());
  double entries = 0, magnitude = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const double ww = std::abs(w(static_cast<Eigen::Index>(i)) * w(static_cast<Eigen::Index>(j)));
      entries += M[i * n + j].error() * ww;
      magnitude += std::abs(M[i * n + j].value()) * ww;
    }
  }
  return entries / 2 + (2 * n + 2) * kU * magnitude / 2;
}

// |T_a - T_b| of two computed values of (about) the energy t of velocity x, absolute: v1, n + 2
// operations each, 2 (n + 2) u t; v2, twice quadratic_form_rounding at x, scaled to t
template <typename Set>
double two_energies_rounding(const SetState<Set>& s, double t, const Eigen::VectorXd& x) {
  if constexpr (!Set::kGeneralized) {
    (void)s, (void)x;
    return 2 * (Set::kN + 2) * kU * t;
  } else {
    const double tx = static_cast<double>(s.data.metric.squared_norm(x)) / 2;
    return tx > 0 ? 2 * quadratic_form_rounding(s, x) * t / tx : 0.0;
  }
}

// the rounding of two energies E(v0), E(x), relative to E(v0): v1, n + 2 operations each (2 (n +
// 2) u); v2, quadratic_form_rounding of each; with offsets the differences x - v* (u relative
// each, 2 u in E)
template <typename Set>
double energy_rounding(const SetState<Set>& s, const Eigen::VectorXd& x) {
  const double offsets = s.fixed ? 0.0 : 4 * kU;
  if constexpr (!Set::kGeneralized) {
    (void)x;
    return 2 * (Set::kN + 2) * kU + offsets;
  } else {
    const Eigen::VectorXd w0 = vec(s.v0) - s.v_star, w = x - s.v_star;
    return (quadratic_form_rounding(s, w0) + quadratic_form_rounding(s, w)) / energy(s, vec(s.v0)) +
           offsets;
  }
}

// text of a state, for failure messages
template <typename Set>
std::string describe(const SetState<Set>& s, std::size_t index) {
  std::ostringstream out;
  out.precision(17);
  out << Set::name() << " " << to_string(s.family) << " state " << index;
  if (Set::kUsesTime) out << ": t = " << s.t << ",";
  out << " q = (";
  for (std::size_t i = 0; i < Set::kN; ++i) out << (i ? ", " : "") << s.q[i];
  out << "), v0 = (";
  for (std::size_t i = 0; i < Set::kN; ++i) out << (i ? ", " : "") << s.v0[i];
  out << "), parameters = (";
  const auto p = parameter_values<Set, double>(s.params);
  for (std::size_t j = 0; j < Set::kP; ++j) out << (j ? ", " : "") << p[j];
  const SetConditioning& c = s.geometry.cond;
  out << "), cond(J) = " << c.cond_j << ", cond(T) = " << c.cond_t() << ", rho = " << c.rho();
  return out.str();
}

// The largest observed / bound of a property over many states, with the state it came from.
class Worst : public WorstRatio {
 public:
  using WorstRatio::WorstRatio;
  template <typename Set>
  void add(double observed, double bound, const SetState<Set>& s, std::size_t index) {
    record(observed, bound, [&] { return describe(s, index); });
  }
};

// "<model>_<set> <family>: what"
template <typename Set>
std::string label(Family family, const std::string& what) {
  return Set::name() + " " + to_string(family) + ": " + what;
}

// ---------------------------------------------------------------------------------------------
// Both methods at one state, and the bounds of the file comment.

template <typename Set>
struct Outcome {
  ImpactStatus status = ImpactStatus::degenerate;
  typename Set::template Result<double> out{};
  impactgen::MultiContactImpact generic;
  std::array<double, Set::kSetSize> e{};
  Eigen::VectorXd v, u;  // generated v+ and u
};

// the generic path at state s with velocity v and restitutions e
template <typename Set>
impactgen::MultiContactImpact generic_at(const SetState<Set>& s, const Eigen::VectorXd& v,
                                         const Eigen::VectorXd& e) {
  return multi_contact_impact_in(s.data.metric, s.data.C, s.data.c, s.data.B, s.data.b0, v, e);
}

// the generated routine and the generic path at state s, with parameters `params` (default:
// those of the state)
template <typename Set>
Outcome<Set> run(const SetState<Set>& s, const typename Set::template Parameters<double>& params) {
  Outcome<Set> o;
  o.status = Set::impact(s.q.data(), s.t, s.v0.data(), params, &o.out);
  o.e = Set::restitutions(params);
  o.generic = generic_at(s, vec(s.v0), vec(o.e));
  o.v = vec(o.out.velocities_after);
  o.u = vec(o.out.velocities_inelastic);
  return o;
}

template <typename Set>
Outcome<Set> run(const SetState<Set>& s) {
  return run(s, s.params);
}

// Bounds of one state (file comment); velocities relative to V (v0_m).
struct Bounds {
  double v0_m = 0;                          // V = max(|v0|_M, |v0 - v*|_M)
  double e_norm = 0;                        // |E|_2
  double inv_sigma = 0;                     // 1 / sigma_min(T)
  double delta_gen = 0, delta_generic = 0;  // tangent-normal errors, relative to |E_j|
  double data_gen = 0, data_generic = 0;    // eps_data of each method, per phase
  bool ambiguous[2] = {false, false};       // per phase
  double delta_q[2] = {0, 0};               // Delta: shift plus both data errors in q, per phase
  double lcp[2] = {0, 0};                   // acceptance term of the generated LCP, per phase
  double u_gen = 0, u_both = 0;             // u: generated vs exact, generated vs generic
  double v_gen = 0, v_both = 0;             // v+: the same
  double lambda_norm[2] = {0, 0};           // |lambda_k|_2 of the generic solution
  double sqrt_p = 1;

  // |dlambda_k| <= (|dv|_M + sqrt(P) delta |E| |lambda|) / sigma_min, dv the velocity bound of
  // phase k (u or v+) of the generated routine, or of both methods
  double impulse(int phase, bool both) const {
    const double eps = phase == 0 ? (both ? u_both : u_gen) : (both ? v_both : v_gen);
    const double delta = both ? delta_gen + delta_generic : delta_gen;
    return (eps * v0_m + sqrt_p * delta * e_norm * lambda_norm[phase]) * inv_sigma;
  }
};

template <typename Set>
Bounds bounds(const SetState<Set>& s, const Outcome<Set>& o) {
  constexpr double n = static_cast<double>(Set::kN), P = static_cast<double>(Set::kSetSize);
  const SetConditioning& c = s.geometry.cond;
  const impactgen::MultiContactImpact& g = o.generic;
  const MassMetric<double>& m = s.data.metric;
  const double rho = c.rho(), cond_d = c.cond_t() * c.cond_t(), sqrt_mr = std::sqrt(s.mass_ratio);
  Bounds b;
  b.sqrt_p = std::sqrt(P);
  b.v0_m = std::max(m_norm(m, vec(s.v0)), m_norm(m, vec(s.v0) - s.v_star));
  b.e_norm = c.e_norm;
  b.inv_sigma = 1 / c.sigma_min;
  // a v2 model's M(q) is factored (generated LDL^T, generic Cholesky): its rounding enters
  // amplified by cond(D^-1/2 M D^-1/2) (0 for v1: M = diag(m) is exact)
  const double mass_factor = m.diagonal() ? 0.0 : m.scaled_condition();
  b.delta_gen = (n + 3) * ((Set::kQr ? c.cond_j : c.cond_j * c.cond_j) + 1 + mass_factor) * kU;
  b.delta_generic = (n + 3) * (c.cond_j + 1 + mass_factor) * kU;
  const double rest = n * kU * sqrt_mr * rho + 3 * P * std::exp2(P - 1) * cond_d * kU +
                      (P + 1) * (1 + b.sqrt_p * rho) * kU;
  b.data_gen = 3 * b.sqrt_p * b.delta_gen * rho * rho + rest;
  b.data_generic = 3 * b.sqrt_p * b.delta_generic * rho * rho + rest;
  const double e_max = *std::max_element(o.e.begin(), o.e.end());
  const Eigen::MatrixXd D = s.geometry.T * s.geometry.T.transpose();
  const double d_max = D.cwiseAbs().maxCoeff(), d_2 = c.sigma_max * c.sigma_max;
  // phase inputs q, impulses lambda, gaps g and input sizes of the generic solution
  const Eigen::VectorXd q[2] = {s.data.B * vec(s.v0) + s.data.b0, s.data.B * g.w + s.data.b0};
  const Eigen::VectorXd lambda[2] = {g.lambda_phase1, g.lambda_phase2};
  const Eigen::VectorXd gap[2] = {s.data.B * g.u + s.data.b0,
                                  s.data.B * g.velocities_after + s.data.b0};
  const double size[2] = {b.v0_m, std::max(b.v0_m, m_norm(m, g.w - s.v_star))};
  double phase_gen[2], phase_both[2];
  for (int k = 0; k < 2; ++k) {
    b.lambda_norm[k] = lambda[k].norm();
    const double tol =
        64 * P * 2 * kU * (d_max * lambda[k].cwiseAbs().maxCoeff() + q[k].cwiseAbs().maxCoeff());
    const double shift = b.sqrt_p * tol * std::max(1.0, d_2);
    // |dq| + |dD| |lambda| of both methods
    double delta_q =
        shift + 2 * n * kU * sqrt_mr * c.e_norm * size[k] +
        2 * b.sqrt_p * (b.delta_gen + b.delta_generic) * c.e_norm * c.e_norm * b.lambda_norm[k];
    // phase 2: q2 = B w + b0 also carries the phase-1 velocity errors
    if (k == 1) delta_q += c.e_norm * (1 + e_max) * (b.data_gen + b.data_generic) * b.v0_m;
    b.delta_q[k] = delta_q;
    bool flagged = false;
    for (Eigen::Index j = 0; j < lambda[k].size(); ++j)
      flagged |= lambda[k](j) * c.sigma_min * c.sigma_min <= delta_q &&
                 gap[k](j) <= delta_q * (1 + cond_d);
    b.lcp[k] = flagged ? shift / (c.sigma_min * b.v0_m) : 0.0;
    // A plastic set (every e = 0) releases nothing: q2 = g1 >= 0 up to rounding, so phase 2
    // ends at lambda2 ~ 0 in both methods whichever active set each picks, and its ambiguity
    // costs only the lcp term above; it is no ambiguity of the verdict.
    b.ambiguous[k] = flagged && !(k == 1 && e_max == 0);
    phase_gen[k] = b.data_gen * size[k] / b.v0_m + b.lcp[k];
    phase_both[k] = (b.data_gen + b.data_generic) * size[k] / b.v0_m + b.lcp[k];
  }
  b.u_gen = phase_gen[0];
  b.u_both = phase_both[0];
  b.v_gen = (1 + e_max) * phase_gen[0] + phase_gen[1];
  b.v_both = (1 + e_max) * phase_both[0] + phase_both[1];
  return b;
}

// The conditioning a set routine reports: kappa_M / (h sqrt(nr)) (cofactor) or
// kappa_M / sqrt(h nr) (qr) with h = A / prod a_aa (1 without bilateral rows and for one row), nr
// the least normal ratio b_j^T P b_j / b_j^T M^-1 b_j of the set's contacts and kappa_M =
// |H|_F tr(H^-1) for a non-diagonal M (v2), else 1; and the bound on its relative error: each
// factor of h (one per row) carries a relative error <= (n + 3) (cond(a) + 1) u, nr one
// <= (n + 3) (cond(a) + 1) u / sqrt(nr) (the tangent part of c = M^-1/2 b_j has that relative
// error, squared in nr, square-rooted in the conditioning), and kappa_M one <= n gamma_{n+1}
// (1 + cond(H)) ~ 2 n (n + 1) cond(H) u (from LDL^T's factors, exact for H + dH with |dH|_2 <=
// n gamma_{n+1}: |H|_F moves by that, tr(H^-1) by that times cond(H), relative), in the
// routine and in this evaluation (LU of a, Householder QR of J^T, eigenvalues of H).
template <typename Set>
std::pair<double, double> expected_conditioning(const SetState<Set>& s) {
  const SetData& d = s.data;
  const Eigen::MatrixXd J = d.metric.unit_rows(d.C);
  double h = 1;
  if (d.C.rows() > 1) {
    const Eigen::MatrixXd a = J * J.transpose();
    h = a.determinant() / a.diagonal().prod();
  }
  double nr = 1;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(J.transpose());
  const Eigen::MatrixXd Q =
      qr.householderQ() * Eigen::MatrixXd::Identity(J.cols(), std::max<Eigen::Index>(J.rows(), 0));
  for (Eigen::Index j = 0; j < d.B.rows(); ++j) {
    const Eigen::VectorXd c = d.metric.unit_gradient(d.B.row(j).transpose());
    const Eigen::VectorXd t = c - Q * (Q.transpose() * c);
    nr = std::min(nr, t.squaredNorm() / c.squaredNorm());
  }
  const double cond_a = s.geometry.cond.cond_j * s.geometry.cond.cond_j;
  const double per_factor = (Set::kN + 3) * (cond_a + 1) * kU;
  const double mass = d.metric.condition_bound();
  const double mass_error = 2.0 * Set::kN * (Set::kN + 1) * d.metric.scaled_condition() * kU;
  return {
      mass * (Set::kQr ? 1 / std::sqrt(h * nr) : 1 / (h * std::sqrt(nr))),
      2 * (static_cast<double>(d.C.rows()) * per_factor + per_factor / std::sqrt(nr) + mass_error)};
}

// counts of statuses (and of ambiguous states), printed with IMPACTGEN_TEST_VERBOSE
class Counts {
 public:
  explicit Counts(std::string what) : what_(std::move(what)) {}
  void add(const std::string& key) { ++counts_[key]; }
  int operator[](const std::string& key) const {
    const auto it = counts_.find(key);
    return it == counts_.end() ? 0 : it->second;
  }
  ~Counts() {
    if (std::getenv("IMPACTGEN_TEST_VERBOSE") == nullptr) return;
    std::printf("  %-66s", what_.c_str());
    for (const auto& [key, count] : counts_) std::printf(" %s %d", key.c_str(), count);
    std::printf("\n");
  }

 private:
  std::string what_;
  std::map<std::string, int> counts_;
};

// runs both methods at every state of the family (with the parameters params_of(state)), expects
// ok from both, and calls f(state, index, outcome, bounds)
template <typename Set, typename Params, typename F>
void for_each_outcome(Family family, const Params& params_of, const F& f) {
  const auto& states = states_of<Set>(family).states;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const SetState<Set>& s = states[i];
    const Outcome<Set> o = run(s, params_of(s));
    ASSERT_EQ(o.status, ImpactStatus::ok)
        << impactgen::to_string(o.status) << " at " << describe(s, i);
    ASSERT_EQ(o.generic.status, ImpactStatus::ok)
        << impactgen::to_string(o.generic.status) << " (" << impactgen::to_string(o.generic.detail)
        << ") " << o.generic.message << " at " << describe(s, i);
    f(s, i, o, bounds(s, o));
  }
}

template <typename Set, typename F>
void for_each_outcome(Family family, const F& f) {
  for_each_outcome<Set>(
      family, [](const SetState<Set>& s) { return s.params; }, f);
}

// at most this many ambiguous states (file comment) per set and family: 1 in 64
constexpr int kMaxAmbiguous = static_cast<int>(kStates / 64);

// true when every restitution of the set is 1 at the default parameters: the e = 1 statements
// (energy conserved, phase 2 idle) apply
template <typename Set>
bool elastic() {
  for (double e : Set::restitutions(typename Set::template Parameters<double>{}))
    if (e != 1) return false;
  return true;
}

// The parameter of each set contact's restitution, in set order, when every set contact has its
// own (setting that parameter to x makes exactly that contact's restitution x); else nullopt.
template <typename Set>
std::optional<std::array<std::size_t, Set::kSetSize>> restitution_parameter_indices() {
  constexpr std::size_t p = Set::kSetSize;
  std::array<std::size_t, p> index{};
  for (std::size_t j = 0; j < p; ++j) {
    bool found = false;
    for (std::size_t k = 0; k < Set::kP && !found; ++k) {
      typename Set::template Parameters<double> params{};
      std::size_t i = 0;
      for_each_parameter<Set::kP>(params, [&](double& x) {
        if (i++ == k) x = 0.375;
      });
      const auto e = Set::restitutions(params), e_default = Set::restitutions(decltype(params){});
      bool only_j = e[j] == 0.375;
      for (std::size_t l = 0; l < p; ++l) only_j = only_j && (l == j || e[l] == e_default[l]);
      if (only_j) {
        index[j] = k;
        found = true;
      }
    }
    if (!found) return std::nullopt;
  }
  return index;
}

// the parameters of the state with the set's restitution parameters set to e (set order)
template <typename Set>
typename Set::template Parameters<double> with_restitution(
    const SetState<Set>& s, const std::array<double, Set::kSetSize>& e) {
  const auto index = restitution_parameter_indices<Set>();
  auto params = s.params;
  std::size_t k = 0;
  for_each_parameter<Set::kP>(params, [&](double& x) {
    for (std::size_t j = 0; j < Set::kSetSize; ++j)
      if ((*index)[j] == k) x = e[j];
    ++k;
  });
  return params;
}

// ---------------------------------------------------------------------------------------------
// The typed suite over every impact set of every model.

using AllSets = typename SetsOf<SetModels>::type;

template <typename Set>
class ImpactSetProperties : public ::testing::Test {};

TYPED_TEST_SUITE(ImpactSetProperties, typename GtestTypes<AllSets>::type, TypeName);

// The states are what impact_set_states.hpp promises, with bounded rejects.
TYPED_TEST(ImpactSetProperties, StatesAreAdmissible) {
  if constexpr (kNoTypes<TypeParam>) {
    GTEST_SKIP() << "no [impacts] set in the model folders";
  } else {
    using Set = TypeParam;
    const double length = length_of<Set>();
    for (const Family family : kFamilies) {
      const SetStateSet<Set>& set = states_of<Set>(family);
      const SetGenerationStats& st = set.stats;
      SCOPED_TRACE(label<Set>(family, "state generation"));
      ASSERT_EQ(set.states.size(), kStates);
      // rejects other than the not-approaching draws: at most a quarter of all attempts; the
      // velocities always meet their construction bound
      EXPECT_LE(st.projection_failures + st.penetrating + st.ill_conditioned + st.sign_failures,
                st.attempts / 4)
          << "projection failures " << st.projection_failures << ", penetrating " << st.penetrating
          << ", ill-conditioned " << st.ill_conditioned << ", sign failures " << st.sign_failures
          << " of " << st.attempts;
      EXPECT_EQ(st.velocity_failures, 0);
      EXPECT_LE(st.max_manifold_residual, kManifoldTolerance);
      if (family == Family::approaching) {
        EXPECT_EQ(st.not_approaching, 0);
      }
      int perturbed = 0;
      for (std::size_t i = 0; i < set.states.size(); ++i) {
        const SetState<Set>& s = set.states[i];
        perturbed += s.perturbed;
        const Eigen::VectorXd v0 = vec(s.v0);
        // every contact of the set closed: phi_j = 0 to the projection's tolerance
        for (std::size_t j = 0; j < Set::kSetSize; ++j) {
          const double phi = Set::phi(Set::contact(j), s.q.data(), s.t, s.params);
          const double scale =
              s.data.B.row(static_cast<Eigen::Index>(j)).norm() * std::max(vec(s.q).norm(), length);
          EXPECT_LE(std::abs(phi), kManifoldTolerance * scale) << describe(s, i);
        }
        // the other contacts open
        for (std::size_t c = 0; c < Set::kContacts; ++c) {
          bool in_set = false;
          for (std::size_t j = 0; j < Set::kSetSize; ++j) in_set |= Set::contact(j) == c;
          if (!in_set) {
            EXPECT_GE(Set::phi(c, s.q.data(), s.t, s.params), 0.0) << describe(s, i);
          }
        }
        // admissible: C v0 + c = 0 up to the rounding of its construction (velocity_tolerance)
        EXPECT_LE(velocity_residual_ratio(s.data.C, s.data.c, v0, s.mass_ratio), 1.0)
            << describe(s, i);
        if (family == Family::approaching) {
          EXPECT_TRUE((s.gamma0.array() < 0).all()) << describe(s, i);
        } else {
          EXPECT_TRUE((s.gamma0.array() < 0).any()) << describe(s, i);
        }
        EXPECT_LE(s.geometry.cond.cond_j, kMaxCondJ);
        EXPECT_LE(s.geometry.cond.rho() * s.geometry.cond.rho(), 1 / kMinNormalRatio);
      }
      EXPECT_EQ(perturbed, static_cast<int>(kStates / 2));
    }
  }
}

// Statuses. Every admissible state with an approaching contact gives ok in both methods; every
// draw with no approaching contact gives not_approaching in both, with v+ = u = v0 bit for bit,
// zero impulses and equal energies; v0 = 0 and -v0 likewise where no contact approaches at them
// (always without offsets); a NaN or an infinity in any input gives non_finite_input and leaves
// *out untouched. No other status occurs (counted), and how often a mixed draw approaches nowhere
// agrees with the geometry (below).
TYPED_TEST(ImpactSetProperties, StatusesAreOkOrExplained) {
  if constexpr (kNoTypes<TypeParam>) {
    GTEST_SKIP() << "no [impacts] set in the model folders";
  } else {
    using Set = TypeParam;
    using Result = typename Set::template Result<double>;
    constexpr std::size_t n = Set::kN, p = Set::kSetSize;
    auto sentinel = [] {
      Result r;
      r.velocities_after.fill(-12345.6789);
      r.velocities_inelastic.fill(2468.1357);
      r.lambda_phase1.fill(98765.4321);
      r.lambda_phase2.fill(-4242.4242);
      r.lambda_total.fill(3131.3131);
      r.carried_impulse.fill(true);
      r.normal_velocity_before.fill(-2727.2727);
      r.normal_velocity_after.fill(1717.1717);
      r.kinetic_energy_before = -1.5;
      r.kinetic_energy_after = -2.5;
      return r;
    };
    auto same = [](const Result& a, const Result& b) {
      return a.velocities_after == b.velocities_after &&
             a.velocities_inelastic == b.velocities_inelastic &&
             a.lambda_phase1 == b.lambda_phase1 && a.lambda_phase2 == b.lambda_phase2 &&
             a.lambda_total == b.lambda_total && a.carried_impulse == b.carried_impulse &&
             a.normal_velocity_before == b.normal_velocity_before &&
             a.normal_velocity_after == b.normal_velocity_after &&
             a.kinetic_energy_before == b.kinetic_energy_before &&
             a.kinetic_energy_after == b.kinetic_energy_after;
    };
    // true when no contact of the set approaches at v
    auto nowhere_approaching = [](const SetState<Set>& s, const std::array<double, n>& v) {
      for (std::size_t j = 0; j < p; ++j)
        if (Set::normal_velocity(Set::contact(j), s.q.data(), s.t, v.data(), s.params) < 0)
          return false;
      return true;
    };
    // the not-approaching result of v (no contact approaches at v)
    auto expect_unchanged = [&](const SetState<Set>& s, const std::array<double, n>& v,
                                const char* what) {
      Result r = sentinel();
      EXPECT_EQ(Set::impact(s.q.data(), s.t, v.data(), s.params, &r), ImpactStatus::not_approaching)
          << what;
      EXPECT_EQ(r.velocities_after, v) << what;
      EXPECT_EQ(r.velocities_inelastic, v) << what;
      for (std::size_t j = 0; j < p; ++j) {
        EXPECT_EQ(r.lambda_phase1[j], 0.0);
        EXPECT_EQ(r.lambda_phase2[j], 0.0);
        EXPECT_EQ(r.lambda_total[j], 0.0);
        EXPECT_FALSE(r.carried_impulse[j]);
        EXPECT_EQ(r.normal_velocity_before[j],
                  Set::normal_velocity(Set::contact(j), s.q.data(), s.t, v.data(), s.params));
        EXPECT_EQ(r.normal_velocity_after[j], r.normal_velocity_before[j]);
      }
      EXPECT_EQ(r.kinetic_energy_before, Set::energy(s.q.data(), s.t, v.data(), s.params));
      EXPECT_EQ(r.kinetic_energy_after, r.kinetic_energy_before);
      const auto generic = generic_at(s, vec(v), vec(Set::restitutions(s.params)));
      EXPECT_EQ(generic.status, ImpactStatus::not_approaching) << what;
    };
    for (const Family family : kFamilies) {
      const SetStateSet<Set>& set = states_of<Set>(family);
      Counts counts(label<Set>(family, "statuses (generated/generic)"));
      for (std::size_t i = 0; i < set.states.size(); ++i) {
        const SetState<Set>& s = set.states[i];
        const Outcome<Set> o = run(s);
        counts.add(std::string(impactgen::to_string(o.status)) + "/" +
                   impactgen::to_string(o.generic.status));
        EXPECT_EQ(o.status, ImpactStatus::ok) << describe(s, i);
        EXPECT_EQ(o.generic.status, ImpactStatus::ok)
            << impactgen::to_string(o.generic.detail) << " " << o.generic.message << " at "
            << describe(s, i);
        // the generic path never needed its relaxed retry on these well-conditioned states
        EXPECT_FALSE(o.generic.relaxed_phase1 || o.generic.relaxed_phase2) << describe(s, i);
      }
      EXPECT_EQ(counts["ok/ok"], static_cast<int>(kStates));
      for (std::size_t i = 0; i < set.not_approaching.size(); ++i) {
        const SetState<Set>& s = set.not_approaching[i];
        counts.add("not_approaching draw");
        expect_unchanged(s, s.v0, describe(s, i).c_str());
      }
      // How many mixed draws approach nowhere is explained by the geometry: for P = 2 the isotropic
      // z of a draw has T z >= 0 with probability (pi - theta) / (2 pi), theta the angle between
      // the tangent normals T_1 and T_2 (a wedge of the plane they span); for P = 1, 1/2. The count
      // of the seeded draws must lie within 4 standard deviations of the sum of those
      // probabilities. (Without offsets only: with them the wedge is shifted by B v_p + b0.)
      if (family == Family::mixed && p <= 2 && set.states.front().fixed) {
        double expected = 0, variance = 0;
        for (const auto* list : {&set.states, &set.not_approaching}) {
          for (const SetState<Set>& s : *list) {
            const Eigen::MatrixXd& T = s.geometry.T;
            double prob = 0.5;
            if (p == 2) {
              const double cos_theta = T.row(0).dot(T.row(1)) / (T.row(0).norm() * T.row(1).norm());
              prob = (M_PI - std::acos(std::clamp(cos_theta, -1.0, 1.0))) / (2 * M_PI);
            }
            expected += prob;
            variance += prob * (1 - prob);
          }
        }
        EXPECT_LE(std::abs(static_cast<double>(set.not_approaching.size()) - expected),
                  4 * std::sqrt(variance) + 1)
            << set.not_approaching.size() << " not-approaching draws, " << expected << " expected";
        if (std::getenv("IMPACTGEN_TEST_VERBOSE") != nullptr)
          std::printf("  %-66s %zu, expected %.1f +- %.1f\n",
                      label<Set>(family, "not-approaching draws").c_str(),
                      set.not_approaching.size(), expected, std::sqrt(variance));
      }
      // v0 = 0 and -v0, for the first states, where no contact approaches at them
      for (std::size_t i = 0; i < 16; ++i) {
        const SetState<Set>& s = set.states[i];
        const std::array<double, n> zero{};
        if (nowhere_approaching(s, zero)) expect_unchanged(s, zero, "v0 = 0");
        std::array<double, n> reversed{};
        for (std::size_t t = 0; t < n; ++t) reversed[t] = -s.v0[t];
        if (nowhere_approaching(s, reversed)) expect_unchanged(s, reversed, "-v0");
        for_each_non_finite_input<Set>(
            s.q, s.t, s.v0, s.params,
            [&](const auto& q, double t, const auto& v0, const auto& params, std::size_t j,
                double bad) {
              Result r = sentinel();
              EXPECT_EQ(Set::impact(q.data(), t, v0.data(), params, &r),
                        ImpactStatus::non_finite_input)
                  << "input " << j << " = " << bad << " at " << describe(s, i);
              EXPECT_TRUE(same(r, sentinel())) << "input " << j << " at " << describe(s, i);
            });
      }
    }
  }
}

// The generated routine equals the generic path: v+, u (the end of phase 1), the impulses of
// both phases (unique: D is positive definite on these states) and the energies, within the sum
// of both methods' bounds (file comment); gamma0 and T0 to their rounding. The reported energies
// are the lab frame's T: |T(v) - T(v')| <= (|v|_M + |v'|_M) |v - v'|_M / 2, plus their rounding.
TYPED_TEST(ImpactSetProperties, GeneratedMatchesGenericPath) {
  if constexpr (kNoTypes<TypeParam>) {
    GTEST_SKIP() << "no [impacts] set in the model folders";
  } else {
    using Set = TypeParam;
    constexpr std::size_t n = Set::kN;
    for (const Family family : kFamilies) {
      Worst after(label<Set>(family, "|v+_gen - v+_generic|_M / V"));
      Worst inelastic(label<Set>(family, "|u_gen - u_generic|_M / V"));
      Worst impulses(label<Set>(family, "|lambda_k,gen - lambda_k,generic|"));
      Worst before(label<Set>(family, "gamma0, T0: generated vs direct"));
      Worst energy_after(label<Set>(family, "|T+_gen - T+_generic| / (V^2 / 2)"));
      Worst conditioning(label<Set>(family, "conditioning vs expected_conditioning"));
      Counts counts(label<Set>(family, "ambiguous phases"));
      for_each_outcome<Set>(family, [&](const SetState<Set>& s, std::size_t i,
                                        const Outcome<Set>& o, const Bounds& b) {
        counts.add(b.ambiguous[0] || b.ambiguous[1] ? "ambiguous" : "clear");
        const MassMetric<double>& m = s.data.metric;
        after.add(m_norm(m, o.v - o.generic.velocities_after) / b.v0_m, b.v_both, s, i);
        inelastic.add(m_norm(m, o.u - o.generic.u) / b.v0_m, b.u_both, s, i);
        const Eigen::VectorXd l1 = vec(o.out.lambda_phase1), l2 = vec(o.out.lambda_phase2);
        impulses.add((l1 - o.generic.lambda_phase1).norm(), b.impulse(0, true), s, i);
        impulses.add((l2 - o.generic.lambda_phase2).norm(), b.impulse(1, true), s, i);
        // gamma0 = b_j . v0 + b0_j (n products and sums) and T0 (n + 2 operations) to their
        // rounding
        for (std::size_t j = 0; j < Set::kSetSize; ++j) {
          const Eigen::Index ji = static_cast<Eigen::Index>(j);
          before.add(
              std::abs(o.out.normal_velocity_before[j] - s.gamma0(ji)),
              n * kU * (s.data.B.row(ji).norm() * vec(s.v0).norm() + std::abs(s.data.b0(ji))), s,
              i);
        }
        const double t0 = Set::energy(s.q.data(), s.t, s.v0.data(), s.params);
        before.add(std::abs(o.out.kinetic_energy_before - t0),
                   two_energies_rounding(s, t0, vec(s.v0)), s, i);
        const double t_gen = o.out.kinetic_energy_after, t_generic = o.generic.energy_after;
        const double half_v2 = b.v0_m * b.v0_m / 2;
        energy_after.add(
            std::abs(t_gen - t_generic) / half_v2,
            ((m_norm(m, o.v) + m_norm(m, o.generic.velocities_after)) / 2 * b.v_both * b.v0_m +
             two_energies_rounding(s, t_gen + t_generic, o.v)) /
                half_v2,
            s, i);
        // the projection's and the least strikeable contact's (see expected_conditioning)
        const auto [expected, bound] = expected_conditioning(s);
        conditioning.add(std::abs(o.out.conditioning() - expected) / expected, bound, s, i);
      });
      EXPECT_LE(counts["ambiguous"], kMaxAmbiguous);
      after.expect_ok(static_cast<int>(kStates));
      inelastic.expect_ok(static_cast<int>(kStates));
      impulses.expect_ok(2 * static_cast<int>(kStates));
      before.expect_ok(static_cast<int>(kStates * (Set::kSetSize + 1)));
      energy_after.expect_ok(static_cast<int>(kStates));
      conditioning.expect_ok(static_cast<int>(kStates));
    }
  }
}

// The generated routine against the high-precision reference (reference_multi_impact: every
// active set of each phase tried with the KKT system solved exactly, or with CLN at 50 digits, at
// the exact rational values of the double inputs), on the first kReferenceStates states of each
// family: v+ within v_gen and u within u_gen (generated vs exact, file comment), the impulses of
// both phases within impulse(phase, generated only), the normal velocities after to |E_j| times
// the v+ bound plus their rounding, and gamma0 to its rounding. A phase whose active set is
// ambiguous at the state (its bound does not decide it) is not compared.
TYPED_TEST(ImpactSetProperties, MatchesHighPrecisionReference) {
  if constexpr (kNoTypes<TypeParam>) {
    GTEST_SKIP() << "no [impacts] set in the model folders";
  } else {
    using Set = TypeParam;
    constexpr std::size_t n = Set::kN, p = Set::kSetSize;
    constexpr std::size_t kReferenceStates = 4;
    impactgen::Diagnostics diags(Set::name());
    const auto model = impactgen::load_model(Set::file(), diags);
    ASSERT_TRUE(model) << diags.to_string();
    std::vector<std::size_t> contacts;
    for (std::size_t j = 0; j < p; ++j) contacts.push_back(Set::contact(j));
    for (const Family family : kFamilies) {
      Worst after(label<Set>(family, "reference: |v+_gen - v+_ref|_M / V"));
      Worst inelastic(label<Set>(family, "reference: |u_gen - u_ref|_M / V"));
      Worst impulses(label<Set>(family, "reference: |lambda_k,gen - lambda_k,ref|"));
      Worst gammas(label<Set>(family, "reference: normal velocities before and after"));
      const auto& states = states_of<Set>(family).states;
      for (std::size_t i = 0; i < std::min(kReferenceStates, states.size()); ++i) {
        const SetState<Set>& s = states[i];
        const Outcome<Set> o = run(s, s.params);
        ASSERT_EQ(o.status, ImpactStatus::ok) << describe(s, i);
        const Bounds b = bounds(s, o);
        const impactgen::ReferenceMultiImpact ref =
            impactgen::reference_multi_impact(*model, contacts, exact_state<Set>(s), 50);
        ASSERT_EQ(ref.status, ImpactStatus::ok) << ref.reason << " at " << describe(s, i);
        const MassMetric<double>& m = s.data.metric;
        auto to_vector = [](const std::vector<GiNaC::numeric>& x) {
          Eigen::VectorXd out(static_cast<Eigen::Index>(x.size()));
          for (std::size_t t = 0; t < x.size(); ++t)
            out(static_cast<Eigen::Index>(t)) = x[t].to_double();
          return out;
        };
        if (!b.ambiguous[0]) {
          inelastic.add(m_norm(m, o.u - to_vector(ref.velocities_inelastic)) / b.v0_m, b.u_gen, s,
                        i);
          impulses.add((vec(o.out.lambda_phase1) - to_vector(ref.lambda_phase1)).norm(),
                       b.impulse(0, false), s, i);
        }
        if (!b.ambiguous[0] && !b.ambiguous[1]) {
          const Eigen::VectorXd v_ref = to_vector(ref.velocities_after);
          after.add(m_norm(m, o.v - v_ref) / b.v0_m, b.v_gen, s, i);
          impulses.add((vec(o.out.lambda_phase2) - to_vector(ref.lambda_phase2)).norm(),
                       b.impulse(1, false), s, i);
          for (std::size_t j = 0; j < p; ++j) {
            const Eigen::Index ji = static_cast<Eigen::Index>(j);
            // gamma+ = b_j . v+ + b0_j: |b_j . dv| <= |E_j| |dv|_M, plus its rounding
            const double rounding =
                n * kU * (s.data.B.row(ji).norm() * o.v.norm() + std::abs(s.data.b0(ji)));
            gammas.add(
                std::abs(o.out.normal_velocity_after[j] - ref.normal_velocity_after[j].to_double()),
                m.inverse_norm(s.data.B.row(ji).transpose()) * b.v_gen * b.v0_m + rounding, s, i);
          }
        }
        for (std::size_t j = 0; j < p; ++j) {
          const Eigen::Index ji = static_cast<Eigen::Index>(j);
          gammas.add(
              std::abs(o.out.normal_velocity_before[j] - ref.normal_velocity_before[j].to_double()),
              n * kU * (s.data.B.row(ji).norm() * vec(s.v0).norm() + std::abs(s.data.b0(ji))) +
                  kU * std::abs(ref.normal_velocity_before[j].to_double()),
              s, i);
        }
      }
      after.expect_ok(0);
      inelastic.expect_ok(0);
      impulses.expect_ok(0);
      gammas.expect_ok(static_cast<int>(std::min(kReferenceStates, states.size()) * p));
    }
  }
}

// Complementarity in both phases (theory.md section 3): lambda_k >= 0 exactly (the routine
// clamps), the gap after each phase g1 = B u + b0 and g2 = B v+ + b0 (recomputed from the
// returned velocities) >= -tol_g, and lambda_kj g_kj ~ 0. With the generated phase bounds (file
// comment): tol_g = |E_j| eps V + n u (|b_j| |x| + |b0_j|) (x = u or v+), and since the exact
// lambda* g* = 0, |lambda g| <= |lambda| tol_g + |g| dlambda + tol_g dlambda. The returned
// normal_velocity_after (the phase-2 LCP's gap) is >= 0 exactly and within tol_g of B v+ + b0.
TYPED_TEST(ImpactSetProperties, ComplementarityInBothPhases) {
  if constexpr (kNoTypes<TypeParam>) {
    GTEST_SKIP() << "no [impacts] set in the model folders";
  } else {
    using Set = TypeParam;
    constexpr std::size_t p = Set::kSetSize;
    for (const Family family : kFamilies) {
      Worst signs(label<Set>(family, "lambda_k < 0 or reported gap < 0"));
      Worst gaps(label<Set>(family, "-g_k = -(B x_k + b0) (phase end)"));
      Worst products(label<Set>(family, "|lambda_k g_k|"));
      Worst reported(label<Set>(family, "|normal_velocity_after - (B v+ + b0)|"));
      for_each_outcome<Set>(family, [&](const SetState<Set>& s, std::size_t i,
                                        const Outcome<Set>& o, const Bounds& b) {
        const Eigen::VectorXd* ends[2] = {&o.u, &o.v};
        const std::array<double, p>* lambdas[2] = {&o.out.lambda_phase1, &o.out.lambda_phase2};
        for (int k = 0; k < 2; ++k) {
          const double eps = k == 0 ? b.u_gen : b.v_gen;
          const double dlambda = b.impulse(k, false);
          for (std::size_t j = 0; j < p; ++j) {
            const Eigen::Index ji = static_cast<Eigen::Index>(j);
            const double lambda = (*lambdas[k])[j];
            const double g = s.data.B.row(ji).dot(*ends[k]) + s.data.b0(ji);
            const double tol_g =
                s.geometry.E.row(ji).norm() * eps * b.v0_m +
                Set::kN * kU *
                    (s.data.B.row(ji).norm() * ends[k]->norm() + std::abs(s.data.b0(ji)));
            signs.add(lambda < 0 ? 1.0 : 0.0, 0.5, s, i);
            gaps.add(-g, tol_g, s, i);
            products.add(std::abs(lambda * g),
                         std::abs(lambda) * tol_g + std::abs(g) * dlambda + tol_g * dlambda, s, i);
            if (k == 1) {
              signs.add(o.out.normal_velocity_after[j] < 0 ? 1.0 : 0.0, 0.5, s, i);
              reported.add(std::abs(o.out.normal_velocity_after[j] - g), 2 * tol_g, s, i);
            }
          }
        }
      });
      signs.expect_ok(static_cast<int>(3 * p * kStates));
      gaps.expect_ok(static_cast<int>(2 * p * kStates));
      products.expect_ok(static_cast<int>(2 * p * kStates));
      reported.expect_ok(static_cast<int>(p * kStates));
    }
  }
}

// No contact penetrates after the impact: gamma+_j = b_j . v+ + b0_j >= -(|E_j| eps_v+ V +
// n u (|b_j| |v+| + |b0_j|)), also for the contacts that were separating before (mixed family).
TYPED_TEST(ImpactSetProperties, NoPenetration) {
  if constexpr (kNoTypes<TypeParam>) {
    GTEST_SKIP() << "no [impacts] set in the model folders";
  } else {
    using Set = TypeParam;
    for (const Family family : kFamilies) {
      Worst penetration(label<Set>(family, "-gamma+_j"));
      for_each_outcome<Set>(family, [&](const SetState<Set>& s, std::size_t i,
                                        const Outcome<Set>& o, const Bounds& b) {
        for (std::size_t j = 0; j < Set::kSetSize; ++j) {
          const double gamma = Set::normal_velocity(Set::contact(j), s.q.data(), s.t,
                                                    o.out.velocities_after.data(), s.params);
          const Eigen::Index ji = static_cast<Eigen::Index>(j);
          penetration.add(
              -gamma,
              s.geometry.E.row(ji).norm() * b.v_gen * b.v0_m +
                  Set::kN * kU * (s.data.B.row(ji).norm() * o.v.norm() + std::abs(s.data.b0(ji))),
              s, i);
        }
      });
      penetration.expect_ok(static_cast<int>(Set::kSetSize * kStates));
    }
  }
}

// The kinetic energy E (relative to v*; T itself with fixed constraints) never increases, for
// any restitutions in [0, 1] (theory.md): for e = 1, w = 2u - v0 has |w - v*|_M = |v0 - v*|_M (u
// is the M-projection of v0 onto the cone K, so u . (u - v0) = 0 in the relative frame) and v+
// is the projection of w onto K. E(v+) <= (1 + eps_v)^2 E0 plus the rounding of the two
// energies, for E(v+) recomputed and (with fixed constraints) for the returned
// kinetic_energy_after. The mixed family has separating contacts, where the energy may drop
// (counted: "lost"); so has every state of a set with a restitution below 1.
TYPED_TEST(ImpactSetProperties, KineticEnergyNeverIncreases) {
  if constexpr (kNoTypes<TypeParam>) {
    GTEST_SKIP() << "no [impacts] set in the model folders";
  } else {
    using Set = TypeParam;
    for (const Family family : kFamilies) {
      Worst gain(label<Set>(family, "(E+ - E0) / E0"));
      Counts counts(label<Set>(family, "energy"));
      int checks = 0;
      for_each_outcome<Set>(family, [&](const SetState<Set>& s, std::size_t i,
                                        const Outcome<Set>& o, const Bounds& b) {
        const double e0 = energy(s, vec(s.v0)), e = energy(s, o.v);
        const double bound = 2 * b.v_gen + b.v_gen * b.v_gen + energy_rounding(s, o.v);
        gain.add((e - e0) / e0, bound, s, i);
        ++checks;
        if (s.fixed) {
          gain.add((o.out.kinetic_energy_after - o.out.kinetic_energy_before) / e0, bound, s, i);
          ++checks;
        }
        counts.add((e0 - e) / e0 > bound ? "lost" : "kept");
      });
      gain.expect_ok(checks);
      // without a separating contact the energy is conserved (next test), so nothing is lost
      if (family == Family::approaching && elastic<Set>()) {
        EXPECT_EQ(counts["lost"], 0);
      }
    }
  }
}

// When no closed contact was separating (the approaching family) and every e = 1, theory.md
// section 3: the energy is conserved, phase 2 does nothing and every contact that carried impulse
// has gamma+ = -gamma0. In exact arithmetic q2 = B w + b0 = 2 g1 - gamma0 >= -gamma0 > 0, so the
// empty active set passes first and lambda2 = 0 exactly wherever every -gamma0_j exceeds Delta
// (the error of q2, see Bounds; the other states are counted), and v+ = w = 2u - v0.
// Bounds: |E+ - E0| / E0 as in KineticEnergyNeverIncreases. v+ = u_free - 2 lambda1 R and u =
// u_free - lambda1 R are formed from the same lambda1 and R_j (lambda_total = 2 lambda1 exactly),
// so per coordinate v+ - (2u - v0) = (v0 - u_free) plus the rounding of those sums of P + 1
// terms, (P + 1) u (3 |u_free_i| + 4 S_i) with S_i = sum_j |lambda1_j R_ji|, plus 2 u (|v+_i| +
// 2 |u_i| + |v0_i|) for forming the difference here; v0 - u_free is the bilateral correction of
// the rounding left in C v0 + c (computed here in double, counted twice for its own error). The
// reversal: |gamma+_j + gamma0_j| <= |E_j| (eps_v + eps_u) V + n u (|b_j| (|v+| + |v0|) +
// 2 |b0_j|) for contacts with lambda1_j > 0 (g1_j = 0 there unless phase 1 is ambiguous).
TYPED_TEST(ImpactSetProperties, EnergyConservedWhenNoContactSeparates) {
  if constexpr (kNoTypes<TypeParam>) {
    GTEST_SKIP() << "no [impacts] set in the model folders";
  } else {
    using Set = TypeParam;
    constexpr std::size_t n = Set::kN, p = Set::kSetSize;
    if (!elastic<Set>()) GTEST_SKIP() << "a restitution of the set is below 1";
    Worst conserved(label<Set>(Family::approaching, "|E+ - E0| / E0"));
    Worst mayer(label<Set>(Family::approaching, "lambda2 != 0"));
    Worst moreau(label<Set>(Family::approaching, "|v+_i - (2u - v0)_i|"));
    Worst reversal(label<Set>(Family::approaching, "|gamma+_j + gamma0_j| (carried)"));
    Counts counts(label<Set>(Family::approaching, "phase 2"));
    int carried = 0;
    for_each_outcome<Set>(Family::approaching, [&](const SetState<Set>& s, std::size_t i,
                                                   const Outcome<Set>& o, const Bounds& b) {
      const double e0 = energy(s, vec(s.v0)), e = energy(s, o.v);
      conserved.add(std::abs(e - e0) / e0,
                    2 * b.v_gen + b.v_gen * b.v_gen + energy_rounding(s, o.v), s, i);
      if ((-s.gamma0.array() > b.delta_q[1]).all()) {
        counts.add("lambda2 = 0 expected");
        for (std::size_t j = 0; j < p; ++j)
          mayer.add(o.out.lambda_phase2[j] != 0 ? 1.0 : 0.0, 0.5, s, i);
      } else {
        counts.add("gamma0 within Delta of 0");
      }
      // v0 - u_free and S_i (R_j = -M^-1/2 N T_j^T, lambda1 of the generated result)
      const Eigen::VectorXd v0 = vec(s.v0);
      const MassMetric<double>& m = s.data.metric;
      Eigen::VectorXd correction = Eigen::VectorXd::Zero(v0.size());
      if (s.data.C.rows() > 0) {
        const Eigen::MatrixXd CMinv =
            m.diagonal()
                ? Eigen::MatrixXd(s.data.C * m.masses().cwiseInverse().asDiagonal())
                : Eigen::MatrixXd(
                      m.unit_rows(s.data.C) *
                      m.unit_rows(Eigen::MatrixXd::Identity(v0.size(), v0.size())).transpose());
        correction =
            CMinv.transpose() *
            (CMinv * s.data.C.transpose()).ldlt().solve(Eigen::VectorXd(s.data.C * v0 + s.data.c));
      }
      const Eigen::MatrixXd R =
          -m.from_unit_columns(s.geometry.N * s.geometry.T.transpose());  // n x P, column j = R_j
      const Eigen::VectorXd S = R.cwiseAbs() * vec(o.out.lambda_phase1).cwiseAbs();
      for (Eigen::Index t_i = 0; t_i < v0.size(); ++t_i) {
        const double u_free = std::abs(v0(t_i)) + std::abs(correction(t_i));
        const double bound =
            (p + 1) * kU * (3 * u_free + 4 * S(t_i)) +
            2 * kU * (std::abs(o.v(t_i)) + 2 * std::abs(o.u(t_i)) + std::abs(v0(t_i))) +
            2 * std::abs(correction(t_i));
        moreau.add(std::abs(o.v(t_i) - (2 * o.u(t_i) - v0(t_i))), bound, s, i);
      }
      for (std::size_t j = 0; j < p; ++j) {
        if (!(o.out.lambda_phase1[j] > 0) || b.ambiguous[0]) continue;
        ++carried;
        const Eigen::Index ji = static_cast<Eigen::Index>(j);
        const double gamma = s.data.B.row(ji).dot(o.v) + s.data.b0(ji);
        reversal.add(std::abs(gamma + s.gamma0(ji)),
                     s.geometry.E.row(ji).norm() * (b.v_gen + b.u_gen) * b.v0_m +
                         n * kU *
                             (s.data.B.row(ji).norm() * (o.v.norm() + v0.norm()) +
                              2 * std::abs(s.data.b0(ji))),
                     s, i);
      }
    });
    EXPECT_GE(counts["lambda2 = 0 expected"], static_cast<int>(kStates) - kMaxAmbiguous);
    conserved.expect_ok(static_cast<int>(kStates));
    mayer.expect_ok(static_cast<int>(p) * (static_cast<int>(kStates) - kMaxAmbiguous));
    moreau.expect_ok(static_cast<int>(n * kStates));
    reversal.expect_ok(static_cast<int>(kStates));  // at least one carrying contact per state
    EXPECT_GE(carried, static_cast<int>(kStates));
  }
}

// ---------------------------------------------------------------------------------------------
// Restitution, over the same sets: those whose every contact has its own restitution parameter
// (restitution_parameter_indices; e.g. tests/models/scenes/*_restitution.toml) are run with
// restitutions set through those parameters; the others are skipped.

// e = 0 gives the phase-1 (inelastic) result: q2 = g1 >= 0, so the empty active set passes,
// lambda2 = 0 and lambda_total = lambda1 exactly, and v+ = u bit for bit; u equals the phase 1
// of the same set with e = 1 at the same state (two generated results: 2 eps_u) and the generic
// path with e = 0 (eps_u of both); the contacts that carried impulse stop:
// |b_j . v+ + b0_j| <= |E_j| eps_u V + n u (|b_j| |v+| + |b0_j|); the energy never increases
// (E(u) <= E0).
TYPED_TEST(ImpactSetProperties, ZeroRestitutionGivesPhaseOne) {
  if constexpr (kNoTypes<TypeParam>) {
    GTEST_SKIP() << "no [impacts] set in the model folders";
  } else {
    using Set = TypeParam;
    constexpr std::size_t n = Set::kN, p = Set::kSetSize;
    if (!restitution_parameter_indices<Set>()) GTEST_SKIP() << "restitutions are not parameters";
    std::array<double, p> ones{};
    ones.fill(1.0);
    for (const Family family : kFamilies) {
      Worst exact(label<Set>(family, "e = 0: v+ != u, lambda2 != 0, total != lambda1"));
      Worst phase1(label<Set>(family, "e = 0: |u - u(e = 1)|_M / V"));
      Worst generic(label<Set>(family, "e = 0: |v+ - v+_generic(e = 0)|_M / V"));
      Worst stuck(label<Set>(family, "e = 0: |gamma+_j| of carried contacts"));
      Worst gain(label<Set>(family, "e = 0: (E+ - E0) / E0"));
      int carried = 0;
      for_each_outcome<Set>(
          family,
          [&](const SetState<Set>& s) { return with_restitution(s, std::array<double, p>{}); },
          [&](const SetState<Set>& s, std::size_t i, const Outcome<Set>& o, const Bounds& b) {
            exact.add(o.out.velocities_after != o.out.velocities_inelastic ? 1.0 : 0.0, 0.5, s, i);
            for (std::size_t j = 0; j < p; ++j) {
              exact.add(o.out.lambda_phase2[j] != 0 ? 1.0 : 0.0, 0.5, s, i);
              exact.add(o.out.lambda_total[j] != o.out.lambda_phase1[j] ? 1.0 : 0.0, 0.5, s, i);
            }
            const Outcome<Set> elastic_run = run(s, with_restitution(s, ones));
            ASSERT_EQ(elastic_run.status, ImpactStatus::ok) << describe(s, i);
            const MassMetric<double>& m = s.data.metric;
            phase1.add(m_norm(m, o.u - elastic_run.u) / b.v0_m, 2 * b.u_gen, s, i);
            generic.add(m_norm(m, o.v - o.generic.velocities_after) / b.v0_m, b.u_both, s, i);
            for (std::size_t j = 0; j < p; ++j) {
              if (!(o.out.lambda_phase1[j] > 0) || b.ambiguous[0]) continue;
              ++carried;
              const Eigen::Index ji = static_cast<Eigen::Index>(j);
              stuck.add(
                  std::abs(s.data.B.row(ji).dot(o.v) + s.data.b0(ji)),
                  s.geometry.E.row(ji).norm() * b.u_gen * b.v0_m +
                      n * kU * (s.data.B.row(ji).norm() * o.v.norm() + std::abs(s.data.b0(ji))),
                  s, i);
            }
            const double e0 = energy(s, vec(s.v0));
            gain.add((energy(s, o.v) - e0) / e0,
                     2 * b.u_gen + b.u_gen * b.u_gen + energy_rounding(s, o.v), s, i);
          });
      exact.expect_ok(static_cast<int>((2 * p + 1) * kStates));
      phase1.expect_ok(static_cast<int>(kStates));
      generic.expect_ok(static_cast<int>(kStates));
      stuck.expect_ok(static_cast<int>(kStates));
      gain.expect_ok(static_cast<int>(kStates));
      EXPECT_GE(carried, static_cast<int>(kStates));
    }
  }
}

// Random restitutions, three per state: one e ~ U[0, 1] for all contacts, one e_j ~ U[0, 1] per
// contact, and e_j drawn from {0, 1} per contact. Each matches the generic path with the same
// e_j (the bound uses max e_j), and the energy E never increases for any e_j in [0, 1]: with
// z = v+ = Pi_K(w), w = u + P B^T (e .* lambda1) (relative to v*), |z|_M^2 = <z, w>_M =
// <z, u> + sum_j e_j lambda1_j (b_j . z) <= <z, u> + sum_j lambda1_j (b_j . z) = <z, 2u - v0>
// (b_j . z >= 0, lambda1 >= 0, e_j <= 1) <= |z| |2u - v0| = |z| |v0| (lambda1 . B u = 0). The
// release alone can add energy when the e_j differ (w - u need not be shorter than u - v0 if D
// has off-diagonal entries): counted from the generic path's w, phase 2 takes it back.
TYPED_TEST(ImpactSetProperties, RandomRestitutionMatchesGenericPath) {
  if constexpr (kNoTypes<TypeParam>) {
    GTEST_SKIP() << "no [impacts] set in the model folders";
  } else {
    using Set = TypeParam;
    constexpr std::size_t p = Set::kSetSize;
    if (!restitution_parameter_indices<Set>()) GTEST_SKIP() << "restitutions are not parameters";
    const char* kinds[3] = {"uniform e", "per-contact e", "per-contact e in {0, 1}"};
    for (const Family family : kFamilies) {
      Random rng(seed_of(Set::name(), 3 + static_cast<std::uint64_t>(family)));
      for (int kind = 0; kind < 3; ++kind) {
        Worst generic(label<Set>(family, std::string(kinds[kind]) + ": |v+ - v+_generic|_M / V"));
        Worst gain(label<Set>(family, std::string(kinds[kind]) + ": (E+ - E0) / E0"));
        Counts counts(label<Set>(family, std::string(kinds[kind]) + ": release E(w)"));
        auto draw = [&](const SetState<Set>& s) {
          std::array<double, p> e{};
          e.fill(rng.uniform());
          for (double& x : e) x = kind == 0 ? x : kind == 1 ? rng.uniform() : rng.uniform() < 0.5;
          return with_restitution(s, e);
        };
        for_each_outcome<Set>(
            family, draw,
            [&](const SetState<Set>& s, std::size_t i, const Outcome<Set>& o, const Bounds& b) {
              generic.add(m_norm(s.data.metric, o.v - o.generic.velocities_after) / b.v0_m,
                          b.v_both, s, i);
              const double e0 = energy(s, vec(s.v0));
              const double bound = 2 * b.v_gen + b.v_gen * b.v_gen + energy_rounding(s, o.v);
              gain.add((energy(s, o.v) - e0) / e0, bound, s, i);
              counts.add((energy(s, o.generic.w) - e0) / e0 > bound ? "gained" : "kept");
            });
        generic.expect_ok(static_cast<int>(kStates));
        gain.expect_ok(static_cast<int>(kStates));
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Every scene tests/models/scenes/<base>_restitution.toml (the <base> model with restitution =
// "e_<contact>" parameters, defaults 1, after the base's parameters) against its <base>: each
// scene set with the base's set of the same name (RestitutionScenes, from the file names).

// the scene's set S with the base's set of the same name (void if none)
template <typename Pair, typename S>
struct SceneSetPair {
  using Scene = TestSet<typename Pair::Scene, S>;
  using BaseSet = typename FindByName<S, typename Pair::Base::ImpactSets>::type;
  using Base = std::conditional_t<
      std::is_void_v<BaseSet>, void,
      TestSet<typename Pair::Base, std::conditional_t<std::is_void_v<BaseSet>, S, BaseSet>>>;
  // the test names: the scene set's
  static std::string name() { return Scene::name(); }
};

// keeps the pairs whose base has the set
template <typename P>
struct HasBase : std::bool_constant<!std::is_void_v<typename P::Base>> {};

template <typename Pairs>
struct AllSceneSetPairs;
template <typename... Pair>
struct AllSceneSetPairs<impactgen::TypeList<Pair...>> {
  using type = typename Filter<
      HasBase, typename Concat<typename Bind<
                   SceneSetPair, Pair, typename Pair::Scene::ImpactSets>::type...>::type>::type;
};

template <typename Pair>
class RestitutionScene : public ::testing::Test {};

TYPED_TEST_SUITE(RestitutionScene,
                 typename GtestTypes<typename AllSceneSetPairs<RestitutionScenes>::type>::type,
                 TypeName);

// the base model's parameters of scene parameters: the scene's without its restitution
// parameters, in order
template <typename Base, typename Scene>
typename Base::template Parameters<double> base_parameters(
    const typename Scene::template Parameters<double>& scene) {
  const std::array<bool, Scene::kP> restitution = restitution_parameters<Scene>();
  const auto values = parameter_values<Scene, double>(scene);
  typename Base::template Parameters<double> out{};
  std::size_t j = 0;
  for_each_parameter<Base::kP>(out, [&](double& x) {
    while (restitution[j]) ++j;
    x = values[j++];
  });
  return out;
}

// the same state in the base model
template <typename Base, typename Scene>
SetState<Base> base_state(const SetState<Scene>& s) {
  SetState<Base> o;
  o.family = s.family;
  o.t = s.t;
  o.q = s.q;
  o.v0 = s.v0;
  o.params = base_parameters<Base, Scene>(s.params);
  complete_set_state(o);
  return o;
}

// The restitution parameters reach the set routine in set order (each is the restitution of its
// own contact), the scene's other parameters are the base's (same defaults, same order), and with
// the restitution defaults (1) the scene equals the base (two generated results: twice the
// generated bound).
TYPED_TEST(RestitutionScene, EqualsItsBaseModelAtDefaultRestitutions) {
  if constexpr (kNoTypes<TypeParam>) {
    GTEST_SKIP() << "no scene <base>_restitution.toml with its base model";
  } else {
    using Scene = typename TypeParam::Scene;
    using Base = typename TypeParam::Base;
    constexpr std::size_t p = Scene::kSetSize;
    static_assert(Base::kSetSize == p && Base::kN == Scene::kN);
    ASSERT_TRUE(restitution_parameter_indices<Scene>()) << "restitutions are not parameters";
    const std::array<bool, Scene::kP> restitution = restitution_parameters<Scene>();
    ASSERT_EQ(static_cast<std::size_t>(std::count(restitution.begin(), restitution.end(), true)) +
                  Base::kP,
              Scene::kP);
    for (std::size_t j = 0; j < p; ++j) EXPECT_EQ(Scene::contact(j), Base::contact(j));
    const auto& states = states_of<Scene>(Family::mixed).states;
    std::array<double, p> distinct{};
    for (std::size_t j = 0; j < p; ++j) distinct[j] = static_cast<double>(j + 1) / (p + 1);
    EXPECT_EQ(Scene::restitutions(with_restitution(states[0], distinct)), distinct);
    EXPECT_EQ((parameter_values<Base, double>(
                  base_parameters<Base, Scene>(typename Scene::template Parameters<double>{}))),
              (parameter_values<Base, double>(typename Base::template Parameters<double>{})));
    std::array<double, p> ones{};
    ones.fill(1.0);
    Worst same(label<Scene>(Family::mixed, "e = 1: |v+_scene - v+_base|_M / V"));
    for (std::size_t i = 0; i < states.size(); ++i) {
      const SetState<Scene>& s = states[i];
      EXPECT_EQ(Scene::restitutions(s.params), ones);
      const Outcome<Scene> scene = run(s);
      const Outcome<Base> base = run(base_state<Base>(s));
      ASSERT_EQ(scene.status, ImpactStatus::ok) << describe(s, i);
      ASSERT_EQ(base.status, ImpactStatus::ok) << describe(s, i);
      const Bounds b = bounds(s, scene);
      same.add(m_norm(s.data.metric, scene.v - base.v) / b.v0_m, 2 * b.v_gen, s, i);
    }
    same.expect_ok(static_cast<int>(kStates));
  }
}

// ---------------------------------------------------------------------------------------------
// Every one-contact set (e.g. tests/models/scenes/double_pendulum_single.toml and
// pendulum_single.toml: [impacts] single = ["wall"], qr and cofactor strategy) against the core
// one-contact routine of its contact, over the admissible states of admissible_states.hpp. For
// one contact the law is (1.3): lambda1 = nu = -gamma0 / D with D = |P b|_M^2, lambda2 = 0
// exactly (q2 = D e lambda1 = -e gamma0 >= 0: the empty set passes) and lambda_total =
// (1 + e) lambda1 (exactly 2 lambda1 for e = 1); the paper's mu (M (v - v0) + C^T lambda + mu b
// = 0) is -lambda_total. Bounds: the core routine's tol_gen = 16 n kappa u with kappa =
// (cond(a) + 1) / sqrt(nr) (cofactor) or (cond(J) + 1) / sqrt(nr) (qr), as in
// test_model_properties.cpp, plus the set routine's eps_v (file comment, P = 1: rho^2 = 1/nr,
// cond(T) = 1); mu within tol_gen |mu| plus the set's impulse bound. The set routine reports the
// conditioning of expected_conditioning (projection and normal ratio).

template <typename Set>
struct OneContact : std::bool_constant<Set::kSetSize == 1> {};

using OneContactSets = typename Filter<OneContact, AllSets>::type;

template <typename Set>
class OneContactSet : public ::testing::Test {};

TYPED_TEST_SUITE(OneContactSet, typename GtestTypes<OneContactSets>::type, TypeName);

// the admissible state as a state of the one-contact set
template <typename Set, typename Core>
SetState<Set> as_set_state(const AdmissibleState<Core>& a) {
  SetState<Set> s;
  s.family = Family::approaching;
  s.t = a.t;
  s.q = a.q;
  s.v0 = a.v0;
  s.params = a.params;
  complete_set_state(s);
  return s;
}

// the one-contact states of the set's contact, generated once
template <typename Set>
const StateSet<TestModel<typename Set::Generated>>& single_states() {
  using Core = TestModel<typename Set::Generated>;
  static const StateSet<Core> set =
      admissible_states<Core>(Set::contact(0), kStates, seed_of(Set::name(), 4));
  return set;
}

TYPED_TEST(OneContactSet, EqualsTheCoreRoutine) {
  if constexpr (kNoTypes<TypeParam>) {
    GTEST_SKIP() << "no one-contact [impacts] set in the model folders";
  } else {
    using Set = TypeParam;
    using Core = TestModel<typename Set::Generated>;
    constexpr std::size_t n = Set::kN;
    const std::size_t contact = Set::contact(0);
    const StateSet<Core>& set = single_states<Set>();
    ASSERT_EQ(set.states.size(), kStates);
    Worst velocity(Set::name() + ": |v+_set - v_core|_M / V");
    Worst generic(Set::name() + ": |v+_set - v+_generic|_M / V");
    Worst impulse(Set::name() + ": |lambda_total + mu|");
    Worst exact(Set::name() + ": lambda2 != 0, total != (1 + e) lambda1, not carried");
    Worst normal(Set::name() + ": normal velocities, set vs core");
    Worst energy_check(Set::name() + ": T+_set, conserved (e = 1, fixed) or vs T(v+)");
    Worst conditioning(Set::name() + ": conditioning, set vs expected_conditioning");
    for (std::size_t i = 0; i < set.states.size(); ++i) {
      const AdmissibleState<Core>& a = set.states[i];
      const SetState<Set> s = as_set_state<Set>(a);
      typename Core::template Result<double> core;
      ASSERT_EQ(Core::impact(contact, a.q.data(), a.t, a.v0.data(), a.params, &core),
                ImpactStatus::ok);
      const Outcome<Set> o = run(s);
      ASSERT_EQ(o.status, ImpactStatus::ok) << describe(s, i);
      ASSERT_EQ(o.generic.status, ImpactStatus::ok) << describe(s, i);
      const Bounds b = bounds(s, o);
      const double cond = Core::kQr ? a.cond.cond_j : a.cond.cond_j * a.cond.cond_j;
      const double tol_gen = 16 * n * (cond + 1) / std::sqrt(a.cond.normal_ratio) * kU;
      const double e = o.e[0];
      const MassMetric<double>& m = s.data.metric;
      velocity.add(m_norm(m, o.v - vec(core.velocities_after)) / b.v0_m,
                   tol_gen * a.scale / b.v0_m + b.v_gen, s, i);
      generic.add(m_norm(m, o.v - o.generic.velocities_after) / b.v0_m, b.v_both, s, i);
      impulse.add(std::abs(o.out.lambda_total[0] + core.mu),
                  tol_gen * std::abs(core.mu) + (1 + e) * b.impulse(0, false) + b.impulse(1, false),
                  s, i);
      exact.add(o.out.lambda_phase2[0] != 0 ? 1.0 : 0.0, 0.5, s, i);
      // (1 + e) lambda1 + 0: exact for e = 1 (doubling), else one rounding of each of 1 + e and
      // the product
      const double total = (1 + e) * o.out.lambda_phase1[0];
      exact.add(std::abs(o.out.lambda_total[0] - total), e == 1 ? 0.0 : 4 * kU * std::abs(total), s,
                i);
      exact.add(o.out.carried_impulse[0] ? 0.0 : 1.0, 0.5, s, i);
      const double e_norm = s.geometry.E.row(0).norm(), b_norm = s.data.B.row(0).norm();
      const double b0 = std::abs(s.data.b0(0));
      normal.add(std::abs(o.out.normal_velocity_before[0] - core.normal_velocity_before),
                 2 * n * kU * (b_norm * vec(a.v0).norm() + b0), s, i);
      normal.add(
          std::abs(o.out.normal_velocity_after[0] - core.normal_velocity_after),
          e_norm * (tol_gen * a.scale + b.v_gen * b.v0_m) + 2 * n * kU * (b_norm * o.v.norm() + b0),
          s, i);
      const double t0 = Core::energy(a.q.data(), a.t, a.v0.data(), a.params);
      if (e == 1 && s.fixed) {
        energy_check.add(std::abs(o.out.kinetic_energy_after - t0) / t0,
                         2 * b.v_gen + b.v_gen * b.v_gen + energy_rounding(s, o.v), s, i);
      } else {  // the reported energy is T(v+), to the rounding of two energies
        const double t = Core::energy(a.q.data(), a.t, o.out.velocities_after.data(), a.params);
        energy_check.add(std::abs(o.out.kinetic_energy_after - t), two_energies_rounding(s, t, o.v),
                         s, i);
      }
      const auto [expected, bound] = expected_conditioning(s);
      conditioning.add(std::abs(o.out.conditioning() - expected) / expected, bound, s, i);
    }
    velocity.expect_ok(static_cast<int>(kStates));
    generic.expect_ok(static_cast<int>(kStates));
    impulse.expect_ok(static_cast<int>(kStates));
    exact.expect_ok(static_cast<int>(3 * kStates));
    normal.expect_ok(static_cast<int>(2 * kStates));
    energy_check.expect_ok(static_cast<int>(kStates));
    conditioning.expect_ok(static_cast<int>(kStates));
  }
}

// Statuses agree: approaching gives ok in both (above); -v0, v0 = 0 and v0 reflected in the
// contact (where not approaching) give not_approaching in both with the velocities unchanged and
// zero impulses; a NaN or an infinity in any input gives non_finite_input in both.
TYPED_TEST(OneContactSet, StatusesAgreeWithTheCoreRoutine) {
  if constexpr (kNoTypes<TypeParam>) {
    GTEST_SKIP() << "no one-contact [impacts] set in the model folders";
  } else {
    using Set = TypeParam;
    using Core = TestModel<typename Set::Generated>;
    constexpr std::size_t n = Set::kN;
    const std::size_t contact = Set::contact(0);
    const StateSet<Core>& set = single_states<Set>();
    for (std::size_t i = 0; i < 32; ++i) {
      const AdmissibleState<Core>& a = set.states[i];
      const Eigen::VectorXd v0 = vec(a.v0), m_inv_b = a.data.metric.solve(a.data.b);
      const Eigen::VectorXd reflected = v0 - 2 * a.gamma0 / a.data.b.dot(m_inv_b) * m_inv_b;
      std::array<double, n> reversed{}, zero{}, mirrored{};
      for (std::size_t t = 0; t < n; ++t) {
        reversed[t] = -a.v0[t];
        mirrored[t] = reflected(static_cast<Eigen::Index>(t));
      }
      for (const std::array<double, n>& v : {reversed, zero, mirrored}) {
        if (Core::normal_velocity(contact, a.q.data(), a.t, v.data(), a.params) < 0) continue;
        typename Core::template Result<double> core;
        typename Set::template Result<double> multi;
        EXPECT_EQ(Core::impact(contact, a.q.data(), a.t, v.data(), a.params, &core),
                  ImpactStatus::not_approaching);
        EXPECT_EQ(Set::impact(a.q.data(), a.t, v.data(), a.params, &multi),
                  ImpactStatus::not_approaching);
        EXPECT_EQ(core.velocities_after, v);
        EXPECT_EQ(multi.velocities_after, v);
        EXPECT_EQ(core.mu, 0.0);
        EXPECT_EQ(multi.lambda_total[0], 0.0);
        EXPECT_EQ(multi.normal_velocity_before[0], core.normal_velocity_before);
      }
      for_each_non_finite_input<Set>(
          a.q, a.t, a.v0, a.params,
          [&](const auto& q, double t, const auto& v, const auto& params, std::size_t j,
              double bad) {
            typename Core::template Result<double> core;
            typename Set::template Result<double> multi;
            EXPECT_EQ(Core::impact(contact, q.data(), t, v.data(), params, &core),
                      ImpactStatus::non_finite_input)
                << "input " << j << " = " << bad;
            EXPECT_EQ(Set::impact(q.data(), t, v.data(), params, &multi),
                      ImpactStatus::non_finite_input)
                << "input " << j << " = " << bad;
          });
    }
  }
}

// Near a configuration where the contact normal lies in the span of the constraint normals (the
// pendulum's wall nearly perpendicular to the bob's path, its normal at angle delta to the rod:
// nr = sin^2 delta), the cofactor set routine must stay within its reported error, like
// impact_wall (error ~ u / sqrt(nr)). Regression: it once formed D = -b . R (relative error
// u / nr) with a conditioning covering only the bilateral rows, and returned ok with v+ 30 %
// off at delta = 1e-8. D is now sum m R_j R_l and the set's conditioning includes the least
// normal ratio. (A regression at one geometry of tests/models/scenes/pendulum_single.toml.)
TEST(OneContactSetCofactor, NearlyUnstrikeableContactWithinTheReportedError) {
  using Set = TestSet<pendulum_single::Model, pendulum_single::ImpactSet_single>;
  using Core = TestModel<pendulum_single::Model>;
  constexpr double n = Set::kN, eps = std::numeric_limits<double>::epsilon();
  const double theta = 0.7;
  for (const double delta : {1e-7, 1e-8}) {
    // bob on the unit circle at angle theta; radial and tangent directions there
    const double rx = std::sin(theta), ry = -std::cos(theta), tx = -ry, ty = rx;
    Set::Parameters<double> params;
    const std::array<double, 2> q = {rx, ry};
    params.nx = -rx * std::cos(delta) + tx * std::sin(delta);
    params.ny = -ry * std::cos(delta) + ty * std::sin(delta);
    params.c = -(params.nx * q[0] + params.ny * q[1]);
    const std::array<double, 2> v0 = {-tx, -ty};  // along the path, approaching the wall
    ASSERT_LT(Core::normal_velocity(0, q.data(), 0.0, v0.data(), params), 0.0);
    Core::Result<double> core;
    Set::Result<double> multi;
    ASSERT_EQ(Core::impact(0, q.data(), 0.0, v0.data(), params, &core), ImpactStatus::ok);
    const ImpactStatus status = Set::impact(q.data(), 0.0, v0.data(), params, &multi);
    if (status != ImpactStatus::ok) continue;  // degenerate is a correct answer too
    double err = 0;
    for (std::size_t i = 0; i < 2; ++i)
      err += std::pow(multi.velocities_after[i] - core.velocities_after[i], 2);
    EXPECT_LE(std::sqrt(err) / std::hypot(v0[0], v0[1]),
              n * (multi.conditioning() + core.conditioning()) * eps)
        << "delta = " << delta << ": ok with conditioning " << multi.conditioning()
        << ", T+ / T0 = " << multi.kinetic_energy_after / multi.kinetic_energy_before;
  }
}

}  // namespace
