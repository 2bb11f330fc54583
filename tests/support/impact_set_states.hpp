// @file impact_set_states.hpp: random admissible states of a generated model's impact set (all
// contacts of the set closed at once), reproducible from a fixed seed, with the conditioning
// numbers the tests derive their tolerances from.
//
// A state of impact set S (P contacts) is admissible when
//   positions:   f(q) = 0 and phi_j(q) = 0 for every j in S (to kManifoldTolerance relative), no
//                other contact penetrated;
//   velocities:  C v0 = 0 (C: the velocity-level bilateral rows; the set models are
//                scleronomic, c = b0 = 0);
//   parameters:  the defaults, or (every other state) random values near them, masses > 0; the
//                restitution parameters (the model's last kRestitutionParameters) keep their
//                defaults.
// Positions come from a random start of size ~Model::kLength projected onto {f = 0, phi_S = 0}
// by minimum-norm Gauss-Newton steps on [f; phi_S] with the generated Jacobians [G; B].
// Velocities, in the kinetic metric (w = M^1/2 v, N an orthonormal basis of null(J),
// J = C M^-1/2, E = B M^-1/2, T = E N the contact normals in the tangent space):
//   Family::mixed        v0 = M^-1/2 N z, z ~ N(0, s^2 I). Draws in which no contact approaches
//                        (B v0 >= 0) are kept apart (not_approaching) for the status tests and
//                        drawn again: each stored state has at least one approaching contact.
//   Family::approaching  normal velocities prescribed: gamma_j = -a_j |E_j| |z|, a_j uniform in
//                        [kMinApproachRatio, 1); z is the random z projected onto T z = gamma
//                        (z + T^+ (gamma - T z)): every contact approaches.
// Rejected (and counted): projections that do not converge, states penetrating another contact,
// ill-conditioned states (cond(J) > kMaxCondJ, or T not of full row rank P with
// rho^2 = |E|^2 / sigma_min(T)^2 > 1 / kMinNormalRatio), and approaching draws whose computed
// gamma0 is not negative for every contact.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "admissible_states.hpp"
#include "impactgen/impact_types.hpp"
#include "impactgen/small_lcp.hpp"
#include "model_adapter.hpp"

// Defines impactgen_test::NS##_##SET##_set, the adapter of impact set SET of generated namespace
// NS. It extends NS##_model (IMPACTGEN_TEST_MODEL_ADAPTER(NS, LENGTH) must come first: sizes,
// masses, constraints, contacts, the characteristic length) with the set's contacts, the
// velocity-level bilateral rows, the restitutions and the set routine as `impact` (Result is
// then the set's MultiImpactResult). RESTITUTION_PARAMETERS: how many trailing parameters are the
// set contacts' restitutions (in set order; 0 when they are literals); the variadic rest lists
// the restitution of each set contact, in set order, as calls on `p` (restitution_c01(p), ...).
#define IMPACTGEN_TEST_SET_ADAPTER(NS, SET, RESTITUTION_PARAMETERS, ...)                   \
  namespace impactgen_test {                                                               \
  struct NS##_##SET##_set : NS##_model {                                                   \
    static constexpr const char* kName = #NS "_" #SET;                                     \
    static constexpr std::size_t kRows = ::NS::kNumBilateralRows;                          \
    static constexpr std::size_t kSetSize = std::size(::NS::kImpactSet_##SET);             \
    static constexpr std::size_t kRestitutionParameters = RESTITUTION_PARAMETERS;          \
    static_assert(kRestitutionParameters == 0 || kRestitutionParameters == kSetSize);      \
    template <typename S>                                                                  \
    using Result = ::NS::MultiImpactResult_##SET<S>;                                       \
    static std::size_t contact(std::size_t j) { return ::NS::kImpactSet_##SET[j]; }        \
    template <typename S>                                                                  \
    static void bilateral_rows(const S* q, const Parameters<S>& p, S* C) {                 \
      ::NS::bilateral_rows(q, p, C);                                                       \
    }                                                                                      \
    template <typename S>                                                                  \
    static void bilateral_offsets(const S* q, const Parameters<S>& p, S* c) {              \
      ::NS::bilateral_offsets(q, p, c);                                                    \
    }                                                                                      \
    template <typename S>                                                                  \
    static std::array<S, kSetSize> restitutions(const Parameters<S>& p) {                  \
      using namespace ::NS;                                                                \
      return {{__VA_ARGS__}};                                                              \
    }                                                                                      \
    template <typename S>                                                                  \
    static impactgen::ImpactStatus impact(const S* q, const S* v0, const Parameters<S>& p, \
                                          Result<S>* out) {                                \
      return ::NS::impact_##SET(q, v0, p, out);                                            \
    }                                                                                      \
  };                                                                                       \
  }

namespace impactgen_test {

// Numeric data of an impact set at (q, params), as Eigen objects.
struct SetData {
  Eigen::MatrixXd C;       // r x n velocity-level bilateral rows
  Eigen::VectorXd c;       // their offsets (0 for the scleronomic set models)
  Eigen::MatrixXd B;       // P x n contact gradients, in set order
  Eigen::VectorXd masses;  // per coordinate
};

template <typename Set>
SetData set_data(const double* q, const typename Set::template Parameters<double>& params) {
  constexpr std::size_t n = Set::kN, r = Set::kRows, p = Set::kSetSize;
  const auto ni = static_cast<Eigen::Index>(n);
  SetData d;
  std::array<double, r * n + 1> rows{};
  std::array<double, r + 1> offsets{};
  Set::bilateral_rows(q, params, rows.data());
  Set::bilateral_offsets(q, params, offsets.data());
  d.C.resize(static_cast<Eigen::Index>(r), ni);
  d.c.resize(static_cast<Eigen::Index>(r));
  for (std::size_t a = 0; a < r; ++a) {
    d.c(static_cast<Eigen::Index>(a)) = offsets[a];
    for (std::size_t i = 0; i < n; ++i)
      d.C(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i)) = rows[a * n + i];
  }
  std::array<double, n> tmp{};
  d.B.resize(static_cast<Eigen::Index>(p), ni);
  for (std::size_t j = 0; j < p; ++j) {
    Set::contact_jacobian(Set::contact(j), q, params, tmp.data());
    d.B.row(static_cast<Eigen::Index>(j)) = Eigen::Map<const Eigen::RowVectorXd>(tmp.data(), ni);
  }
  Set::masses(params, tmp.data());
  d.masses = Eigen::Map<const Eigen::VectorXd>(tmp.data(), ni);
  return d;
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

// The metric objects of the state: N (orthonormal basis of null J), E and T = E N.
struct SetGeometry {
  Eigen::MatrixXd N, E, T;
  SetConditioning cond;
};

inline SetGeometry set_geometry(const SetData& d) {
  SetGeometry g;
  const Eigen::Index n = d.masses.size(), r = d.C.rows();
  const Eigen::VectorXd inv_sqrt_m = d.masses.cwiseSqrt().cwiseInverse();
  g.N = Eigen::MatrixXd::Identity(n, n);
  if (r > 0) {
    const Eigen::MatrixXd J = d.C * inv_sqrt_m.asDiagonal();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
    const Eigen::VectorXd& s = svd.singularValues();
    g.cond.cond_j = s(r - 1) > 0 ? s(0) / s(r - 1) : std::numeric_limits<double>::infinity();
    g.N = svd.matrixV().rightCols(n - r);
  }
  g.E = d.B * inv_sqrt_m.asDiagonal();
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

enum class Family { mixed, approaching };

inline const char* to_string(Family f) { return f == Family::mixed ? "mixed" : "approaching"; }

// One admissible state of an impact set with what the tests derive tolerances from.
template <typename Set>
struct SetState {
  Family family = Family::mixed;
  std::array<double, Set::kN> q{}, v0{};
  typename Set::template Parameters<double> params{};
  bool perturbed = false;  // parameters drawn near the defaults (else the defaults)
  SetData data;
  SetGeometry geometry;
  Eigen::VectorXd gamma0;        // B v0
  double manifold_residual = 0;  // max relative residual of [f; phi_S] at q
  double mass_ratio = 1;         // max m / min m
};

// Counts of the rejected draws.
struct SetGenerationStats {
  int attempts = 0;
  int projection_failures = 0;  // Gauss-Newton did not reach kManifoldTolerance
  int penetrating = 0;          // a contact outside the set has phi < 0
  int ill_conditioned = 0;      // cond(J) > kMaxCondJ, or rank T < P, or rho^2 > 1/kMinNormalRatio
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

namespace detail {

// [f; phi_S] and its Jacobian [G; B] at q
template <typename Set>
void set_rows(const std::array<double, Set::kN>& q,
              const typename Set::template Parameters<double>& params, Eigen::VectorXd& F,
              Eigen::MatrixXd& jac) {
  constexpr std::size_t n = Set::kN, k = Set::kK, p = Set::kSetSize;
  std::array<double, k + 1> f{};
  Set::constraint_residuals(q.data(), params, f.data());
  const SetData d = set_data<Set>(q.data(), params);
  F.resize(static_cast<Eigen::Index>(k + p));
  jac.resize(static_cast<Eigen::Index>(k + p), static_cast<Eigen::Index>(n));
  for (std::size_t a = 0; a < k; ++a) F(static_cast<Eigen::Index>(a)) = f[a];
  jac.topRows(static_cast<Eigen::Index>(k)) = d.C.topRows(static_cast<Eigen::Index>(k));
  for (std::size_t j = 0; j < p; ++j)
    F(static_cast<Eigen::Index>(k + j)) = Set::phi(Set::contact(j), q.data(), params);
  jac.bottomRows(static_cast<Eigen::Index>(p)) = d.B;
}

}  // namespace detail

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
  const int max_attempts = 50 * static_cast<int>(count);
  while (out.states.size() < count && stats.attempts < max_attempts) {
    ++stats.attempts;
    SetState<Set> s;
    s.family = family;
    s.perturbed = out.states.size() % 2 == 1;
    if (s.perturbed)
      perturb_parameters<Set>(s.params, is_mass, rng, mass_factor, Set::kRestitutionParameters);
    // positions
    for (std::size_t i = 0; i < n; ++i) s.q[i] = 0.7 * Set::kLength * rng.normal();
    s.manifold_residual = detail::gauss_newton_project(
        s.q, Set::kLength,
        [&](const auto& x, auto& F, auto& jac) { detail::set_rows<Set>(x, s.params, F, jac); });
    if (!(s.manifold_residual <= kManifoldTolerance)) {
      ++stats.projection_failures;
      continue;
    }
    bool penetrating = false;
    for (std::size_t c = 0; c < Set::kContacts; ++c) {
      bool in_set = false;
      for (std::size_t j = 0; j < p; ++j) in_set |= Set::contact(j) == c;
      if (!in_set && Set::phi(c, s.q.data(), s.params) < 0) penetrating = true;
    }
    if (penetrating) {
      ++stats.penetrating;
      continue;
    }
    s.data = set_data<Set>(s.q.data(), s.params);
    s.geometry = set_geometry(s.data);
    const SetConditioning& cond = s.geometry.cond;
    s.mass_ratio = s.data.masses.maxCoeff() / s.data.masses.minCoeff();
    if (!(cond.cond_j <= kMaxCondJ) || !(cond.sigma_min > 0) ||
        !(cond.rho() * cond.rho() <= 1 / kMinNormalRatio)) {
      ++stats.ill_conditioned;
      continue;
    }
    // velocities
    const Eigen::VectorXd inv_sqrt_m = s.data.masses.cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd& T = s.geometry.T;
    const double speed = std::exp(rng.uniform(-1, 1));
    Eigen::VectorXd z(T.cols());
    for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = speed * rng.normal();
    if (family == Family::approaching) {
      Eigen::VectorXd gamma(static_cast<Eigen::Index>(p));
      for (Eigen::Index j = 0; j < gamma.size(); ++j)
        gamma(j) = -rng.uniform(kMinApproachRatio, 1) * s.geometry.E.row(j).norm() * z.norm();
      z += T.completeOrthogonalDecomposition().solve(gamma - T * z);
    }
    const Eigen::VectorXd v0 = inv_sqrt_m.cwiseProduct(s.geometry.N * z);
    for (std::size_t i = 0; i < n; ++i) s.v0[i] = v0(static_cast<Eigen::Index>(i));
    s.gamma0.resize(static_cast<Eigen::Index>(p));
    for (std::size_t j = 0; j < p; ++j)
      s.gamma0(static_cast<Eigen::Index>(j)) =
          Set::normal_velocity(Set::contact(j), s.q.data(), s.v0.data(), s.params);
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
