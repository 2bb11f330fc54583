// @file test_model_properties.cpp: properties of every generated example model's impact routines
// over many random admissible states (tests/support/admissible_states.hpp), typed over all
// models and run over every contact of each.
//
// Error bounds. With J = G M^-1/2, a = J J^T (cond(a) = cond(J)^2, both from Eigen's JacobiSVD
// per state), c = M^-1/2 b and the normal ratio nr = |P b|_M^2 / |c|^2 (sin^2 of the angle
// between c and the row space of J), errors are measured in the kinetic metric relative to the
// incoming velocity, err(v) = |v - v_exact|_M / |v0|_M, and bounded by tol = C n kappa u
// (u = epsilon / 2 of the scalar, n coordinates) with kappa depending on the method:
//
//   cofactor form (generated):   kappa_cof = (cond(a) + 1) / sqrt(nr)
//     Rounding G, b, 1/m (<= 3 operations per entry) and forming the Gram sums a, a_b (n terms)
//     perturbs the data by <= (n + 3) u relative. The tangent part t = c - J^T a^-1 J c of c
//     absorbs an error |J^T a^-1 da a^-1 J c| <= cond(a) |da| / |a| |c| from a perturbation da of
//     a (the cofactor solve is forward stable for these k <= 3: each cofactor and A is a sum of
//     <= 6 products of Gram entries bounded by sqrt(a_aa a_bb)), i.e. a relative error
//     (cond(a) + 1) (n + 3) u / sqrt(nr) since |t| = sqrt(nr) |c|. v - v0 = 2 (t^.w0) t^ with
//     t^ = t / |t|, w0 = M^1/2 v0, |v - v0|_M <= 2 |v0|_M: the direction error enters twice and
//     the size of the release doubles it again, so err <= 4 (n + 3) u kappa_cof <= 16 n u
//     kappa_cof.
//   generic QR (generic_impact) and the generated qr strategy (MGS2 of J, backward stable):
//                                 kappa_qr = (cond(J) + 1) / sqrt(nr)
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
// A comparison of two methods uses the sum of their bounds. The float (u = 2^-24) and long double
// (u = 2^-64) instantiations use the same bounds with their u: the inputs rounded to float perturb
// q, v0, params by u relative, within the (n + 3) u data term. The high-precision reference
// (generator/reference_impact.hpp) is exact for these rational models.
// Derived checks (normal velocity, energy, bilateral constraints, minimum property, KKT
// residual) propagate err <= tol through the quantity checked; each states its bound.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "admissible_states.hpp"
#include "diagnostics.hpp"
#include "impactgen/generic_impact.hpp"
#include "impactgen/impact_checks.hpp"
#include "model_adapter.hpp"
#include "model_checker.hpp"
#include "reference_impact.hpp"
#include "state_file.hpp"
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
constexpr double kC = 16;  // see the file comment

template <typename S>
constexpr double unit_roundoff() {
  return static_cast<double>(std::numeric_limits<S>::epsilon()) / 2;
}

double kappa_cof(const Conditioning& c) {
  return (c.cond_j * c.cond_j + 1) / std::sqrt(c.normal_ratio);
}
double kappa_qr(const Conditioning& c) { return (c.cond_j + 1) / std::sqrt(c.normal_ratio); }
double kappa_kkt(const Conditioning& c) { return c.cond_j * c.cond_j + 1 / c.normal_ratio; }
// the bound of the generated routine: its strategy's (header constant kStrategy)
template <typename Model>
double kappa_gen(const Conditioning& c) {
  return Model::kQr ? kappa_qr(c) : kappa_cof(c);
}

// C n kappa u
double tol(double kappa, std::size_t n, double u) {
  return kC * static_cast<double>(n) * kappa * u;
}

// ---------------------------------------------------------------------------------------------
// States, cached per model.

// a fixed seed per model and contact (FNV-1a of the model name)
std::uint64_t seed_of(const char* name, std::size_t contact) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char* p = name; *p != 0; ++p)
    h = (h ^ static_cast<unsigned char>(*p)) * 1099511628211ull;
  return h ^ (0x9e3779b97f4a7c15ull * (contact + 1));
}

template <typename Model>
const std::vector<StateSet<Model>>& state_sets() {
  static const std::vector<StateSet<Model>> sets = [] {
    std::vector<StateSet<Model>> out;
    for (std::size_t c = 0; c < Model::kContacts; ++c)
      out.push_back(admissible_states<Model>(c, kStatesPerContact, seed_of(Model::kName, c)));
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
      out.push_back(admissible_states<Model>(c, kStressStates, seed_of(Model::kName, c) + 1000,
                                             kStressMassFactor));
    return out;
  }();
  return sets;
}

// ---------------------------------------------------------------------------------------------
// Small numeric helpers.

template <typename S, std::size_t N>
Eigen::VectorX<S> vec(const std::array<S, N>& a) {
  return Eigen::Map<const Eigen::VectorX<S>>(a.data(), static_cast<Eigen::Index>(N));
}

template <typename S, std::size_t N>
std::array<S, N> arr(const Eigen::VectorX<S>& v) {
  std::array<S, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = v(static_cast<Eigen::Index>(i));
  return out;
}

template <typename To, typename From, std::size_t N>
std::array<To, N> convert(const std::array<From, N>& a) {
  std::array<To, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = static_cast<To>(a[i]);
  return out;
}

// |w|_M = sqrt(sum m w^2), in long double
template <typename S>
LD m_norm(const Eigen::VectorXd& masses, const Eigen::VectorX<S>& w) {
  LD sum = 0;
  for (Eigen::Index i = 0; i < w.size(); ++i)
    sum += static_cast<LD>(masses(i)) * static_cast<LD>(w(i)) * static_cast<LD>(w(i));
  return std::sqrt(sum);
}

// |x - y|_M, differences formed in long double
template <typename S, typename T>
double m_dist(const Eigen::VectorXd& masses, const Eigen::VectorX<S>& x,
              const Eigen::VectorX<T>& y) {
  return static_cast<double>(m_norm<LD>(masses, x.template cast<LD>() - y.template cast<LD>()));
}

// |c|, c = M^-1/2 b (a gradient in the kinetic metric: |b.w| <= |c| |w|_M)
double inv_m_norm(const Eigen::VectorXd& masses, const Eigen::VectorXd& b) {
  return b.cwiseQuotient(masses.cwiseSqrt()).norm();
}

// the generated routine in scalar S at the state (inputs converted from double)
template <typename Model, typename S>
struct Generated {
  ImpactStatus status = ImpactStatus::degenerate;
  typename Model::template Result<S> result{};
  Eigen::VectorX<S> v, lambda;  // velocities_after, multipliers
};

template <typename Model, typename S>
Generated<Model, S> generated(const AdmissibleState<Model>& s) {
  Generated<Model, S> g;
  const auto q = convert<S>(s.q), v0 = convert<S>(s.v0);
  const auto params = convert_parameters<Model, S, double>(s.params);
  g.status = Model::impact(s.contact, q.data(), v0.data(), params, &g.result);
  g.v = vec(g.result.velocities_after);
  g.lambda.resize(static_cast<Eigen::Index>(Model::kK));
  for (std::size_t a = 0; a < Model::kK; ++a)
    g.lambda(static_cast<Eigen::Index>(a)) = g.result.multipliers[a];
  return g;
}

// the generic QR path in long double on data evaluated in long double: an accurate reference
// (error <= tol(kappa_qr, n, 2^-64), ~2000 times below the double bounds)
template <typename Model>
impactgen::GenericImpact<LD> accurate(const AdmissibleState<Model>& s) {
  const auto q = convert<LD>(s.q);
  const auto params = convert_parameters<Model, LD, double>(s.params);
  const ModelData<Model, LD> d = model_data<Model, LD>(s.contact, q.data(), params);
  return impactgen::generic_impact(d.G, d.b, d.masses, vec(convert<LD>(s.v0)));
}

// A / prod a_aa = det(a) / prod a_aa (Hadamard ratio of the Gram matrix, 1 if k = 0), in double
template <typename Model>
double hadamard_ratio(const AdmissibleState<Model>& s) {
  if (Model::kK == 0) return 1;
  const Eigen::MatrixXd J = s.data.G * s.data.masses.cwiseSqrt().cwiseInverse().asDiagonal();
  const Eigen::MatrixXd a = J * J.transpose();
  return a.determinant() / a.diagonal().prod();
}

// bound on |G_a v0| left by the construction of v0 (M^-1/2 times an SVD null vector of J, whose
// rounding is <= n u |J_a| |v0|_M <= n u sqrt(max m / min m) |G_a| |v0|), with a factor 4
template <typename Model>
double tangent_rounding(const AdmissibleState<Model>& s, Eigen::Index a) {
  return 4 * Model::kN * unit_roundoff<double>() * std::sqrt(s.mass_ratio) *
         s.data.G.row(a).norm() * Eigen::Map<const Eigen::VectorXd>(s.v0.data(), Model::kN).norm();
}

// text of a state, for failure messages
template <typename Model>
std::string describe(const AdmissibleState<Model>& s, std::size_t index) {
  std::ostringstream out;
  out.precision(17);
  out << Model::kName << "/" << Model::contact_name(s.contact) << " state " << index << ": q = (";
  for (std::size_t i = 0; i < Model::kN; ++i) out << (i ? ", " : "") << s.q[i];
  out << "), v0 = (";
  for (std::size_t i = 0; i < Model::kN; ++i) out << (i ? ", " : "") << s.v0[i];
  out << "), parameters = (";
  const auto p = parameter_values<Model, double>(s.params);
  for (std::size_t j = 0; j < Model::kP; ++j) out << (j ? ", " : "") << p[j];
  out << "), cond(J) = " << s.cond.cond_j << ", normal ratio = " << s.cond.normal_ratio
      << ", approach ratio = " << s.approach_ratio;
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

template <typename Model>
std::string label(std::size_t contact, const char* what) {
  return std::string(Model::kName) + "/" + Model::contact_name(contact) + ": " + what;
}

// ---------------------------------------------------------------------------------------------
// The typed suite.

template <typename Model>
class ModelProperties : public ::testing::Test {};

using AllModels =
    ::testing::Types<ball_floor_model, pendulum_slanted_wall_model, double_pendulum_wall_model,
                     dumbbell_floor_model, sphere_point_plane_model, circle_point_plane_model,
                     triple_pendulum_wall_model>;

struct ModelName {
  template <typename T>
  static std::string GetName(int) {
    return T::kName;
  }
};

TYPED_TEST_SUITE(ModelProperties, AllModels, ModelName);

// The generator of the states delivers what it promises, with bounded rejects.
TYPED_TEST(ModelProperties, AdmissibleStatesAreAdmissible) {
  using Model = TypeParam;
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    const StateSet<Model>& set = state_sets<Model>()[c];
    const GenerationStats& st = set.stats;
    SCOPED_TRACE(label<Model>(c, "state generation"));
    ASSERT_EQ(set.states.size(), kStatesPerContact);
    // Degenerate draws (no convergence, ill-conditioned, grazing) are rare for these models:
    // at most a quarter of all attempts; penetrating draws depend on the geometry (about half
    // for the dumbbell) and at most three quarters.
    EXPECT_LE(st.projection_failures + st.ill_conditioned + st.grazing, st.attempts / 4)
        << "projection failures " << st.projection_failures << ", ill-conditioned "
        << st.ill_conditioned << ", grazing " << st.grazing << " of " << st.attempts;
    EXPECT_LE(st.penetrating, 3 * st.attempts / 4);
    EXPECT_LE(st.max_manifold_residual, kManifoldTolerance);
    int perturbed = 0;
    for (std::size_t i = 0; i < set.states.size(); ++i) {
      const AdmissibleState<Model>& s = set.states[i];
      perturbed += s.perturbed;
      EXPECT_TRUE((s.data.masses.array() > 0).all());
      const Eigen::VectorXd v0 = vec(s.v0);
      const double gamma0 = s.data.b.dot(v0);
      EXPECT_LT(gamma0, 0) << describe(s, i);
      EXPECT_GE(-gamma0, kMinApproachRatio * s.data.b.norm() * v0.norm() * (1 - 1e-12));
      // tangent: G v0 = 0 up to the rounding of its construction
      for (Eigen::Index a = 0; a < s.data.G.rows(); ++a)
        EXPECT_LE(std::abs(s.data.G.row(a).dot(v0)), tangent_rounding(s, a)) << describe(s, i);
      EXPECT_LE(s.cond.cond_j, kMaxCondJ);
      EXPECT_GE(s.cond.normal_ratio, kMinNormalRatio);
    }
    EXPECT_EQ(perturbed, static_cast<int>(kStatesPerContact / 2));
  }
}

// (1) the generated impact (double) equals generic_impact, and mu with it; the conditioning
// estimate of the result is 1 / min(A / prod a_aa, nr).
TYPED_TEST(ModelProperties, GeneratedMatchesGenericPath) {
  using Model = TypeParam;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst velocity(label<Model>(c, "|v_gen - v_generic|_M / |v0|_M"));
    Worst mu(label<Model>(c, "|mu_gen - mu_generic| / |mu|"));
    Worst conditioning(label<Model>(c, "conditioning estimate"));
    Worst accuracy(label<Model>(c, "|v_gen - v_accurate|_M / |v0|_M"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      const Eigen::VectorXd v0 = vec(s.v0);
      const auto generic = impactgen::generic_impact(s.data.G, s.data.b, s.data.masses, v0);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      ASSERT_EQ(generic.status, ImpactStatus::ok) << describe(s, i);
      const double v0_norm = static_cast<double>(m_norm(s.data.masses, v0));
      // both sides within their bounds of the exact impact
      const double bound = tol(kappa_gen<Model>(s.cond), n, u) + tol(kappa_qr(s.cond), n, u);
      velocity.add(m_dist(s.data.masses, g.v, generic.velocities_after) / v0_norm, bound, s, i);
      // mu = 2 gamma0 / |t|^2: relative error 2 |dt| / |t|, half the velocity bound
      mu.add(std::abs(g.result.mu - generic.mu) / std::abs(generic.mu), bound, s, i);
      // each factor of the estimate carries a relative error <= the cofactor bound
      const double d = hadamard_ratio(s), nr = s.cond.normal_ratio;
      const double expected = Model::kQr ? 1 / std::sqrt(d * nr) : 1 / (d * std::sqrt(nr));
      conditioning.add(std::abs(g.result.conditioning - expected) / expected,
                       tol(kappa_gen<Model>(s.cond), n, u) + tol(kappa_qr(s.cond), n, u), s, i);
      // against the long double generic path: the cofactor bound alone (+ the reference's own)
      const auto ref = accurate(s);
      ASSERT_EQ(ref.status, ImpactStatus::ok);
      accuracy.add(m_dist(s.data.masses, g.v, ref.velocities_after) / v0_norm,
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
  using Model = TypeParam;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>(), u_ld = unit_roundoff<LD>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst cof(label<Model>(c, "wide masses: generated vs accurate"));
    Worst qr(label<Model>(c, "wide masses: generic_impact vs accurate"));
    Worst kkt(label<Model>(c, "wide masses: two_phase_impact vs accurate"));
    const StateSet<Model>& set = stress_sets<Model>()[c];
    ASSERT_EQ(set.states.size(), kStressStates);
    EXPECT_LE(set.stats.projection_failures + set.stats.ill_conditioned + set.stats.grazing,
              set.stats.attempts / 4);
    for (std::size_t i = 0; i < set.states.size(); ++i) {
      const AdmissibleState<Model>& s = set.states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      const Eigen::VectorXd v0 = vec(s.v0);
      const auto generic = impactgen::generic_impact(s.data.G, s.data.b, s.data.masses, v0);
      const auto two = impactgen::two_phase_impact(s.data.G, s.data.b, s.data.masses, v0);
      const auto ref = accurate(s);
      ASSERT_EQ(generic.status, ImpactStatus::ok) << describe(s, i);
      ASSERT_EQ(two.status, ImpactStatus::ok) << describe(s, i);
      ASSERT_EQ(ref.status, ImpactStatus::ok) << describe(s, i);
      const double v0_m = static_cast<double>(m_norm(s.data.masses, v0));
      const double ref_tol = tol(kappa_qr(s.cond), n, u_ld);
      cof.add(m_dist(s.data.masses, g.v, ref.velocities_after) / v0_m,
              tol(kappa_gen<Model>(s.cond), n, u) + ref_tol, s, i);
      qr.add(m_dist(s.data.masses, generic.velocities_after, ref.velocities_after) / v0_m,
             tol(kappa_qr(s.cond), n, u) + ref_tol, s, i);
      kkt.add(m_dist(s.data.masses, two.velocities_after, ref.velocities_after) / v0_m,
              tol(kappa_kkt(s.cond), n, u) + ref_tol, s, i);
    }
    cof.expect_ok(static_cast<int>(kStressStates));
    qr.expect_ok(static_cast<int>(kStressStates));
    kkt.expect_ok(static_cast<int>(kStressStates));
  }
}

// (2) paper (1.8): the normal velocity is reversed, b.v = -b.v0; the reported normal velocities
// match. |b.(v - v_exact)| <= |c| |v - v_exact|_M <= |c| tol |v0|_M; evaluating b.v in double
// adds <= n u |b| |v| (so relative to |gamma0| the error grows like 1 / approach ratio, the
// grazing loss of theory.md section 4).
TYPED_TEST(ModelProperties, NormalVelocityIsReversed) {
  using Model = TypeParam;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst reversed(label<Model>(c, "|gamma(v) + gamma0|"));
    Worst reported_after(label<Model>(c, "|normal_velocity_after + gamma0|"));
    Worst reported_before(label<Model>(c, "|normal_velocity_before - gamma0|"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      const Eigen::VectorXd v0 = vec(s.v0);
      const double gamma0 = Model::normal_velocity(c, s.q.data(), s.v0.data(), s.params);
      const double gamma =
          Model::normal_velocity(c, s.q.data(), g.result.velocities_after.data(), s.params);
      const double b_norm = s.data.b.norm();
      const double rounding = n * u * b_norm * (v0.norm() + g.v.norm());
      const double bound = tol(kappa_gen<Model>(s.cond), n, u) * inv_m_norm(s.data.masses, s.data.b) *
                               static_cast<double>(m_norm(s.data.masses, v0)) +
                           rounding;
      reversed.add(std::abs(gamma + gamma0), bound, s, i);
      reported_after.add(std::abs(g.result.normal_velocity_after + gamma0), bound, s, i);
      reported_before.add(std::abs(g.result.normal_velocity_before - gamma0), rounding, s, i);
      // the library's check, scaled by |b| (|v0| + |v|): within the same bound
      reversed.add(impactgen::normal_reversal_residual<double>(s.data.b, v0, g.v),
                   bound / (b_norm * (v0.norm() + g.v.norm())), s, i);
    }
    reversed.expect_ok(2 * static_cast<int>(kStatesPerContact));
    reported_after.expect_ok(static_cast<int>(kStatesPerContact));
    reported_before.expect_ok(static_cast<int>(kStatesPerContact));
  }
}

// (3) kinetic energy is conserved. T(v) - T(v_exact) = v_exact^T M dv + |dv|_M^2 / 2 with
// |v_exact|_M = |v0|_M, so |T - T0| / T0 <= 2 tol + tol^2, plus the rounding of the two
// generated kinetic energies (n + 2 operations each: 2 (n + 2) u).
TYPED_TEST(ModelProperties, KineticEnergyIsConserved) {
  using Model = TypeParam;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst energy(label<Model>(c, "|T - T0| / T0"));
    Worst library(label<Model>(c, "generated T vs impactgen::kinetic_energy"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      const double t0 = Model::kinetic_energy(s.v0.data(), s.params);
      const double t = Model::kinetic_energy(g.result.velocities_after.data(), s.params);
      const double e = tol(kappa_gen<Model>(s.cond), n, u);
      energy.add(std::abs(t - t0) / t0, 2 * e + e * e + 2 * (n + 2) * u, s, i);
      const double t_lib = impactgen::kinetic_energy<double>(s.data.masses, g.v);
      library.add(std::abs(t - t_lib) / t_lib, 2 * (n + 2) * u, s, i);
    }
    energy.expect_ok(static_cast<int>(kStatesPerContact));
    library.expect_ok(static_cast<int>(kStatesPerContact));
  }
}

// (4) the bilateral velocity constraints hold after the impact: G v = 0. |G_a (v - v_exact)|
// <= |J_a| tol |v0|_M; G v0 = 0 only to the rounding of the state (tangent_rounding, checked by
// AdmissibleStatesAreAdmissible) and evaluating G_a v adds n u |G_a| |v|.
TYPED_TEST(ModelProperties, BilateralVelocityConstraintsHold) {
  using Model = TypeParam;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>();
  if (Model::kK == 0) GTEST_SKIP() << "no bilateral constraints";
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst held(label<Model>(c, "|G_a v|"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      const Eigen::VectorXd v0 = vec(s.v0);
      const double v0_m = static_cast<double>(m_norm(s.data.masses, v0));
      for (Eigen::Index a = 0; a < s.data.G.rows(); ++a) {
        const Eigen::VectorXd ga = s.data.G.row(a).transpose();
        const double bound = tol(kappa_gen<Model>(s.cond), n, u) * inv_m_norm(s.data.masses, ga) * v0_m +
                             tangent_rounding(s, a) + n * u * ga.norm() * g.v.norm();
        held.add(std::abs(ga.dot(g.v)), bound, s, i);
      }
    }
    held.expect_ok(static_cast<int>(kStatesPerContact * Model::kK));
  }
}

// (5) the minimum property (1.8): D(w) = sum m/2 (w - v0)^2 over admissible w (G w = 0,
// b.w = -b.v0) is smallest at the generated v. Competitors: the generic result, the M-minimum-
// norm admissible point, and random admissible points around both at scales 1e-6..10 |v - v0|_M
// (null space of [J; c] from JacobiSVD). With r(w) = |w - v0|_M, D = r^2 / 2 and Pythagoras in
// the M metric, r(w) >= r(v_exact) - d(w) and r(v) <= r(v_exact) + d(v) where d is the distance
// from the admissible set: d(v) <= tol_cof |v0|_M, d(w) <= tol_qr max(|w|_M, |v0|_M) (built by
// backward-stable SVD solves). So (D(w) - D(v)) / D(v) >= -(d(v) + d(w)) (r(w) + r(v)) / r(v)^2.
TYPED_TEST(ModelProperties, MinimumPropertyAgainstAdmissibleCompetitors) {
  using Model = TypeParam;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst gap(label<Model>(c, "-(D(w) - D(v)) / D(v)"));
    Worst violation(label<Model>(c, "competitor admissibility"));
    Random rng(seed_of(Model::kName, c) + 77);
    const auto& states = state_sets<Model>()[c].states;
    int competitors = 0;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      const Eigen::VectorXd v0 = vec(s.v0);
      const Eigen::VectorXd& m = s.data.masses;
      const Eigen::VectorXd inv_sqrt_m = m.cwiseSqrt().cwiseInverse();
      const Eigen::Index k = s.data.G.rows();
      Eigen::MatrixXd B(k + 1, static_cast<Eigen::Index>(n));  // [J; c]
      B.topRows(k) = s.data.G * inv_sqrt_m.asDiagonal();
      B.row(k) = s.data.b.cwiseProduct(inv_sqrt_m).transpose();
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::VectorXd target = Eigen::VectorXd::Zero(k + 1);
      target(k) = -s.data.b.dot(v0);
      const Eigen::VectorXd min_norm = inv_sqrt_m.cwiseProduct(svd.solve(target));
      const Eigen::MatrixXd null_basis =
          svd.matrixV().rightCols(static_cast<Eigen::Index>(n) - k - 1);
      const auto generic = impactgen::generic_impact(s.data.G, s.data.b, m, v0);
      ASSERT_EQ(generic.status, ImpactStatus::ok);
      const double v0_m = static_cast<double>(m_norm(m, v0));
      const double r_v = static_cast<double>(m_norm(m, Eigen::VectorXd(g.v - v0)));
      const double d_v = tol(kappa_gen<Model>(s.cond), n, u) * v0_m;
      auto check = [&](const Eigen::VectorXd& w) {
        ++competitors;
        const double r_w = static_cast<double>(m_norm(m, Eigen::VectorXd(w - v0)));
        const double d_w =
            tol(kappa_qr(s.cond), n, u) * std::max(static_cast<double>(m_norm(m, w)), v0_m);
        double viol = 0;
        const double g_rel =
            impactgen::minimum_property_gap<double>(s.data.G, s.data.b, m, v0, g.v, w, 0.0, &viol);
        gap.add(-g_rel, (d_v + d_w) * (r_w + r_v) / (r_v * r_v), s, i);
        // the competitor is admissible to its own bound, in the library's relative measure
        violation.add(viol,
                      d_w / std::max(static_cast<double>(m_norm(m, w)), v0_m) *
                              std::sqrt(m.maxCoeff() / m.minCoeff()) +
                          4 * n * u,
                      s, i);
      };
      check(generic.velocities_after);
      check(min_norm);
      for (int j = 0; j < kCompetitorsPerState && null_basis.cols() > 0; ++j) {
        Eigen::VectorXd z(null_basis.cols());
        for (Eigen::Index t = 0; t < z.size(); ++t) z(t) = rng.normal();
        const double scale = std::pow(10.0, rng.uniform(-6, 1)) * r_v / z.norm();
        const Eigen::VectorXd dw = inv_sqrt_m.cwiseProduct(null_basis * z) * scale;
        check(Eigen::VectorXd((j % 2 == 0 ? generic.velocities_after : min_norm) + dw));
      }
    }
    gap.expect_ok(2 * static_cast<int>(kStatesPerContact));
    violation.expect_ok(competitors);
  }
}

// (6) the two-phase computation of Section 2 (two_phase_impact, e = 1) equals the generated
// (1.3): v the same; the inelastic phase u = (v0 + v) / 2 with b.u = 0; mu = 2 nu. Bounds:
// tol_kkt + tol_cof for v (half of it for u); b.u within |c| (tol_kkt |v0|_M) + n u |b| |u|.
TYPED_TEST(ModelProperties, TwoPhaseEqualsGenerated) {
  using Model = TypeParam;
  constexpr std::size_t n = Model::kN;
  const double u = unit_roundoff<double>();
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst after(label<Model>(c, "|v_two_phase - v_gen|_M / |v0|_M"));
    Worst inelastic(label<Model>(c, "|u - (v0 + v_gen) / 2|_M / |v0|_M"));
    Worst stuck(label<Model>(c, "|b.u|"));
    Worst mu(label<Model>(c, "mu = 2 nu, vs generated"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const AdmissibleState<Model>& s = states[i];
      const Generated<Model, double> g = generated<Model, double>(s);
      ASSERT_EQ(g.status, ImpactStatus::ok) << describe(s, i);
      const Eigen::VectorXd v0 = vec(s.v0);
      const auto two = impactgen::two_phase_impact(s.data.G, s.data.b, s.data.masses, v0);
      ASSERT_EQ(two.status, ImpactStatus::ok) << describe(s, i);
      const double v0_m = static_cast<double>(m_norm(s.data.masses, v0));
      const double bound = tol(kappa_kkt(s.cond), n, u) + tol(kappa_gen<Model>(s.cond), n, u);
      after.add(m_dist(s.data.masses, two.velocities_after, g.v) / v0_m, bound, s, i);
      const Eigen::VectorXd mid = (v0 + g.v) / 2;
      inelastic.add(m_dist(s.data.masses, two.velocities_inelastic, mid) / v0_m, bound / 2, s, i);
      stuck.add(std::abs(two.normal_velocity_inelastic),
                tol(kappa_kkt(s.cond), n, u) * inv_m_norm(s.data.masses, s.data.b) * v0_m +
                    n * u * s.data.b.norm() * two.velocities_inelastic.norm(),
                s, i);
      mu.add(std::abs(two.mu - 2 * two.phase1_mu) + std::abs(two.mu - g.result.mu),
             bound * std::abs(g.result.mu), s, i);
    }
    after.expect_ok(static_cast<int>(kStatesPerContact));
    inelastic.expect_ok(static_cast<int>(kStatesPerContact));
    stuck.expect_ok(static_cast<int>(kStatesPerContact));
    mu.expect_ok(static_cast<int>(kStatesPerContact));
  }
}

// (7) the multipliers: M (v - v0) + G^T lambda + mu b = 0 with the generated lambda and mu
// (paper's signs). impactgen::kkt_residual divides |.|_{M^-1} by |v0|_M + |v|_M +
// sum |lambda_a| |G_a|_{M^-1} + |mu| |b|_{M^-1}; each term of the residual carries the relative
// error of its factor (<= tol_cof), and forming it adds (n + k + 2) u.
TYPED_TEST(ModelProperties, MultipliersSatisfyKkt) {
  using Model = TypeParam;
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
      const double r = impactgen::kkt_residual<double>(s.data.G, s.data.b, s.data.masses, v0, g.v,
                                                       g.lambda, g.result.mu);
      kkt.add(r, tol(kappa_gen<Model>(s.cond), n, u) + (n + Model::kK + 2) * u, s, i);
      // mu = 2 gamma0 / sum m R^2 < 0 for an approaching contact
      sign.add(g.result.mu < 0 ? 0.0 : 1.0, 0.5, s, i);
    }
    kkt.expect_ok(static_cast<int>(kStatesPerContact));
    sign.expect_ok(static_cast<int>(kStatesPerContact));
  }
}

// (8) float and long double instantiations. float: within tol_cof(2^-24) of the double result
// (plus the double bound) whenever the state is well inside float's degeneracy threshold
// (min(A / prod a_aa, nr) > 8 n eps_float; else degenerate is also accepted). long double:
// within tol_cof(2^-64) + tol_qr(2^-64) of the accurate long double generic path, and on average
// closer to it than the double result by far (the ratio of unit roundoffs is 2^-11; at most
// 1/16 is required).
TYPED_TEST(ModelProperties, FloatAndLongDoubleInstantiations) {
  using Model = TypeParam;
  constexpr std::size_t n = Model::kN;
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst single(label<Model>(c, "float: |v_f - v_d|_M / |v0|_M"));
    Worst extended(label<Model>(c, "long double: |v_ld - v_accurate|_M / |v0|_M"));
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
      const Eigen::VectorXd v0 = vec(s.v0);
      const double v0_m = static_cast<double>(m_norm(s.data.masses, v0));
      const bool float_expected_ok =
          std::min(hadamard_ratio(s), s.cond.normal_ratio) >
          8 * n * static_cast<double>(std::numeric_limits<float>::epsilon());
      if (float_expected_ok) {
        EXPECT_EQ(gf.status, ImpactStatus::ok) << describe(s, i);
      } else {
        EXPECT_TRUE(gf.status == ImpactStatus::ok || gf.status == ImpactStatus::degenerate);
      }
      if (gf.status == ImpactStatus::ok) {
        ++float_checked;
        single.add(m_dist(s.data.masses, gf.v, gd.v) / v0_m,
                   tol(kappa_gen<Model>(s.cond), n, unit_roundoff<float>()) +
                       tol(kappa_gen<Model>(s.cond), n, unit_roundoff<double>()),
                   s, i);
      }
      const auto ref = accurate(s);
      ASSERT_EQ(ref.status, ImpactStatus::ok);
      const double e_ld = m_dist(s.data.masses, gl.v, ref.velocities_after) / v0_m;
      const double e_d = m_dist(s.data.masses, gd.v, ref.velocities_after) / v0_m;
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

// (9) status: b.v0 > 0 (the state's v0 reversed) and v0 = 0 give not_approaching with the
// velocities unchanged and zero impulses; a NaN or an infinity in any position, velocity or
// parameter gives non_finite_input and leaves *out untouched (bit for bit).
TYPED_TEST(ModelProperties, StatusNotApproachingAndNonFiniteInput) {
  using Model = TypeParam;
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
    r.conditioning = -1.5;
    return r;
  };
  auto same = [](const Result& a, const Result& b) {
    return a.velocities_after == b.velocities_after && a.multipliers == b.multipliers &&
           a.mu == b.mu && a.normal_velocity_before == b.normal_velocity_before &&
           a.normal_velocity_after == b.normal_velocity_after && a.conditioning == b.conditioning;
  };
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    SCOPED_TRACE(label<Model>(c, "status"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < kStatusStates; ++i) {
      const AdmissibleState<Model>& s = states[i];
      // not approaching: -v0, and the zero velocity
      std::array<double, n> zero{};
      for (const std::array<double, n>& v : {arr<double, n>(-vec(s.v0)), zero}) {
        Result r = sentinel();
        const ImpactStatus st = Model::impact(c, s.q.data(), v.data(), s.params, &r);
        EXPECT_EQ(st, ImpactStatus::not_approaching) << describe(s, i);
        EXPECT_EQ(r.velocities_after, v) << describe(s, i);
        for (double x : r.multipliers) EXPECT_EQ(x, 0.0);
        EXPECT_EQ(r.mu, 0.0);
        const double gamma0 = Model::normal_velocity(c, s.q.data(), v.data(), s.params);
        EXPECT_GE(r.normal_velocity_before, 0.0);
        EXPECT_NEAR(r.normal_velocity_before, gamma0,
                    n * unit_roundoff<double>() * s.data.b.norm() * vec(v).norm());
        EXPECT_EQ(r.normal_velocity_after, r.normal_velocity_before);
      }
      // non-finite input, one value at a time
      for_each_non_finite_input<Model>(
          s.q, s.v0, s.params,
          [&](const auto& q, const auto& v0, const auto& params, std::size_t j, double bad) {
            Result r = sentinel();
            const ImpactStatus st = Model::impact(c, q.data(), v0.data(), params, &r);
            EXPECT_EQ(st, ImpactStatus::non_finite_input)
                << "input " << j << " = " << bad << " at " << describe(s, i);
            EXPECT_TRUE(same(r, sentinel()))
                << "output changed, input " << j << " = " << bad << " at " << describe(s, i);
          });
    }
  }
}

// (10) the generated double and long double results against the exact reference
// (reference_impact on the exact rational values of the double inputs): v within tol_cof of
// each precision, mu relative within tol_cof, the impulse G^T lambda within tol_cof in the
// kkt_residual scale; the reference's data (masses, G, b) equals the generated data to a few
// roundings (this also checks that Parameters<> is in model-file order).
TYPED_TEST(ModelProperties, MatchesHighPrecisionReference) {
  using Model = TypeParam;
  using GiNaC::numeric;
  constexpr std::size_t n = Model::kN, k = Model::kK;
  impactgen::Diagnostics diags;
  const auto model = impactgen::load_model(
      std::string(IMPACTGEN_SOURCE_DIR "/models/") + Model::kName + ".toml", diags);
  ASSERT_TRUE(model.has_value());
  ASSERT_EQ(model->coordinates.size(), n);
  ASSERT_EQ(model->constraints.size(), k);
  ASSERT_EQ(model->contacts.size(), Model::kContacts);
  ASSERT_EQ(model->parameters.size(), Model::kP);
  // defaults in the same order as the model file
  const auto defaults =
      parameter_values<Model, double>(typename Model::template Parameters<double>{});
  for (std::size_t j = 0; j < Model::kP; ++j)
    EXPECT_EQ(defaults[j], model->parameters[j].default_value.to_double())
        << model->parameters[j].name;
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_EQ(Model::coordinate_name(i), model->coordinates[i].name);
  // exact value of a long double (64-bit significand split in two 32-bit halves)
  auto exact_ld = [](LD x) {
    int e = 0;
    const LD m = std::frexp(x, &e);  // |m| in [0.5, 1)
    const LD scaled = std::ldexp(m, 64);
    const LD hi = std::trunc(std::ldexp(scaled, -32));
    const LD lo = scaled - std::ldexp(hi, 32);
    const numeric value =
        numeric(static_cast<long>(hi)) * numeric(4294967296L) + numeric(static_cast<long>(lo));
    return value * GiNaC::ex_to<numeric>(GiNaC::pow(numeric(2), e - 64));
  };
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    Worst data(label<Model>(c, "reference data vs generated data"));
    Worst vd(label<Model>(c, "double: |v - v_ref|_M / |v0|_M"));
    Worst vl(label<Model>(c, "long double: |v - v_ref|_M / |v0|_M"));
    Worst mu(label<Model>(c, "double: |mu - mu_ref| / |mu_ref|"));
    Worst impulse(label<Model>(c, "double: bilateral impulse vs reference"));
    const auto& states = state_sets<Model>()[c].states;
    for (std::size_t i = 0; i < kReferenceStates; ++i) {
      const AdmissibleState<Model>& s = states[i];
      impactgen::ExactState exact;
      for (std::size_t t = 0; t < n; ++t) {
        exact.positions.push_back(impactgen::exact_value_of(s.q[t]));
        exact.velocities.push_back(impactgen::exact_value_of(s.v0[t]));
      }
      for (double p : parameter_values<Model, double>(s.params))
        exact.parameters.push_back(impactgen::exact_value_of(p));
      const impactgen::ReferenceImpact ref = impactgen::reference_impact(*model, c, exact, 50);
      ASSERT_EQ(ref.status, ImpactStatus::ok) << describe(s, i);
      EXPECT_TRUE(ref.exact);
      const Generated<Model, double> gd = generated<Model, double>(s);
      const Generated<Model, LD> gl = generated<Model, LD>(s);
      ASSERT_EQ(gd.status, ImpactStatus::ok);
      ASSERT_EQ(gl.status, ImpactStatus::ok);
      const double u = unit_roundoff<double>();
      // data: masses exact, G and b entries within 4 u of the largest of their row
      for (std::size_t t = 0; t < n; ++t) {
        data.add(std::abs(ref.masses[t].to_double() - s.data.masses(static_cast<Eigen::Index>(t))),
                 4 * u * s.data.masses(static_cast<Eigen::Index>(t)), s, i);
        const Eigen::Index ti = static_cast<Eigen::Index>(t);
        data.add(std::abs(ref.contact_gradient[t].to_double() - s.data.b(ti)),
                 4 * u * s.data.b.cwiseAbs().maxCoeff(), s, i);
        for (std::size_t a = 0; a < k; ++a) {
          const Eigen::Index ai = static_cast<Eigen::Index>(a);
          data.add(std::abs(ref.constraint_jacobian[a][t].to_double() - s.data.G(ai, ti)),
                   4 * u * s.data.G.row(ai).cwiseAbs().maxCoeff(), s, i);
        }
      }
      // velocities, differences exact
      numeric v0_m2 = 0, err_d2 = 0, err_l2 = 0;
      for (std::size_t t = 0; t < n; ++t) {
        const numeric& m = ref.masses[t];
        const numeric dd =
            impactgen::exact_value_of(gd.result.velocities_after[t]) - ref.velocities_after[t];
        const numeric dl = exact_ld(gl.result.velocities_after[t]) - ref.velocities_after[t];
        v0_m2 += m * exact.velocities[t] * exact.velocities[t];
        err_d2 += m * dd * dd;
        err_l2 += m * dl * dl;
      }
      const double v0_m = std::sqrt(v0_m2.to_double());
      vd.add(std::sqrt(err_d2.to_double()) / v0_m, tol(kappa_gen<Model>(s.cond), n, u), s, i);
      vl.add(std::sqrt(err_l2.to_double()) / v0_m, tol(kappa_gen<Model>(s.cond), n, unit_roundoff<LD>()),
             s, i);
      const double mu_ref = ref.mu.to_double();
      mu.add(std::abs((impactgen::exact_value_of(gd.result.mu) - ref.mu).to_double()) /
                 std::abs(mu_ref),
             tol(kappa_gen<Model>(s.cond), n, u), s, i);
      // |G^T (lambda - lambda_ref)|_{M^-1} against the kkt_residual scale
      Eigen::VectorXd lam_diff(static_cast<Eigen::Index>(k));
      double scale = 2 * v0_m + std::abs(mu_ref) * inv_m_norm(s.data.masses, s.data.b);
      for (std::size_t a = 0; a < k; ++a) {
        lam_diff(static_cast<Eigen::Index>(a)) =
            (impactgen::exact_value_of(gd.result.multipliers[a]) - ref.multipliers[a]).to_double();
        scale += std::abs(ref.multipliers[a].to_double()) *
                 inv_m_norm(s.data.masses, s.data.G.row(static_cast<Eigen::Index>(a)).transpose());
      }
      const Eigen::VectorXd imp = s.data.G.transpose() * lam_diff;
      impulse.add(inv_m_norm(s.data.masses, imp) / scale, tol(kappa_gen<Model>(s.cond), n, u), s, i);
    }
    data.expect_ok();
    vd.expect_ok(static_cast<int>(kReferenceStates));
    vl.expect_ok(static_cast<int>(kReferenceStates));
    mu.expect_ok(static_cast<int>(kReferenceStates));
    impulse.expect_ok(static_cast<int>(kReferenceStates));
  }
}

}  // namespace
