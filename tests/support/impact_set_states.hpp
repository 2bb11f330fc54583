// @file impact_set_states.hpp: the impact sets of generated models as test types, and random
// admissible states of a set (all its contacts closed at once), reproducible from a fixed seed,
// with the conditioning numbers the tests derive their tolerances from.
//
// TestSet<M, S> is impact set S (a generated ImpactSet_<set>, listed in M::ImpactSets) of the
// generated `struct Model` M: TestModel<M> (model_adapter.hpp) plus the set's contacts, their
// restitutions and the set routine as `impact` (Result is then the set's MultiImpactResult).
// SetsOf<TypeList<M...>>::type lists every set of every model.
//
// A state of impact set S (P contacts) is admissible when
//   time:        t uniform in [-L, L] for a model with moving constraints (else 0);
//   positions:   f(q, t) = 0 and phi_j(q, t) = 0 for every j in S (to kManifoldTolerance
//                relative), no other contact penetrated;
//   velocities:  C v0 + c = 0 (C: the velocity-level bilateral rows, c their offsets);
//   parameters:  the defaults, or (every other state) random values near them, masses > 0; the
//                restitution parameters keep their defaults.
// Positions come from a random start of size ~L (length_of) projected onto {f = 0, phi_S = 0}
// by minimum-norm Gauss-Newton steps on [f; phi_S] with the generated Jacobians [G; B], other
// contacts that the result penetrates held open at a random gap (admissible_states.hpp).
// Velocities, in the kinetic metric (w = M^1/2 v, N an orthonormal basis of null(J),
// J = C M^-1/2, E = B M^-1/2, T = E N the contact normals in the tangent space, v_p the
// M-smallest admissible velocity, 0 without offsets; for a format v2 model M^-1/2 stands for
// L^-T, M(q) = L L^T, as in admissible_states.hpp):
//   Family::mixed        v0 = v_p + M^-1/2 N z, z ~ N(0, s^2 I). Draws in which no contact
//                        approaches (B v0 + b0 >= 0) are kept apart (not_approaching) for the
//                        status tests and drawn again: each stored state has at least one
//                        approaching contact.
//   Family::approaching  normal velocities prescribed: gamma_j = -a_j |E_j| |z|, a_j uniform in
//                        [kMinApproachRatio, 1); z is the random z projected onto
//                        T z = gamma - (B v_p + b0): every contact approaches.
// Rejected (and counted): projections that do not converge, states penetrating another contact
// after the repairs, ill-conditioned states (cond(J) > kMaxCondJ, or T not of full row rank P
// with rho^2 = |E|^2 / sigma_min(T)^2 > 1 / kMinNormalRatio), velocities above their
// construction rounding (velocity_tolerance), and approaching draws whose computed gamma0 is not
// negative for every contact.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "admissible_states.hpp"
#include "impactgen/impact_types.hpp"
#include "impactgen/small_lcp.hpp"
#include "model_adapter.hpp"
#include "type_lists.hpp"

namespace impactgen_test {

template <typename M, typename ImpactSet>
struct TestSet : TestModel<M> {
  using Base = TestModel<M>;
  using Generated = M;
  using Set = ImpactSet;
  static constexpr std::size_t kSetSize = ImpactSet::kNumContacts;
  template <typename S>
  using Parameters = typename Base::template Parameters<S>;
  template <typename S>
  using Result = typename ImpactSet::template Result<S>;

  // "<model>_<set>"
  static std::string name() { return std::string(M::kName) + "_" + ImpactSet::kName; }
  // the model index of the set's contact j
  static std::size_t contact(std::size_t j) { return ImpactSet::kContacts[j]; }
  // the restitution of each set contact, in set order
  template <typename S>
  static std::array<S, kSetSize> restitutions(const Parameters<S>& p) {
    std::array<S, kSetSize> e{};
    for (std::size_t j = 0; j < kSetSize; ++j) e[j] = Base::restitution(contact(j), p);
    return e;
  }
  // the set routine (both phases)
  template <typename S>
  static impactgen::ImpactStatus impact(const S* q, S t, const S* v0, const Parameters<S>& p,
                                        Result<S>* out) {
    if constexpr (Base::kUsesTime) {
      return ImpactSet::impact(q, t, v0, p, out);
    } else {
      (void)t;
      return ImpactSet::impact(q, v0, p, out);
    }
  }
};

// SetsOf<TypeList<M...>>::type: every impact set of every model, in order
template <typename Models>
struct SetsOf;
template <typename... M>
struct SetsOf<impactgen::TypeList<M...>> {
  using type = typename Concat<typename Bind<TestSet, M, typename M::ImpactSets>::type...>::type;
};

// Numeric data of an impact set at (q, t, params), as Eigen objects.
struct SetData {
  Eigen::MatrixXd C;          // r x n velocity-level bilateral rows
  Eigen::VectorXd c;          // their offsets: admissible velocities satisfy C v + c = 0
  Eigen::MatrixXd B;          // P x n contact gradients, in set order
  Eigen::VectorXd b0;         // P contact offsets dphi_j/dt
  MassMetric<double> metric;  // M(q, t): diag(masses) for v1 (mass_metric.hpp)
};

template <typename Set>
SetData set_data(const double* q, double t,
                 const typename Set::template Parameters<double>& params) {
  constexpr std::size_t n = Set::kN, p = Set::kSetSize;
  const auto ni = static_cast<Eigen::Index>(n);
  const ModelData<double> d = model_data<Set, double>(Set::contact(0), q, t, params);
  SetData out;
  out.C = d.C;
  out.c = d.c;
  out.metric = d.metric;
  std::array<double, n> tmp{};
  out.B.resize(static_cast<Eigen::Index>(p), ni);
  out.b0.resize(static_cast<Eigen::Index>(p));
  for (std::size_t j = 0; j < p; ++j) {
    Set::contact_jacobian(Set::contact(j), q, t, params, tmp.data());
    out.B.row(static_cast<Eigen::Index>(j)) = Eigen::Map<const Eigen::RowVectorXd>(tmp.data(), ni);
    out.b0(static_cast<Eigen::Index>(j)) = Set::contact_offset(Set::contact(j), q, t, params);
  }
  return out;
}

// Conditioning of one impact-set problem (Eigen JacobiSVD), in the kinetic metric.
struct SetConditioning {
  double cond_j = 1;     // cond2(J), J = C M^-1/2 (1 without bilateral rows); cond(a) = cond_j^2
  double sigma_min = 0;  // smallest singular value of T (P of them; 0 if rank T < P)
  double sigma_max = 0;  // largest singular value of T (|T|_2; D = T T^T has |D|_2 = sigma_max^2)
  double e_norm = 0;     // |E|_2, E = B M^-1/2 (the normals before projection)
  double cond_t() const { return sigma_max / sigma_min; }  // cond(D) = cond_t^2
  double rho() const { return e_norm / sigma_min; }        // >= 1; 1 / sqrt(normal ratio) if P = 1
};

// The metric objects of the state: N (orthonormal basis of null J), E and T = E N, and v_p.
struct SetGeometry {
  Eigen::MatrixXd N, E, T;
  Eigen::VectorXd v_p;  // the M-smallest admissible velocity (0 without offsets)
  SetConditioning cond;
};

inline SetGeometry set_geometry(const SetData& d) {
  SetGeometry g;
  const VelocitySpace space = velocity_space(d.C, d.c, d.metric);
  g.N = space.N;
  g.v_p = space.v_p;
  g.cond.cond_j = conditioning(d.C, d.B.row(0).transpose(), d.metric).cond_j;
  g.E = d.metric.unit_rows(d.B);
  g.T = g.E * g.N;
  const Eigen::Index p = d.B.rows();
  g.cond.e_norm = Eigen::JacobiSVD<Eigen::MatrixXd>(g.E).singularValues()(0);
  if (g.T.cols() >= p) {
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(g.T).singularValues();
    g.cond.sigma_max = s(0);
    g.cond.sigma_min = s(p - 1);
  }
  return g;
}

// The admissible velocity v* of the closed set (C v* + c = 0, B v* + b0 = 0), M-smallest: 0
// without offsets. In w = v - v* the set's problem is the scleronomic one (C w = 0, normal
// velocities B w), so the energy statements of theory.md hold for E(v) = 1/2 |v - v*|_M^2.
inline Eigen::VectorXd set_reference_velocity(const SetData& d) {
  const Eigen::Index n = d.metric.size(), r = d.C.rows(), p = d.B.rows();
  Eigen::MatrixXd rows(r + p, n);
  Eigen::VectorXd rhs(r + p);
  rows.topRows(r) = d.metric.unit_rows(d.C);
  rows.bottomRows(p) = d.metric.unit_rows(d.B);
  rhs.head(r) = -d.c;
  rhs.tail(p) = -d.b0;
  return d.metric.from_unit(rows.completeOrthogonalDecomposition().solve(rhs));
}

enum class Family { mixed, approaching };

inline const char* to_string(Family f) { return f == Family::mixed ? "mixed" : "approaching"; }

// One admissible state of an impact set with what the tests derive tolerances from.
template <typename Set>
struct SetState {
  Family family = Family::mixed;
  double t = 0;  // the impact instant (0 unless Set::kUsesTime)
  std::array<double, Set::kN> q{}, v0{};
  typename Set::template Parameters<double> params{};
  bool perturbed = false;  // parameters drawn near the defaults (else the defaults)
  SetData data;
  SetGeometry geometry;
  Eigen::VectorXd gamma0;        // B v0 + b0
  Eigen::VectorXd v_star;        // set_reference_velocity (0 without offsets)
  bool fixed = true;             // no offsets at all (c = 0, b0 = 0): v* = 0
  double manifold_residual = 0;  // max relative residual of [f; phi_S] at q
  double mass_ratio = 1;         // cond(M) (max m / min m for v1)
};

// Counts of the rejected draws.
struct SetGenerationStats {
  int attempts = 0;
  int projection_failures = 0;  // Gauss-Newton did not reach kManifoldTolerance
  int penetrating = 0;          // a contact outside the set has phi < 0 after the repairs
  int ill_conditioned = 0;      // cond(J) > kMaxCondJ, or rank T < P, or rho^2 > 1/kMinNormalRatio
  int velocity_failures = 0;    // |C_a v0 + c_a| > velocity_tolerance
  int not_approaching = 0;      // mixed: no contact approaches (kept apart, drawn again)
  int sign_failures = 0;        // approaching: some computed gamma0_j >= 0
  double max_manifold_residual = 0;
};

template <typename Set>
struct SetStateSet {
  std::vector<SetState<Set>> states;
  std::vector<SetState<Set>> not_approaching;  // mixed draws in which no contact approaches
  SetGenerationStats stats;
};

// the state's data, geometry and derived velocities (q, t, v0, params set)
template <typename Set>
void complete_set_state(SetState<Set>& s) {
  constexpr std::size_t p = Set::kSetSize;
  s.data = set_data<Set>(s.q.data(), s.t, s.params);
  s.geometry = set_geometry(s.data);
  s.mass_ratio = s.data.metric.ratio();
  s.fixed = (s.data.c.array() == 0).all() && (s.data.b0.array() == 0).all();
  s.v_star = s.fixed ? Eigen::VectorXd::Zero(Set::kN) : set_reference_velocity(s.data);
  s.gamma0.resize(static_cast<Eigen::Index>(p));
  for (std::size_t j = 0; j < p; ++j)
    s.gamma0(static_cast<Eigen::Index>(j)) =
        Set::normal_velocity(Set::contact(j), s.q.data(), s.t, s.v0.data(), s.params);
}

// `count` admissible states of the impact set of `family`, reproducible from `seed`; every
// odd-numbered state has random parameters (as admissible_states: mass parameters scaled by a
// log-uniform factor in [1/mass_factor, mass_factor], the others by 1 + U(-0.02, 0.02), except
// the restitution parameters). Stops after 50 * count attempts (stats tell).
template <typename Set>
SetStateSet<Set> set_states(Family family, std::size_t count, std::uint64_t seed,
                            double mass_factor = 4) {
  constexpr std::size_t n = Set::kN, p = Set::kSetSize;
  SetStateSet<Set> out;
  SetGenerationStats& stats = out.stats;
  Random rng(seed);
  const std::array<bool, Set::kP> is_mass = mass_parameters<Set>();
  const std::array<bool, Set::kP> fixed = restitution_parameters<Set>();
  const double length = length_of<Set>();
  std::vector<std::size_t> closed;
  for (std::size_t j = 0; j < p; ++j) closed.push_back(Set::contact(j));
  const int max_attempts = 50 * static_cast<int>(count);
  while (out.states.size() < count && stats.attempts < max_attempts) {
    ++stats.attempts;
    SetState<Set> s;
    s.family = family;
    s.perturbed = out.states.size() % 2 == 1;
    if (s.perturbed) perturb_parameters<Set>(s.params, is_mass, fixed, rng, mass_factor);
    s.t = draw_time<Set>(rng);
    // positions
    for (std::size_t i = 0; i < n; ++i) s.q[i] = 0.7 * length * rng.normal();
    bool repaired = false;
    const detail::Placement placed =
        detail::place<Set>(closed, s.q, s.t, s.params, length, rng, s.manifold_residual, repaired);
    if (placed == detail::Placement::projection_failure) {
      ++stats.projection_failures;
      continue;
    }
    if (placed == detail::Placement::penetrating) {
      ++stats.penetrating;
      continue;
    }
    s.data = set_data<Set>(s.q.data(), s.t, s.params);
    if (!s.data.metric.positive_definite()) {  // v2: M(q) singular here (v1: cannot happen)
      ++stats.ill_conditioned;
      continue;
    }
    s.geometry = set_geometry(s.data);
    const SetConditioning& cond = s.geometry.cond;
    s.mass_ratio = s.data.metric.ratio();
    if (!(cond.cond_j <= kMaxCondJ) || !(cond.sigma_min > 0) ||
        !(cond.rho() * cond.rho() <= 1 / kMinNormalRatio)) {
      ++stats.ill_conditioned;
      continue;
    }
    // velocities
    const Eigen::MatrixXd& T = s.geometry.T;
    const double speed = std::exp(rng.uniform(-1, 1));
    Eigen::VectorXd z(T.cols());
    for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = speed * rng.normal();
    if (family == Family::approaching) {
      Eigen::VectorXd gamma(static_cast<Eigen::Index>(p));
      for (Eigen::Index j = 0; j < gamma.size(); ++j)
        gamma(j) = -rng.uniform(kMinApproachRatio, 1) * s.geometry.E.row(j).norm() * z.norm();
      const Eigen::VectorXd offset = s.data.B * s.geometry.v_p + s.data.b0;
      z += T.completeOrthogonalDecomposition().solve(gamma - offset - T * z);
    }
    const Eigen::VectorXd v0 = s.geometry.v_p + s.data.metric.from_unit(s.geometry.N * z);
    if (!(velocity_residual_ratio(s.data.C, s.data.c, v0, s.mass_ratio) <= 1)) {
      ++stats.velocity_failures;
      continue;
    }
    for (std::size_t i = 0; i < n; ++i) s.v0[i] = v0(static_cast<Eigen::Index>(i));
    complete_set_state(s);
    if (family == Family::approaching && !(s.gamma0.array() < 0).all()) {
      ++stats.sign_failures;
      continue;
    }
    stats.max_manifold_residual = std::max(stats.max_manifold_residual, s.manifold_residual);
    if (!(s.gamma0.array() < 0).any()) {
      ++stats.not_approaching;
      out.not_approaching.push_back(s);
      continue;
    }
    out.states.push_back(s);
  }
  return out;
}

}  // namespace impactgen_test
