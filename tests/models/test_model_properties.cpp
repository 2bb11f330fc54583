// @file test_model_properties.cpp: properties of every generated model's one-contact impact
// routines over many random admissible states (tests/support/admissible_states.hpp), typed over
// every model of models/ (ExampleModels: model_lists.hpp, written at configure time from the
// folder) and run over every contact of each. Moving constraints (the states draw a t), velocity
// constraints (v0 satisfies C v + c = 0 for every bilateral row) and restitutions other than 1
// are part of the law checked.
//
// Error bounds. With C every velocity-level bilateral row (the constraint gradients G, then the
// velocity constraints), J = C M^-1/2, a = J J^T (cond(a) = cond(J)^2, both from Eigen's
// JacobiSVD per state), c = M^-1/2 b and the normal ratio nr = |P b|_M^2 / |c|^2 (sin^2 of the
// angle between c and the row space of J), errors are measured in the kinetic metric relative to
// the state's velocity scale V = max(|v0|_M, |gamma0| / (|c| sqrt(nr))) (admissible_states.hpp;
// V = |v0|_M without offsets, and the impact's change of velocity has |dv|_M <= 2 V):
// err(v) = |v - v_exact|_M / V, bounded by tol = C n kappa u (u = epsilon / 2 of the scalar, n
// coordinates) with kappa depending on the method:
//
//   cofactor form (generated):   kappa_cof = (cond(a) + 1) / sqrt(nr)
//     Rounding C, b, 1/m (<= 3 operations per entry) and forming the Gram sums a, a_b (n terms)
//     perturbs the data by <= (n + 3) u relative. The tangent part t = c - J^T a^-1 J c of c
//     absorbs an error |J^T a^-1 da a^-1 J c| <= cond(a) |da| / |a| |c| from a perturbation da of
//     a (the cofactor solve is forward stable for these small k: each cofactor and A is a sum of
//     few products of Gram entries bounded by sqrt(a_aa a_bb)), i.e. a relative error
//     (cond(a) + 1) (n + 3) u / sqrt(nr) since |t| = sqrt(nr) |c|. dv = -(1 + e) (gamma0 / |t|)
//     t^ with t^ = t / |t| (in w = M^1/2 v), |dv|_M <= 2 V: the direction error enters twice
//     (t^ and gamma0 / |t|), the size of the change doubles it again, so err <= 4 (n + 3) u
//     kappa_cof <= 16 n u kappa_cof; gamma0 = b.v0 + b0 adds n u (|b| |v0| + |b0|) / |t|, below
//     that for these states.
//   generic QR (generic_impact) and the generated orthogonal strategies (MGS or Householder
//   QR of J, backward stable):    kappa_qr = (cond(J) + 1) / sqrt(nr)
//     the same argument for a backward-stable projection (Householder QR of J^T) where the
//     error of t is cond(J) u |c| instead of cond(a) u |c|.
//   A generated routine is held to its own strategy's bound, kappa_gen.
//   KKT / two-phase:              kappa_kkt = cond(a) + 1 / nr
//     FullPivLU of the equilibrated (n + k + 1) KKT matrix (backward error ~ (n + k + 1) u <= 2 n
//     u, growth ~1) has cond ~ 1 / sigma_min([J~; c~])^2 ~ max(cond(a), 1 / nr) (J~, c~: the
//     rows of J and c normalised): the KKT form squares the conditioning of the projection.
// C = 16 for all three. Measured maxima of err / (n u kappa) over the states of this file (and
// over 4000 per contact with mass ratios up to 1e12, cond(J) up to 1e4) are
// ~1.6 (cofactor; ~1.7 in float), ~2.4 (QR) and ~3.6 (KKT): C leaves a margin of 4..10, while
// mutations of a generated header (one velocity or mu off by 1e-12 relative, one multiplier by
// 1e-10, one long double intermediate rounded through double) each fail several properties.
// A comparison of two methods uses the sum of their bounds. The generic paths have no
// restitution: they give the e = 1 impact, rescaled here to e (dv times (1 + e) / 2, which adds
// a few u, within the constant). The float (u = 2^-24) and long double (u = 2^-64)
// instantiations use the same bounds with their u: the inputs rounded to float perturb q, t, v0,
// params by u relative, within the (n + 3) u data term. The high-precision reference
// (generator/reference_impact.hpp) is exact for these rational models.
// Derived checks (normal velocity, energy, bilateral constraints, minimum property, KKT
// residual, state residuals) propagate err <= tol through the quantity checked; each states its
// bound.
//
// Long on purpose (~1,200 lines): 16 typed tests of one subject sharing the error model above and
// its helpers (kinetic-metric errors, the velocity scale, the reference draws); apart, each file
// would repeat them.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "admissible_states.hpp"
#include "fixture.hpp"
#include "impact_bounds.hpp"
#include "impact_reference.hpp"
#include "impactgen/analysis/front_end.hpp"
#include "impactgen/generic_impact.hpp"
#include "impactgen/impact_checks.hpp"
#include "impactgen/model/diagnostics.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/reference/reference_impact.hpp"
#include "impactgen/reference/state_file.hpp"
#include "mass_metric.hpp"
#include "metric_paths.hpp"
#include "model_adapter.hpp"
#include "model_lists.hpp"
#include "plain_routine_reference.hpp"
#include "reference_metric.hpp"
#include "running_error.hpp"
#include "seeds.hpp"
#include "type_lists.hpp"
#include "worst_ratio.hpp"

namespace {

using impactgen::ImpactStatus;
using namespace impactgen_test;
using LD = long double;

constexpr std::size_t kStatesPerContact = 512;  // per model and contact
constexpr std::size_t kStressStates = 256;      // per model and contact, wide mass ratios
constexpr double kStressMassFactor = 1e3;       // mass parameters scaled within [1e-3, 1e3]
constexpr std::size_t kStatusStates = 16;       // states used for the status properties
constexpr std::size_t kReferenceStates = 6;     // states compared with the exact reference
constexpr int kCompetitorsPerState = 8;

// ---------------------------------------------------------------------------------------------
// States, cached per model.

// a fixed seed per model and contact
std::uint64_t seed_of(const std::string& name, std::size_t contact) {
  return name_seed(name) ^ (0x9e3779b97f4a7c15ull * (contact + 1));
}

// the states of every contact of the model
template <typename Model>
const std::vector<StateSet<Model>>& state_sets() {
  static const std::vector<StateSet<Model>> sets = [] {
    std::vector<StateSet<Model>> out;
    for (std::size_t c = 0; c < Model::kContacts; ++c)
      out.push_back(admissible_states<Model>(c, kStatesPerContact, seed_of(Model::name(), c)));
    return out;
  }();
  return sets;
}

// states with wide mass ratios (up to 1e6 between two masses): cond(J) up to ~1e3
template <typename Model>
const std::vector<StateSet<Model>>& stress_sets() {
  static const std::vector<StateSet<Model>> sets = [] {
    std::vector<StateSet<Model>> out;
    for (std::size_t c = 0; c < Model::kContacts; ++c)
      out.push_back(admissible_states<Model>(c, kStressStates, seed_of(Model::name(), c) + 1000,
                                             kStressMassFactor));
    return out;
  }();
  return sets;
}

// ---------------------------------------------------------------------------------------------
// Small numeric helpers.

// an array copy of an Eigen vector of size N
template <typename S, std::size_t N>
std::array<S, N> arr(const Eigen::VectorX<S>& v) {
  std::array<S, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = v(static_cast<Eigen::Index>(i));
  return out;
}

// |w|_M = sqrt(w^T M w) (sum m w^2 for v1), in long double
template <typename S>
LD m_norm(const MassMetric<double>& metric, const Eigen::VectorX<S>& w) {
  return metric.norm(w);
}

// |x - y|_M, differences formed in long double
template <typename S, typename T>
double m_dist(const MassMetric<double>& metric, const Eigen::VectorX<S>& x,
              const Eigen::VectorX<T>& y) {
  return static_cast<double>(m_norm<LD>(metric, x.template cast<LD>() - y.template cast<LD>()));
}

// |c| = |b|_{M^-1}, c = M^-1/2 b (a gradient in the kinetic metric: |b.w| <= |c| |w|_M)
double inv_m_norm(const MassMetric<double>& metric, const Eigen::VectorXd& b) {
  return metric.inverse_norm(b);
}

// the generated routine in scalar S at the state (inputs converted from double)
template <typename Model, typename S>
struct Generated {
  ImpactStatus status = ImpactStatus::degenerate;
  typename Model::template Result<S> result{};
  Eigen::VectorX<S> v, lambda;  // velocities_after, multipliers (every bilateral row)
};

template <typename Model, typename S>
Generated<Model, S> generated(const AdmissibleState<Model>& s) {
  Generated<Model, S> g;
  const auto q = convert<S>(s.q), v0 = convert<S>(s.v0);
  const auto params = convert_parameters<Model, S, double>(s.params);
  g.status = Model::impact(s.contact, q.data(), static_cast<S>(s.t), v0.data(), params, &g.result);
  g.v = vec(g.result.velocities_after);
  g.lambda.resize(static_cast<Eigen::Index>(Model::kR));
  for (std::size_t a = 0; a < Model::kR; ++a)
    g.lambda(static_cast<Eigen::Index>(a)) = g.result.multipliers[a];
  return g;
}

// The generic path's result with restitution e: the generic routines give the e = 1 impact, and
// the impact is linear in (1 + e) (dv, lambda and mu all scale by (1 + e) / 2).
template <typename S>
struct GenericResult {
  ImpactStatus status = ImpactStatus::degenerate;
  Eigen::VectorX<S> v, lambda;
  S mu = 0;
};

template <typename S>
GenericResult<S> with_restitution(const impactgen::GenericImpact<S>& r, const Eigen::VectorX<S>& v0,
                                  S e) {
  GenericResult<S> out;
  out.status = r.status;
  const S f = (1 + e) / 2;
  out.v = v0 + f * (r.velocities_after - v0);
  out.lambda = f * r.multipliers;
  out.mu = f * r.mu;
  return out;
}

// generic_impact (Householder QR) at the state, in double
template <typename Model>
GenericResult<double> generic(const AdmissibleState<Model>& s) {
  const Eigen::VectorXd v0 = vec(s.v0);
  return with_restitution<double>(
      generic_impact_in(s.data.metric, s.data.C, s.data.b, v0, s.data.b0), v0, s.data.e);
}

// the generic QR path in long double on data evaluated in long double: an accurate reference
// (error <= tol(kappa_qr, n, 2^-64), ~2000 times below the double bounds)
template <typename Model>
GenericResult<LD> accurate(const AdmissibleState<Model>& s) {
  const auto q = convert<LD>(s.q);
  const auto params = convert_parameters<Model, LD, double>(s.params);
  const ModelData<LD> d = model_data<Model, LD>(s.contact, q.data(), static_cast<LD>(s.t), params);
  const Eigen::VectorX<LD> v0 = vec(convert<LD>(s.v0));
  return with_restitution<LD>(generic_impact_in(d.metric, d.C, d.b, v0, d.b0), v0, d.e);
}

// The conditioning the generated routine reports, from the state's data: kappa_M / (d sqrt(nr))
// (cofactor) or kappa_M / sqrt(d nr) (qr, householder), d = A / prod a_aa = det(a) / prod a_aa
// (Hadamard ratio of the Gram matrix, 1 without rows), nr the normal ratio and kappa_M =
// |H|_F tr(H^-1) for a v2 model with a non-diagonal M, else 1 (symbolic_impact.cpp)
template <typename Model>
double expected_conditioning(const AdmissibleState<Model>& s) {
  const double mass = s.data.metric.condition_bound(), nr = s.cond.normal_ratio;
  double d = 1;
  if (Model::kR > 0) {
    const Eigen::MatrixXd J = s.data.metric.unit_rows(s.data.C);
    const Eigen::MatrixXd a = J * J.transpose();
    d = a.determinant() / a.diagonal().prod();
  }
  return mass * (Model::kQr ? 1 / std::sqrt(d * nr) : 1 / (d * std::sqrt(nr)));
}

// bound on |C_a v0 + c_a| at the state: the tolerance it was accepted with (admissible_states)
template <typename Model>
double tangent_rounding(const AdmissibleState<Model>& s, Eigen::Index a) {
  return velocity_tolerance(s.data.C, s.data.c, a, vec(s.v0), s.mass_ratio);
}

// text of a state, for failure messages
template <typename Model>
std::string describe(const AdmissibleState<Model>& s, std::size_t index) {
  std::ostringstream out;
  out.precision(17);
  out << Model::name() << "/" << Model::contact_name(s.contact) << " state " << index;
  if (Model::kUsesTime) out << ": t = " << s.t << ",";
  out << " q = (";
  for (std::size_t i = 0; i < Model::kN; ++i) out << (i ? ", " : "") << s.q[i];
  out << "), v0 = (";
  for (std::size_t i = 0; i < Model::kN; ++i) out << (i ? ", " : "") << s.v0[i];
  out << "), parameters = (";
  const auto p = parameter_values<Model, double>(s.params);
  for (std::size_t j = 0; j < Model::kP; ++j) out << (j ? ", " : "") << p[j];
  out << "), e = " << s.data.e << ", cond(J) = " << s.cond.cond_j
      << ", normal ratio = " << s.cond.normal_ratio << ", approach ratio = " << s.approach_ratio;
  return out.str();
}

// The largest observed / bound of a property over many states, with the state it came from.
class Worst : public WorstRatio {
 public:
  using WorstRatio::WorstRatio;
  template <typename Model>
  void add(double observed, double bound, const AdmissibleState<Model>& s, std::size_t index) {
    record(observed, bound, [&] { return describe(s, index); });
  }
};

// "<model>/<contact>: what"
template <typename Model>
std::string label(std::size_t contact, const char* what) {
  return Model::name() + "/" + Model::contact_name(contact) + ": " + what;
}

// ---------------------------------------------------------------------------------------------
// The typed suite: TypeParam is a generated `struct Model`.

template <typename Generated>
class ModelProperties : public ::testing::Test {};

TYPED_TEST_SUITE(ModelProperties, ExampleModels, TypeName);

// The generator of the states delivers what it promises, with bounded rejects.
TYPED_TEST(ModelProperties, AdmissibleStatesAreAdmissible) {
  using Model = TestModel<TypeParam>;
  const double length = length_of<Model>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    const StateSet<Model>& set = state_sets<Model>()[c];
    const GenerationStats& st = set.stats;
    SCOPED_TRACE(label<Model>(c, "state generation"));
    ASSERT_EQ(set.states.size(), kStatesPerContact);
    // Degenerate draws (no convergence, ill-conditioned, not approaching, grazing) are rare for
    // these models: at most a quarter of all attempts; penetrating draws that the repair could
    // not fix at most three quarters. The velocities always meet their construction bound.
    EXPECT_LE(st.projection_failures + st.ill_conditioned + st.not_approaching + st.grazing,
              st.attempts / 4)
        << "projection failures " << st.projection_failures << ", ill-conditioned "
        << st.ill_conditioned << ", not approaching " << st.not_approaching << ", grazing "
        << st.grazing << " of " << st.attempts;
    EXPECT_LE(st.penetrating, 3 * st.attempts / 4);
    EXPECT_EQ(st.velocity_failures, 0);
    EXPECT_LE(st.max_manifold_residual, kManifoldTolerance);
    int perturbed = 0;
    for (std::size_t i = 0; i < set.states.size(); ++i) {
      const AdmissibleState<Model>& s = set.states[i];
      perturbed += s.perturbed;
      EXPECT_TRUE(s.data.metric.positive_definite());
      EXPECT_LE(std::abs(s.t), Model::kUsesTime ? length : 0.0);
      const Eigen::VectorXd v0 = vec(s.v0);
      const double gamma0 = Model::normal_velocity(c, s.q.data(), s.t, s.v0.data(), s.params);
      EXPECT_LT(gamma0, 0) << describe(s, i);
      EXPECT_GE(-s.gamma0, kMinApproachRatio * (s.data.b.norm() * v0.norm() + std::abs(s.data.b0)) *
                               (1 - 1e-12));
      // admissible: C v0 + c = 0 up to the rounding of its construction
      EXPECT_LE(velocity_residual_ratio(s.data.C, s.data.c, v0, s.mass_ratio), 1.0)
          << describe(s, i);
      for (std::size_t j = 0; j < Model::kContacts; ++j) {
        if (j != c) {
          EXPECT_GE(Model::phi(j, s.q.data(), s.t, s.params), 0.0) << describe(s, i);
        }
      }
      EXPECT_LE(s.cond.cond_j, kMaxCondJ);
      EXPECT_GE(s.cond.normal_ratio, kMinNormalRatio);
      EXPECT_GE(s.data.e, 0.0);
      EXPECT_LE(s.data.e, 1.0);
    }
    EXPECT_EQ(perturbed, static_cast<int>(kStatesPerContact / 2));
    if (std::getenv("IMPACTGEN_TEST_VERBOSE") != nullptr)
      std::printf("  %-66s L = %.3g, %d attempts, %d repaired\n",
                  label<Model>(c, "state generation").c_str(), length, st.attempts, st.repaired);
  }
}

// (0) state_residuals (r: f(q, t), then C v + c for every bilateral row, then every contact's
// phi) at every admissible state, evaluated with Bounded (running_error.hpp): r.value is the
// double routine's result and r.error bounds |r.value - r at the stored state, exactly| (the
// unit roundoff times the magnitudes of the routine's terms, propagated through its operations:
// the conditioning of the evaluation). The same quantities from the separate routines
// (constraint_residuals; bilateral_rows and bilateral_offsets applied to v0; phi), also in
// Bounded, must agree with each row within the sum of both error bounds. The rows that vanish at
// the state (f, C v0 + c, phi_c) are zero within r.error plus the state's exact residual, which
// is at most the tolerance it was accepted with plus the error of that evaluation
// (kManifoldTolerance |grad F_a| max(|q|, L) for f_a and phi_c, velocity_tolerance for
// C_a v0 + c_a); the other contacts' rows are >= 0 (open) within their error.
TYPED_TEST(ModelProperties, StateResidualsVanishAtAdmissibleStates) {
  using Model = TestModel<TypeParam>;
  constexpr std::size_t n = Model::kN, k = Model::kK, r = Model::kR;
  constexpr std::size_t rows = TypeParam::kNumStateResiduals;
  static_assert(rows == k + r + Model::kContacts);
  const double length = length_of<Model>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst same(label<Model>(c, "|state_residuals - separate routines|"));
    Worst zero(label<Model>(c, "|state_residuals| of f, C v0 + c, phi_c"));
    Worst open(label<Model>(c, "-state_residuals of the other contacts"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const auto q = convert<Bounded>(s.q), v0 = convert<Bounded>(s.v0);
      const Bounded t(s.t);
      const auto params = convert_parameters<Model, Bounded, double>(s.params);
      std::array<Bounded, rows> res{};
      Model::state_residuals(q.data(), t, v0.data(), params, res.data());
      // the same rows from the separate routines
      std::array<Bounded, rows> sep{};
      std::array<Bounded, k + 1> f{};
      std::array<Bounded, r * n + 1> C{};
      std::array<Bounded, r + 1> offsets{};
      Model::constraint_residuals(q.data(), t, params, f.data());
      Model::bilateral_rows(q.data(), t, params, C.data());
      Model::bilateral_offsets(q.data(), t, params, offsets.data());
      for (std::size_t a = 0; a < k; ++a) sep[a] = f[a];
      for (std::size_t a = 0; a < r; ++a) {
        Bounded sum = offsets[a];
        for (std::size_t j = 0; j < n; ++j) sum = sum + C[a * n + j] * v0[j];
        sep[k + a] = sum;
      }
      for (std::size_t j = 0; j < Model::kContacts; ++j)
        sep[k + r + j] = Model::phi(j, q.data(), t, params);
      // the state's accepted residuals: positions (relative to |grad| max(|q|, L)), velocities
      const double q_scale = std::max(vec(s.q).norm(), length);
      for (std::size_t a = 0; a < rows; ++a) {
        const Bounded& x = res[a];
        same.add(std::abs(x.value() - sep[a].value()), x.error() + sep[a].error(), s, i);
        double accepted = -1;  // < 0: a row that need not vanish
        if (a < k) {
          accepted =
              kManifoldTolerance * s.data.C.row(static_cast<Eigen::Index>(a)).norm() * q_scale;
        } else if (a < k + r) {
          accepted = tangent_rounding(s, static_cast<Eigen::Index>(a - k));
        } else if (a - k - r == c) {
          accepted = kManifoldTolerance * s.data.b.norm() * q_scale;
        }
        if (accepted >= 0) {
          zero.add(std::abs(x.value()), x.error() + accepted + sep[a].error(), s, i);
        } else {
          open.add(-x.value(), x.error() + sep[a].error(), s, i);
        }
      }
    }
    same.expect_ok(static_cast<int>(kStatesPerContact * rows));
    zero.expect_ok(static_cast<int>(kStatesPerContact * (k + r + 1)));
    if (Model::kContacts > 1) open.expect_ok(static_cast<int>(kStatesPerContact));
  }
}

// (1) the generated impact (double) equals generic_impact, and mu with it; the conditioning
// estimate of the result is 1 / min(A / prod a_aa, nr).
TYPED_TEST(ModelProperties, GeneratedMatchesGenericPath) {
  using Model = TestModel<TypeParam>;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst velocity(label<Model>(c, "|v_gen - v_generic|_M / V"));
    Worst mu(label<Model>(c, "|mu_gen - mu_generic| / |mu|"));
    Worst conditioning(label<Model>(c, "conditioning estimate"));
    Worst accuracy(label<Model>(c, "|v_gen - v_accurate|_M / V"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      const GenericResult<double> gen = generic(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      ASSERT_EQ(gen.status, ImpactStatus::ok) << describe(s, i);
      // both sides within their bounds of the exact impact
      const double bound = tol(kappa_gen<Model>(s.cond), n, u) + tol(kappa_qr(s.cond), n, u);
      velocity.add(m_dist(s.data.metric, g.v, gen.v) / s.scale, bound, s, i);
      // mu = (1 + e) gamma0 / |t|^2: relative error 2 |dt| / |t|, half the velocity bound
      mu.add(std::abs(g.result.mu - gen.mu) / std::abs(gen.mu), bound, s, i);
      // each factor of the estimate carries a relative error <= the cofactor bound
      const double expected = expected_conditioning(s);
      conditioning.add(std::abs(g.result.conditioning() - expected) / expected,
                       tol(kappa_gen<Model>(s.cond), n, u) + tol(kappa_qr(s.cond), n, u), s, i);
      // against the long double generic path: the cofactor bound alone (+ the reference's own)
      const GenericResult<LD> ref = accurate(s);
      ASSERT_EQ(ref.status, ImpactStatus::ok);
      accuracy.add(
          m_dist(s.data.metric, g.v, ref.v) / s.scale,
          tol(kappa_gen<Model>(s.cond), n, u) + tol(kappa_qr(s.cond), n, unit_roundoff<LD>()), s,
          i);
    }
    velocity.expect_ok(static_cast<int>(kStatesPerContact));
    mu.expect_ok(static_cast<int>(kStatesPerContact));
    conditioning.expect_ok(static_cast<int>(kStatesPerContact));
    accuracy.expect_ok(static_cast<int>(kStatesPerContact));
  }
}

// (1b) the same on badly conditioned states (wide mass ratios, cond(J) up to ~1e3): each method
// within its own bound of the accurate long double path: the cofactor form's error grows like
// cond(a) = cond(J)^2, the QR path's like cond(J), the KKT form's like cond(a) + 1 / nr.
TYPED_TEST(ModelProperties, EachMethodWithinItsBoundOnWideMassRatios) {
  using Model = TestModel<TypeParam>;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>(), u_ld = unit_roundoff<LD>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst cof(label<Model>(c, "wide masses: generated vs accurate"));
    Worst qr(label<Model>(c, "wide masses: generic_impact vs accurate"));
    Worst kkt(label<Model>(c, "wide masses: two_phase_impact vs accurate"));
    const StateSet<Model>& set = stress_sets<Model>()[c];
    ASSERT_EQ(set.states.size(), kStressStates);
    EXPECT_LE(set.stats.projection_failures + set.stats.ill_conditioned +
                  set.stats.not_approaching + set.stats.grazing,
              set.stats.attempts / 4);
    for (std::size_t i = 0; i < set.states.size(); ++i) {
      const AdmissibleState<Model>& s = set.states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      const Eigen::VectorXd v0 = vec(s.v0);
      const GenericResult<double> gen = generic(s);
      const auto two =
          two_phase_impact_in(s.data.metric, s.data.C, s.data.b, v0, s.data.e, s.data.b0);
      const GenericResult<LD> ref = accurate(s);
      ASSERT_EQ(gen.status, ImpactStatus::ok) << describe(s, i);
      ASSERT_EQ(two.status, ImpactStatus::ok) << describe(s, i);
      ASSERT_EQ(ref.status, ImpactStatus::ok) << describe(s, i);
      const double ref_tol = tol(kappa_qr(s.cond), n, u_ld);
      cof.add(m_dist(s.data.metric, g.v, ref.v) / s.scale,
              tol(kappa_gen<Model>(s.cond), n, u) + ref_tol, s, i);
      qr.add(m_dist(s.data.metric, gen.v, ref.v) / s.scale, tol(kappa_qr(s.cond), n, u) + ref_tol,
             s, i);
      kkt.add(m_dist(s.data.metric, two.velocities_after, ref.v) / s.scale,
              tol(kappa_kkt(s.cond), n, u) + ref_tol, s, i);
    }
    cof.expect_ok(static_cast<int>(kStressStates));
    qr.expect_ok(static_cast<int>(kStressStates));
    kkt.expect_ok(static_cast<int>(kStressStates));
  }
}

// (2) paper (1.8) with restitution: the normal velocity is reversed and scaled by e,
// gamma(v) = b.v + b0 = -e gamma0; the reported normal velocities match.
// |b.(v - v_exact)| <= |c| |v - v_exact|_M <= |c| tol V; evaluating b.v + b0 and gamma0 in
// double adds <= n u (|b| (|v0| + |v|) + 2 |b0|) (so relative to |gamma0| the error grows like
// 1 / approach ratio, the grazing loss of theory.md section 4).
TYPED_TEST(ModelProperties, NormalVelocityIsReversed) {
  using Model = TestModel<TypeParam>;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst reversed(label<Model>(c, "|gamma(v) + e gamma0|"));
    Worst reported_after(label<Model>(c, "|normal_velocity_after + e gamma0|"));
    Worst reported_before(label<Model>(c, "|normal_velocity_before - gamma0|"));
    const auto& states = state_sets<Model>()[c].states;
    int library = 0;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      const Eigen::VectorXd v0 = vec(s.v0);
      const double e = s.data.e, b0 = s.data.b0;
      const double gamma0 = Model::normal_velocity(c, s.q.data(), s.t, s.v0.data(), s.params);
      const double gamma =
          Model::normal_velocity(c, s.q.data(), s.t, g.result.velocities_after.data(), s.params);
      const double b_norm = s.data.b.norm();
      const double rounding = n * u * (b_norm * (v0.norm() + g.v.norm()) + 2 * std::abs(b0));
      const double bound =
          tol(kappa_gen<Model>(s.cond), n, u) * inv_m_norm(s.data.metric, s.data.b) * s.scale +
          rounding;
      reversed.add(std::abs(gamma + e * gamma0), bound, s, i);
      reported_after.add(std::abs(g.result.normal_velocity_after + e * gamma0), bound, s, i);
      reported_before.add(std::abs(g.result.normal_velocity_before - gamma0), rounding, s, i);
      // the library's check (for e = 1), scaled by |b| (|v0| + |v|) + 2 |b0|: the same bound
      if (e == 1) {
        ++library;
        reversed.add(impactgen::normal_reversal_residual<double>(s.data.b, v0, g.v, b0),
                     bound / (b_norm * (v0.norm() + g.v.norm()) + 2 * std::abs(b0)), s, i);
      }
    }
    reversed.expect_ok(static_cast<int>(kStatesPerContact) + library);
    reported_after.expect_ok(static_cast<int>(kStatesPerContact));
    reported_before.expect_ok(static_cast<int>(kStatesPerContact));
  }
}

// The kinetic energy relative to an admissible velocity of the closed contact: E(x) = 1/2
// |x - v*|_M^2 with v* the M-smallest velocity with C v* + c = 0 and b.v* + b0 = 0 (0 without
// offsets, and then E = T), in long double. w = v - v* lives in the scleronomic problem (C w = 0,
// b.w = gamma), where the impact reflects the normal part of w and scales it by e:
// E(v) = E(v0) - (1 - e^2) gamma0^2 / (2 |t|^2) = E(v0) - (1 - e^2) |dv_1|_M^2 / 8 with dv_1 the
// e = 1 change of velocity.
template <typename Model>
struct RelativeEnergy {
  Eigen::VectorX<LD> v_star;
  MassMetric<LD> metric;
  // E(x), in long double
  LD operator()(const Eigen::VectorXd& x) const {
    return metric.squared_norm(Eigen::VectorX<LD>(x.cast<LD>() - v_star)) / 2;
  }
};

template <typename Model>
RelativeEnergy<Model> relative_energy(const AdmissibleState<Model>& s) {
  constexpr std::size_t n = Model::kN, r = Model::kR;
  const auto q = convert<LD>(s.q);
  const auto params = convert_parameters<Model, LD, double>(s.params);
  const ModelData<LD> d = model_data<Model, LD>(s.contact, q.data(), static_cast<LD>(s.t), params);
  RelativeEnergy<Model> e;
  e.metric = d.metric;
  Eigen::MatrixX<LD> rows(static_cast<Eigen::Index>(r + 1), static_cast<Eigen::Index>(n));
  Eigen::VectorX<LD> rhs(static_cast<Eigen::Index>(r + 1));
  rows.topRows(static_cast<Eigen::Index>(r)) = d.metric.unit_rows(d.C);
  rows.row(static_cast<Eigen::Index>(r)) = d.metric.unit_gradient(d.b).transpose();
  rhs.head(static_cast<Eigen::Index>(r)) = -d.c;
  rhs(static_cast<Eigen::Index>(r)) = -d.b0;
  e.v_star = d.metric.from_unit(rows.completeOrthogonalDecomposition().solve(rhs));
  return e;
}

// |T_generated(q, v) - kinetic_energy(M(q), v)| of a v2 model: the running error bounds of the
// generated T and of the generated M entries (as the library reads them), and gamma_2n
// |v|^T |M| |v| / 2 for 0.5 v.(M v) in double (n products and sums per entry of M v, n more in
// the dot)
template <typename Model>
double library_energy_bound(const AdmissibleState<Model>& s, const Eigen::VectorXd& v) {
  constexpr std::size_t n = Model::kN;
  const auto q = convert<Bounded>(s.q);
  const auto params = convert_parameters<Model, Bounded, double>(s.params);
  std::array<Bounded, n> vb{};
  for (std::size_t i = 0; i < n; ++i) vb[i] = Bounded(v(static_cast<Eigen::Index>(i)));
  const Bounded t(s.t);
  std::array<Bounded, n * n> M{};
  Model::mass_matrix_at(q.data(), t, params, M.data());
  double entries = 0, magnitude = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const double vv = std::abs(v(static_cast<Eigen::Index>(i)) * v(static_cast<Eigen::Index>(j)));
      entries += M[i * n + j].error() * vv;
      magnitude += std::abs(M[i * n + j].value()) * vv;
    }
  }
  const double gamma = 2 * n * unit_roundoff<double>() / (1 - 2 * n * unit_roundoff<double>());
  return Model::energy(q.data(), t, vb.data(), params).error() + entries / 2 +
         gamma * magnitude / 2;
}

// (3) the kinetic energy: E(v) = E(v0) - (1 - e^2) |dv_1|_M^2 / 8 (RelativeEnergy; with fixed
// constraints and e = 1: T conserved). E(v) - E(v_exact) = (v_exact - v*)^T M dv + |dv|_M^2 / 2
// with |dv|_M <= tol V, so |E(v) - E_expected| <= sqrt(2 E_expected) tol V + (tol V)^2 / 2, plus
// the reference's share (dv_1 and v* from the long double path, tol(kappa_qr, 2^-64) relative to
// V^2), plus the work of the constraint impulse on the state's own residual: v0 is admissible only
// to delta_a = tangent_rounding (C v0 + c = delta), and M (v - v0) = -C^T lambda - mu b adds
// -lambda . delta to E(v) - E(v0), at most sum |lambda_a| delta_a (this term is all that is left
// when E_expected is ~0: a plastic impact that the constraints absorb, as the compass gait's heel
// strike). Reported relative to V^2 / 2 (= T0 without offsets: then the bound is 2 tol + tol^2
// plus that term).
// The generated kinetic_energy equals impactgen::kinetic_energy to the rounding of two energies:
// v1, n + 2 operations each: 2 (n + 2) u relative; v2 (library_energy_bound), the running error
// of the generated T(q, v) and of the generated M(q) entries (Bounded), plus 0.5 v.(M v) in
// double, <= gamma_2n |v|^T |M| |v| / 2.
TYPED_TEST(ModelProperties, KineticEnergyIsConserved) {
  using Model = TestModel<TypeParam>;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst energy(label<Model>(c, "|E - E0 + (1 - e^2) |dv_1|^2 / 8| / (V^2 / 2)"));
    Worst library(label<Model>(c, "generated T vs impactgen::kinetic_energy"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      const RelativeEnergy<Model> E = relative_energy(s);
      const GenericResult<LD> ref = accurate(s);
      ASSERT_EQ(ref.status, ImpactStatus::ok);
      const Eigen::VectorX<LD> v0 = vec(convert<LD>(s.v0));
      const LD e = static_cast<LD>(s.data.e);
      // dv_1 = 2 (v_e - v0) / (1 + e)
      const LD dv1 = 2 * m_norm(s.data.metric, Eigen::VectorX<LD>(ref.v - v0)) / (1 + e);
      const LD expected = E(vec(s.v0)) - (1 - e * e) * dv1 * dv1 / 8;
      const double half_v2 = s.scale * s.scale / 2;
      const double t = tol(kappa_gen<Model>(s.cond), n, u) * s.scale;
      double work = 0;  // sum |lambda_a| delta_a
      for (Eigen::Index a = 0; a < g.lambda.size(); ++a)
        work += std::abs(g.lambda(a)) * tangent_rounding(s, a);
      const double bound = std::sqrt(2 * std::max(0.0, static_cast<double>(expected))) * t +
                           t * t / 2 + 2 * tol(kappa_qr(s.cond), n, unit_roundoff<LD>()) * half_v2 +
                           work;
      energy.add(static_cast<double>(std::abs(E(g.v) - expected)) / half_v2, bound / half_v2, s, i);
      const double t_gen =
          Model::energy(s.q.data(), s.t, g.result.velocities_after.data(), s.params);
      const double t_lib = kinetic_energy_in(s.data.metric, g.v);
      const double relative_bound =
          Model::kGeneralized ? library_energy_bound(s, g.v) / t_lib : 2 * (n + 2) * u;
      library.add(std::abs(t_gen - t_lib) / t_lib, relative_bound, s, i);
    }
    energy.expect_ok(static_cast<int>(kStatesPerContact));
    library.expect_ok(static_cast<int>(kStatesPerContact));
  }
}

// (4) the bilateral velocity constraints hold after the impact: C v + c = 0 for every row (the
// constraint gradients and the velocity constraints). |C_a (v - v_exact)| <= |J_a| tol V;
// C v_exact + c = C v0 + c, which is 0 only to the rounding of the state (tangent_rounding,
// checked by AdmissibleStatesAreAdmissible), and evaluating C_a v + c_a adds
// n u (|C_a| |v| + |c_a|).
TYPED_TEST(ModelProperties, BilateralVelocityConstraintsHold) {
  using Model = TestModel<TypeParam>;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>();
  if (Model::kR == 0) GTEST_SKIP() << "no bilateral rows";
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst held(label<Model>(c, "|C_a v + c_a|"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      for (Eigen::Index a = 0; a < s.data.C.rows(); ++a) {
        const Eigen::VectorXd ca = s.data.C.row(a).transpose();
        const double bound =
            tol(kappa_gen<Model>(s.cond), n, u) * inv_m_norm(s.data.metric, ca) * s.scale +
            tangent_rounding(s, a) + n * u * (ca.norm() * g.v.norm() + std::abs(s.data.c(a)));
        held.add(std::abs(ca.dot(g.v) + s.data.c(a)), bound, s, i);
      }
    }
    held.expect_ok(static_cast<int>(kStatesPerContact * Model::kR));
  }
}

// |(b.w + b0) + e gamma0| / (|b| (|v0| + |w|) + 2 |b0|): how far w is from the normal velocity
// the impact prescribes (the library's normal_reversal_residual for e = 1)
template <typename Model>
double normal_target_residual(const AdmissibleState<Model>& s, const Eigen::VectorXd& w) {
  const Eigen::VectorXd v0 = vec(s.v0);
  const double gamma0 = s.data.b.dot(v0) + s.data.b0;
  return std::abs(s.data.b.dot(w) + s.data.b0 + s.data.e * gamma0) /
         (s.data.b.norm() * (v0.norm() + w.norm()) + 2 * std::abs(s.data.b0));
}

// (5) the minimum property (1.8): D(w) = sum m/2 (w - v0)^2 over admissible w (C w = C v0,
// b.w + b0 = -e gamma0) is smallest at the generated v. Competitors: the generic result, the
// M-minimum-norm admissible point, and random admissible points around both at scales
// 1e-6..10 |v - v0|_M (null space of [J; c] from JacobiSVD). With r(w) = |w - v0|_M, D = r^2 / 2
// and Pythagoras in the M metric, r(w) >= r(v_exact) - d(w) and r(v) <= r(v_exact) + d(v) where d
// is the distance from the admissible set: d(v) <= tol_gen V, d(w) <= tol_qr max(|w|_M, V)
// (built by backward-stable SVD solves). So (D(w) - D(v)) / D(v) >= -(d(v) + d(w)) (r(w) +
// r(v)) / r(v)^2.
TYPED_TEST(ModelProperties, MinimumPropertyAgainstAdmissibleCompetitors) {
  using Model = TestModel<TypeParam>;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst gap(label<Model>(c, "-(D(w) - D(v)) / D(v)"));
    Worst violation(label<Model>(c, "competitor admissibility"));
    Random rng(seed_of(Model::name(), c) + 77);
    const auto& states = state_sets<Model>()[c].states;
    int competitors = 0;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      const Eigen::VectorXd v0 = vec(s.v0);
      const MassMetric<double>& m = s.data.metric;
      const Eigen::Index k = s.data.C.rows();
      Eigen::MatrixXd B(k + 1, static_cast<Eigen::Index>(n));  // [J; c]
      B.topRows(k) = m.unit_rows(s.data.C);
      B.row(k) = m.unit_gradient(s.data.b).transpose();
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::VectorXd target(k + 1);
      target.head(k) = s.data.C * v0;
      target(k) = -s.data.e * (s.data.b.dot(v0) + s.data.b0) - s.data.b0;
      const Eigen::VectorXd min_norm = m.from_unit(svd.solve(target));
      const Eigen::MatrixXd null_basis =
          svd.matrixV().rightCols(static_cast<Eigen::Index>(n) - k - 1);
      const GenericResult<double> gen = generic(s);
      ASSERT_EQ(gen.status, ImpactStatus::ok);
      const double r_v = static_cast<double>(m_norm(m, Eigen::VectorXd(g.v - v0)));
      const double d_v = tol(kappa_gen<Model>(s.cond), n, u) * s.scale;
      auto check = [&](const Eigen::VectorXd& w) {
        ++competitors;
        const double r_w = static_cast<double>(m_norm(m, Eigen::VectorXd(w - v0)));
        const double w_scale = std::max(static_cast<double>(m_norm(m, w)), s.scale);
        const double d_w = tol(kappa_qr(s.cond), n, u) * w_scale;
        double viol = 0;
        const double g_rel = minimum_property_gap_in<double>(
            m, s.data.C, s.data.b, v0, g.v, w, s.data.b0, s.data.e == 1 ? &viol : nullptr);
        if (s.data.e != 1) {  // the library's violation measure assumes e = 1
          viol = std::max(bilateral_velocity_residual_in<double>(m, s.data.C, v0, w),
                          normal_target_residual(s, w));
        }
        gap.add(-g_rel, (d_v + d_w) * (r_w + r_v) / (r_v * r_v), s, i);
        // the competitor is admissible to its own bound, in the library's relative measure
        violation.add(viol, d_w / w_scale * std::sqrt(m.ratio()) + 4 * n * u, s, i);
      };
      check(gen.v);
      check(min_norm);
      for (int j = 0; j < kCompetitorsPerState && null_basis.cols() > 0; ++j) {
        Eigen::VectorXd z(null_basis.cols());
        for (Eigen::Index t = 0; t < z.size(); ++t) z(t) = rng.normal();
        const double scale = std::pow(10.0, rng.uniform(-6, 1)) * r_v / z.norm();
        const Eigen::VectorXd dw = m.from_unit(null_basis * z) * scale;
        check(Eigen::VectorXd((j % 2 == 0 ? gen.v : min_norm) + dw));
      }
    }
    gap.expect_ok(2 * static_cast<int>(kStatesPerContact));
    violation.expect_ok(competitors);
  }
}

// (6) the two-phase computation of Section 2 (two_phase_impact with the contact's e) equals the
// generated (1.3): v the same; the inelastic phase u = v0 + (v - v0) / (1 + e) with b.u + b0 = 0;
// mu = (1 + e) nu. Bounds: tol_kkt + tol_gen for v (divided by 1 + e for u); b.u + b0 within
// |c| tol_kkt V + n u (|b| |u| + |b0|).
TYPED_TEST(ModelProperties, TwoPhaseEqualsGenerated) {
  using Model = TestModel<TypeParam>;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst after(label<Model>(c, "|v_two_phase - v_gen|_M / V"));
    Worst inelastic(label<Model>(c, "|u - (v0 + (v_gen - v0) / (1 + e))|_M / V"));
    Worst stuck(label<Model>(c, "|b.u + b0|"));
    Worst mu(label<Model>(c, "mu = (1 + e) nu, vs generated"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      const Eigen::VectorXd v0 = vec(s.v0);
      const double e = s.data.e;
      const auto two = two_phase_impact_in(s.data.metric, s.data.C, s.data.b, v0, e, s.data.b0);
      ASSERT_EQ(two.status, ImpactStatus::ok) << describe(s, i);
      const double bound = tol(kappa_kkt(s.cond), n, u) + tol(kappa_gen<Model>(s.cond), n, u);
      after.add(m_dist(s.data.metric, two.velocities_after, g.v) / s.scale, bound, s, i);
      const Eigen::VectorXd mid = v0 + (g.v - v0) / (1 + e);
      inelastic.add(m_dist(s.data.metric, two.velocities_inelastic, mid) / s.scale, bound / (1 + e),
                    s, i);
      stuck.add(
          std::abs(two.normal_velocity_inelastic),
          tol(kappa_kkt(s.cond), n, u) * inv_m_norm(s.data.metric, s.data.b) * s.scale +
              n * u * (s.data.b.norm() * two.velocities_inelastic.norm() + std::abs(s.data.b0)),
          s, i);
      mu.add(std::abs(two.mu - (1 + e) * two.phase1_mu) + std::abs(two.mu - g.result.mu),
             bound * std::abs(g.result.mu), s, i);
    }
    after.expect_ok(static_cast<int>(kStatesPerContact));
    inelastic.expect_ok(static_cast<int>(kStatesPerContact));
    stuck.expect_ok(static_cast<int>(kStatesPerContact));
    mu.expect_ok(static_cast<int>(kStatesPerContact));
  }
}

// (7) the multipliers: M (v - v0) + C^T lambda + mu b = 0 with the generated lambda (every
// bilateral row) and mu (paper's signs). impactgen::kkt_residual divides |.|_{M^-1} by |v0|_M +
// |v|_M + sum |lambda_a| |C_a|_{M^-1} + |mu| |b|_{M^-1} (>= V); each term of the residual carries
// the relative error of its factor (<= tol_gen), and forming it adds (n + R + 2) u.
TYPED_TEST(ModelProperties, MultipliersSatisfyKkt) {
  using Model = TestModel<TypeParam>;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst kkt(label<Model>(c, "kkt_residual(generated lambda, mu)"));
    Worst sign(label<Model>(c, "mu < 0"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      const Eigen::VectorXd v0 = vec(s.v0);
      const double r = kkt_residual_in<double>(s.data.metric, s.data.C, s.data.b, v0, g.v, g.lambda,
                                               g.result.mu);
      kkt.add(r, tol(kappa_gen<Model>(s.cond), n, u) + (n + Model::kR + 2) * u, s, i);
      // mu = (1 + e) gamma0 / sum m R^2 < 0 for an approaching contact
      sign.add(g.result.mu < 0 ? 0.0 : 1.0, 0.5, s, i);
    }
    kkt.expect_ok(static_cast<int>(kStatesPerContact));
    sign.expect_ok(static_cast<int>(kStatesPerContact));
  }
}

// (8) float and long double instantiations. float: within tol_gen(2^-24) of the double result
// (plus the double bound) whenever the state is well inside float's degeneracy threshold
// (min(A / prod a_aa, nr) > 8 n eps_float; else degenerate is also accepted). long double:
// within tol_gen(2^-64) + tol_qr(2^-64) of the accurate long double generic path, and on average
// closer to it than the double result by far (the ratio of unit roundoffs is 2^-11; at most
// 1/16 is required).
TYPED_TEST(ModelProperties, FloatAndLongDoubleInstantiations) {
  using Model = TestModel<TypeParam>;
  constexpr std::size_t n = Model::kN;
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst single(label<Model>(c, "float: |v_f - v_d|_M / V"));
    Worst extended(label<Model>(c, "long double: |v_ld - v_accurate|_M / V"));
    const auto& states = state_sets<Model>()[c].states;
    double sum_ld = 0, sum_d = 0;
    int float_checked = 0;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> gd = generated<Model, double>(s);
      const Generated<Model, float> gf = generated<Model, float>(s);
      const Generated<Model, LD> gl = generated<Model, LD>(s);
      ASSERT_EQ(gd.status, ImpactStatus::ok) << describe(s, i);
      ASSERT_EQ(gl.status, ImpactStatus::ok) << describe(s, i);
      const bool float_expected_ok =
          8 * n * expected_conditioning(s) *
              static_cast<double>(std::numeric_limits<float>::epsilon()) <
          1;
      if (float_expected_ok) {
        EXPECT_EQ(gf.status, ImpactStatus::ok) << describe(s, i);
      } else {
        EXPECT_TRUE(gf.status == ImpactStatus::ok || gf.status == ImpactStatus::degenerate);
      }
      if (gf.status == ImpactStatus::ok) {
        ++float_checked;
        single.add(m_dist(s.data.metric, gf.v, gd.v) / s.scale,
                   tol(kappa_gen<Model>(s.cond), n, unit_roundoff<float>()) +
                       tol(kappa_gen<Model>(s.cond), n, unit_roundoff<double>()),
                   s, i);
      }
      const GenericResult<LD> ref = accurate(s);
      ASSERT_EQ(ref.status, ImpactStatus::ok);
      const double e_ld = m_dist(s.data.metric, gl.v, ref.v) / s.scale;
      const double e_d = m_dist(s.data.metric, gd.v, ref.v) / s.scale;
      extended.add(e_ld,
                   tol(kappa_gen<Model>(s.cond), n, unit_roundoff<LD>()) +
                       tol(kappa_qr(s.cond), n, unit_roundoff<LD>()),
                   s, i);
      sum_ld += e_ld;
      sum_d += e_d;
    }
    single.expect_ok(static_cast<int>(kStatesPerContact) / 2);
    extended.expect_ok(static_cast<int>(kStatesPerContact));
    EXPECT_GE(float_checked, static_cast<int>(kStatesPerContact) * 9 / 10);
    EXPECT_LE(sum_ld, sum_d / 16) << label<Model>(c, "long double not more accurate than double")
                                  << ": mean errors " << sum_ld / kStatesPerContact << " vs "
                                  << sum_d / kStatesPerContact;
  }
}

// (9) ok writes every output: with the result prefilled with NaN, an ok impact leaves no NaN in
// velocities_after, in any of the kNumBilateralRows multipliers (the velocity constraints'
// included), mu, the normal velocities or the conditioning.
TYPED_TEST(ModelProperties, OkWritesEveryOutput) {
  using Model = TestModel<TypeParam>;
  using Result = typename Model::template Result<double>;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst unwritten(label<Model>(c, "ok: NaN outputs (unwritten)"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      Result r;
      r.velocities_after.fill(nan);
      r.multipliers.fill(nan);
      r.mu = r.normal_velocity_before = r.normal_velocity_after = r.inverse_conditioning_squared =
          nan;
      ASSERT_EQ(Model::impact(c, s.q.data(), s.t, s.v0.data(), s.params, &r), ImpactStatus::ok)
          << describe(s, i);
      int nans = std::isnan(r.mu) + std::isnan(r.normal_velocity_before) +
                 std::isnan(r.normal_velocity_after) + std::isnan(r.inverse_conditioning_squared);
      for (double x : r.velocities_after) nans += std::isnan(x);
      for (double x : r.multipliers) nans += std::isnan(x);
      unwritten.add(nans, 0.5, s, i);
    }
    unwritten.expect_ok(static_cast<int>(kStatesPerContact));
  }
}

// (10) status: a velocity with b.v + b0 >= 0 gives not_approaching with the velocities unchanged
// and every output written: the multipliers of all kNumBilateralRows rows and mu zero, the
// normal velocities the computed gamma (>= 0), the conditioning >= 1 (the result is prefilled
// with values no routine produces). The velocities tried: -v0 and 0 when they do not approach
// (always without offsets), and v0 reflected in the contact (b.v + b0 = -gamma0 > 0). A NaN or an
// infinity in any position, the time, any velocity or parameter gives non_finite_input and
// leaves *out untouched (bit for bit).
TYPED_TEST(ModelProperties, StatusNotApproachingAndNonFiniteInput) {
  using Model = TestModel<TypeParam>;
  using Result = typename Model::template Result<double>;
  constexpr std::size_t n = Model::kN;
  // every field set to a value no routine produces
  auto sentinel = [] {
    Result r;
    for (auto& x : r.velocities_after) x = -12345.6789;
    for (auto& x : r.multipliers) x = 98765.4321;
    r.mu = 4242.4242;
    r.normal_velocity_before = -3131.3131;
    r.normal_velocity_after = 2727.2727;
    r.inverse_conditioning_squared = -1.5;
    return r;
  };
  auto same = [](const Result& a, const Result& b) {
    return a.velocities_after == b.velocities_after && a.multipliers == b.multipliers &&
           a.mu == b.mu && a.normal_velocity_before == b.normal_velocity_before &&
           a.normal_velocity_after == b.normal_velocity_after &&
           a.inverse_conditioning_squared == b.inverse_conditioning_squared;
  };
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    SCOPED_TRACE(label<Model>(c, "status"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < kStatusStates; ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Eigen::VectorXd v0 = vec(s.v0), m_inv_b = s.data.metric.solve(s.data.b);
      const Eigen::VectorXd reflected = v0 - 2 * s.gamma0 / s.data.b.dot(m_inv_b) * m_inv_b;
      std::vector<std::array<double, n>> tried;
      for (const Eigen::VectorXd& v :
           {Eigen::VectorXd(-v0), Eigen::VectorXd(Eigen::VectorXd::Zero(n)), reflected}) {
        const std::array<double, n> x = arr<double, n>(v);
        if (Model::normal_velocity(c, s.q.data(), s.t, x.data(), s.params) >= 0) tried.push_back(x);
      }
      EXPECT_GE(tried.size(), Model::kUsesTime ? 1u : 3u) << describe(s, i);
      for (const std::array<double, n>& v : tried) {
        Result r = sentinel();
        const ImpactStatus st = Model::impact(c, s.q.data(), s.t, v.data(), s.params, &r);
        EXPECT_EQ(st, ImpactStatus::not_approaching) << describe(s, i);
        EXPECT_EQ(r.velocities_after, v) << describe(s, i);
        for (std::size_t a = 0; a < Model::kR; ++a)
          EXPECT_EQ(r.multipliers[a], 0.0) << "multiplier " << a << " at " << describe(s, i);
        EXPECT_EQ(r.mu, 0.0);
        const double gamma = Model::normal_velocity(c, s.q.data(), s.t, v.data(), s.params);
        EXPECT_GE(r.normal_velocity_before, 0.0);
        EXPECT_NEAR(r.normal_velocity_before, gamma,
                    n * unit_roundoff<double>() *
                        (s.data.b.norm() * vec(v).norm() + 2 * std::abs(s.data.b0)));
        EXPECT_EQ(r.normal_velocity_after, r.normal_velocity_before);
        EXPECT_GE(r.conditioning(), 1.0);
      }
      // non-finite input, one value at a time
      for_each_non_finite_input<Model>(
          s.q, s.t, s.v0, s.params,
          [&](const auto& q, double t, const auto& v, const auto& params, std::size_t j,
              double bad) {
            Result r = sentinel();
            const ImpactStatus st = Model::impact(c, q.data(), t, v.data(), params, &r);
            EXPECT_EQ(st, ImpactStatus::non_finite_input)
                << "input " << j << " = " << bad << " at " << describe(s, i);
            EXPECT_TRUE(same(r, sentinel()))
                << "output changed, input " << j << " = " << bad << " at " << describe(s, i);
          });
    }
  }
}

// (10b) degenerate: a mass parameter set to 0, where that makes some coordinate's mass 0 (a zero
// diagonal entry of M(q), so a zero row, for v2), gives degenerate (1/m overflows; the routine's
// finiteness checks report it) and leaves *out untouched bit for bit (prefilled with NaN and a
// sentinel: compared through their bits).
TYPED_TEST(ModelProperties, ZeroMassIsDegenerateAndLeavesOutputUntouched) {
  using Model = TestModel<TypeParam>;
  using Result = typename Model::template Result<double>;
  constexpr std::size_t n = Model::kN;
  const std::array<bool, Model::kP> is_mass = mass_parameters<Model>();
  // every field set to a value no routine produces (NaN in the multipliers)
  auto sentinel = [] {
    Result r;
    r.velocities_after.fill(-12345.6789);
    r.multipliers.fill(std::numeric_limits<double>::quiet_NaN());
    r.mu = r.normal_velocity_before = r.normal_velocity_after = 4242.4242;
    r.inverse_conditioning_squared = -1.5;
    return r;
  };
  auto bits = [](const Result& r) {
    std::vector<unsigned char> out(sizeof(double) * (2 * n + Model::kR + 4));
    std::size_t at = 0;
    auto put = [&](double x) { std::memcpy(out.data() + (at++) * sizeof x, &x, sizeof x); };
    for (double x : r.velocities_after) put(x);
    for (double x : r.multipliers) put(x);
    put(r.mu), put(r.normal_velocity_before), put(r.normal_velocity_after),
        put(r.inverse_conditioning_squared);
    return out;
  };
  int checked = 0;
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < kStatusStates; ++i) {
      const AdmissibleState<Model>& s = states[i];
      for (std::size_t j = 0; j < Model::kP; ++j) {
        if (!is_mass[j]) continue;
        auto params = s.params;
        std::size_t index = 0;
        for_each_parameter<Model::kP>(params, [&](double& x) {
          if (index++ == j) x = 0;
        });
        // a zero diagonal entry of M (v1: a zero mass) is a zero row: M singular
        std::array<double, n * n> M{};
        Model::mass_matrix_at(s.q.data(), s.t, params, M.data());
        bool singular = false;
        for (std::size_t d = 0; d < n; ++d) singular = singular || M[d * n + d] == 0.0;
        if (!singular) continue;
        ++checked;
        Result r = sentinel();
        EXPECT_EQ(Model::impact(c, s.q.data(), s.t, s.v0.data(), params, &r),
                  ImpactStatus::degenerate)
            << "mass parameter " << j << " = 0 at " << describe(s, i);
        EXPECT_EQ(bits(r), bits(sentinel()))
            << "output changed, mass parameter " << j << " = 0 at " << describe(s, i);
      }
    }
  }
  if (checked == 0) GTEST_SKIP() << "no parameter makes a mass 0";
}

// true when every expression of the model is a rational function (the reference is then exact)
bool rational_model(const impactgen::Model& model) {
  auto rational = [](const GiNaC::ex& e) { return e.info(GiNaC::info_flags::rational_function); };
  for (const auto& x : model.constraints)
    if (!rational(x.expr)) return false;
  for (const auto& x : model.contacts)
    if (!rational(x.expr) || !rational(x.restitution)) return false;
  for (const auto& x : model.velocity_constraints)
    if (!rational(x.expr)) return false;
  for (const auto& x : model.points)
    if (!rational(x.mass)) return false;
  for (const auto& row : model.mass_matrix)  // v2: M(q) from positions, bodies (v1: diag(m))
    for (const auto& x : row)
      if (!rational(x)) return false;
  return true;
}

// (11) the generated double and long double results against the exact reference
// (reference_impact on the exact rational values of the double inputs, t included): every output
// (impact_reference.hpp: v within tol_gen of each precision, mu relative within tol_gen, the
// impulse C^T lambda within tol_gen in the kkt_residual scale, the normal velocities); the
// reference's data (M: the masses for v1, C, c, b, b0, e) equals the
// generated data within the running error bound of its evaluation (running_error.hpp) plus the
// rounding of the reference to double (this also checks that Parameters<> is in model-file order).
TYPED_TEST(ModelProperties, MatchesHighPrecisionReference) {
  using Model = TestModel<TypeParam>;
  using GiNaC::numeric;
  constexpr std::size_t n = Model::kN, r = Model::kR;
  impactgen::Diagnostics diags;
  const auto model = impactgen::load_model(Model::file(), diags);
  ASSERT_TRUE(model.has_value()) << diags.to_string();
  ASSERT_EQ(model->coordinates.size(), n);
  ASSERT_EQ(model->constraints.size(), Model::kK);
  ASSERT_EQ(model->constraints.size() + model->velocity_constraints.size(), r);
  ASSERT_EQ(model->contacts.size(), Model::kContacts);
  ASSERT_EQ(model->parameters.size(), Model::kP);
  ASSERT_EQ(model->uses_time, Model::kUsesTime);
  const bool rational = rational_model(*model);
  // defaults in the same order as the model file
  const auto defaults =
      parameter_values<Model, double>(typename Model::template Parameters<double>{});
  for (std::size_t j = 0; j < Model::kP; ++j)
    EXPECT_EQ(defaults[j], model->parameters[j].default_value.to_double())
        << model->parameters[j].name;
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_EQ(Model::coordinate_name(i), model->coordinates[i].name);
  const double u = unit_roundoff<double>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst data(label<Model>(c, "reference data vs generated data"));
    ImpactReferenceWorst worst_double(label<Model>(c, "double"));
    ImpactReferenceWorst worst_long_double(label<Model>(c, "long double"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < kReferenceStates; ++i) {
      const AdmissibleState<Model>& s = states[i];
      const impactgen::ReferenceImpact ref =
          impactgen::reference_impact(*model, c, exact_state<Model>(s), 50);
      ASSERT_EQ(ref.status, ImpactStatus::ok) << describe(s, i);
      EXPECT_EQ(ref.exact, rational);
      const std::vector<std::vector<numeric>> ref_M = reference_mass_matrix(ref);
      // data: the generated routines in Bounded arithmetic, each entry within its running error
      // bound of the exact value (and the reference rounded to double within u of it)
      {
        const auto q = convert<Bounded>(s.q);
        const auto params = convert_parameters<Model, Bounded, double>(s.params);
        const Bounded t(s.t);
        std::array<Bounded, n> b{};
        std::array<Bounded, n * n> M{};
        std::array<Bounded, r * n + 1> C{};
        std::array<Bounded, r + 1> offsets{};
        Model::mass_matrix_at(q.data(), t, params, M.data());
        Model::contact_jacobian(c, q.data(), t, params, b.data());
        Model::bilateral_rows(q.data(), t, params, C.data());
        Model::bilateral_offsets(q.data(), t, params, offsets.data());
        auto check = [&](const numeric& exact_value, const Bounded& x) {
          const double value = exact_value.to_double();
          data.add(std::abs(value - x.value()), x.error() + u * std::abs(value), s, i);
        };
        ASSERT_EQ(ref_M.size(), n);
        ASSERT_EQ(ref.constraint_jacobian.size(), r);
        ASSERT_EQ(ref.bilateral_offsets.size(), r);
        for (std::size_t t_i = 0; t_i < n; ++t_i) {
          for (std::size_t j = 0; j < n; ++j) check(ref_M[t_i][j], M[t_i * n + j]);
          check(ref.contact_gradient[t_i], b[t_i]);
          for (std::size_t a = 0; a < r; ++a)
            check(ref.constraint_jacobian[a][t_i], C[a * n + t_i]);
        }
        for (std::size_t a = 0; a < r; ++a) check(ref.bilateral_offsets[a], offsets[a]);
        check(ref.contact_offset, Model::contact_offset(c, q.data(), t, params));
        check(ref.restitution, Model::restitution(c, params));
      }
      compare_impact_in<Model, double>(s, ref, describe(s, i), worst_double);
      compare_impact_in<Model, LD>(s, ref, describe(s, i), worst_long_double);
    }
    data.expect_ok();
    worst_double.expect_ok(static_cast<int>(kReferenceStates));
    worst_long_double.expect_ok(static_cast<int>(kReferenceStates));
  }
}

}  // namespace
