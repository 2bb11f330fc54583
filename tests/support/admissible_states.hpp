// @file admissible_states.hpp: random admissible impact states of a generated model, reproducible
// from a fixed seed, with the conditioning numbers the tests derive their tolerances from.
//
// A state of contact c is admissible when
//   positions:   f(q) = 0 and phi_c(q) = 0 (to ~1e-14 relative), no other contact penetrated;
//   velocities:  G v0 = 0 (tangent to the constraint manifold) and b.v0 < 0 (approaching);
//   parameters:  the defaults, or (every other state) random values near them, masses > 0.
// Positions come from a random start of size ~Model::kLength projected onto {f = 0, phi_c = 0}
// by minimum-norm Gauss-Newton steps on [f; phi_c] with the generated Jacobians [G; b].
// Velocities are random in the kinetic metric: v0 = M^-1/2 N z, N an orthonormal basis of
// null(J), J = G M^-1/2, z ~ N(0, s^2 I), then negated if b.v0 > 0.
// Rejected (and counted): projections that do not converge, states penetrating another
// contact, ill-conditioned states (cond(J) > kMaxCondJ or normal ratio < kMinNormalRatio), and
// grazing states (|b.v0| < kMinApproachRatio |b| |v0|).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "model_adapter.hpp"

namespace impactgen_test {

inline constexpr double kMaxCondJ = 1e4;             // cond(a) = cond(J)^2 <= 1e8
inline constexpr double kMinNormalRatio = 1e-6;      // contact normal well out of span(G)
inline constexpr double kMinApproachRatio = 1e-3;    // not grazing
inline constexpr double kManifoldTolerance = 1e-14;  // relative residual of [f; phi_c]

// Portable random numbers (std::mt19937_64 is fully specified; the distributions of <random>
// are not, so uniform and normal variates are formed here).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  // uniform in [0, 1)
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // uniform in [lo, hi)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // standard normal (Box-Muller)
  double normal() {
    const double r = std::sqrt(-2.0 * std::log1p(-uniform()));
    return r * std::cos(6.283185307179586 * uniform());
  }

 private:
  std::mt19937_64 engine_;
};

// Conditioning of one impact problem, computed with Eigen's JacobiSVD.
struct Conditioning {
  double cond_j = 1;        // cond2(J), J = G M^-1/2 (1 if k = 0); cond(a) = cond_j^2
  double normal_ratio = 1;  // |P b|_M^2 / (b^T M^-1 b): sin^2 of the angle between M^-1/2 b and
                            // the row space of J (1 if k = 0)
};

// the conditioning of (G, b, masses)
inline Conditioning conditioning(const Eigen::MatrixXd& G, const Eigen::VectorXd& b,
                                 const Eigen::VectorXd& masses) {
  Conditioning out;
  const Eigen::VectorXd inv_sqrt_m = masses.cwiseSqrt().cwiseInverse();
  const Eigen::VectorXd c = b.cwiseProduct(inv_sqrt_m);
  const Eigen::Index k = G.rows();
  if (k == 0) return out;
  const Eigen::MatrixXd J = G * inv_sqrt_m.asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  out.cond_j = s(k - 1) > 0 ? s(0) / s(k - 1) : std::numeric_limits<double>::infinity();
  const Eigen::MatrixXd row_space = svd.matrixV().leftCols(k);
  const Eigen::VectorXd tangent = c - row_space * (row_space.transpose() * c);
  out.normal_ratio = tangent.squaredNorm() / c.squaredNorm();
  return out;
}

// Numeric data of model Model at (q, params) in scalar S, as Eigen (dynamic) objects.
template <typename Model, typename S>
struct ModelData {
  Eigen::MatrixX<S> G;       // k x n constraint Jacobian
  Eigen::VectorX<S> b;       // contact gradient
  Eigen::VectorX<S> masses;  // per coordinate
};

template <typename Model, typename S>
ModelData<Model, S> model_data(std::size_t contact, const S* q,
                               const typename Model::template Parameters<S>& params) {
  constexpr std::size_t n = Model::kN, k = Model::kK;
  ModelData<Model, S> d;
  std::array<S, k * n + 1> g{};
  Model::constraint_jacobian(q, params, g.data());
  d.G.resize(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(n));
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t i = 0; i < n; ++i)
      d.G(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i)) = g[a * n + i];
  std::array<S, n> tmp{};
  Model::contact_jacobian(contact, q, params, tmp.data());
  d.b = Eigen::Map<const Eigen::VectorX<S>>(tmp.data(), static_cast<Eigen::Index>(n));
  Model::masses(params, tmp.data());
  d.masses = Eigen::Map<const Eigen::VectorX<S>>(tmp.data(), static_cast<Eigen::Index>(n));
  return d;
}

// One admissible state with what the tests derive tolerances from.
template <typename Model>
struct AdmissibleState {
  std::size_t contact = 0;
  std::array<double, Model::kN> q{}, v0{};
  typename Model::template Parameters<double> params{};
  bool perturbed = false;  // parameters drawn near the defaults (else the defaults)
  ModelData<Model, double> data;
  Conditioning cond;
  double approach_ratio = 0;     // |b.v0| / (|b| |v0|)
  double manifold_residual = 0;  // max relative residual of [f; phi_c] at q
  double mass_ratio = 1;         // max m / min m
};

// Counts of the rejected draws.
struct GenerationStats {
  int attempts = 0;
  int projection_failures = 0;  // Gauss-Newton did not reach kManifoldTolerance
  int penetrating = 0;          // another contact has phi < 0
  int ill_conditioned = 0;      // cond(J) > kMaxCondJ or normal ratio < kMinNormalRatio
  int grazing = 0;              // |b.v0| < kMinApproachRatio |b| |v0|
  double max_manifold_residual = 0;
};

template <typename Model>
struct StateSet {
  std::vector<AdmissibleState<Model>> states;
  GenerationStats stats;
};

namespace detail {

// max_i |F_i| / (|grad F_i| max(|q|, length)): the relative residual of rows F with Jacobian jac
inline double relative_residual(const Eigen::VectorXd& F, const Eigen::MatrixXd& jac,
                                const Eigen::VectorXd& q, double length) {
  const double q_norm = std::max(q.norm(), length);
  double worst = 0;
  for (Eigen::Index a = 0; a < F.size(); ++a) {
    const double scale = jac.row(a).norm() * q_norm;
    worst = std::max(worst, std::abs(F(a)) / scale);
  }
  return worst;
}

// projects q onto {F = 0} by minimum-norm Gauss-Newton steps, where rows(q, F, jac) evaluates
// the rows F and their Jacobian at q; the final relative residual, or +inf if the iteration
// diverged
template <std::size_t N, typename Rows>
double gauss_newton_project(std::array<double, N>& q, double length, const Rows& rows) {
  Eigen::Map<Eigen::VectorXd> qv(q.data(), N);
  auto residual = [&](Eigen::VectorXd& F, Eigen::MatrixXd& jac) {
    rows(q, F, jac);
    return relative_residual(F, jac, qv, length);
  };
  double best = std::numeric_limits<double>::infinity();
  int stalled = 0;
  Eigen::VectorXd F;
  Eigen::MatrixXd jac;
  for (int it = 0; it < 60 && stalled < 3; ++it) {
    const double r = residual(F, jac);
    if (!std::isfinite(r)) return std::numeric_limits<double>::infinity();
    if (r < best) {
      best = r;
      stalled = 0;
    } else {
      ++stalled;
    }
    if (r <= 1e-16) break;
    const Eigen::VectorXd step = jac.completeOrthogonalDecomposition().solve(-F);
    qv += step;
    if (!(qv.norm() < 1e3 * length)) return std::numeric_limits<double>::infinity();
  }
  return residual(F, jac);
}

// [f; phi_c] and its Jacobian [G; b] at q
template <typename Model>
void contact_rows(std::size_t contact, const std::array<double, Model::kN>& q,
                  const typename Model::template Parameters<double>& params, Eigen::VectorXd& F,
                  Eigen::MatrixXd& jac) {
  constexpr std::size_t n = Model::kN, k = Model::kK;
  std::array<double, k + 1> f{};
  Model::constraint_residuals(q.data(), params, f.data());
  f[k] = Model::phi(contact, q.data(), params);
  const ModelData<Model, double> d = model_data<Model, double>(contact, q.data(), params);
  jac.resize(k + 1, n);
  jac.topRows(k) = d.G;
  jac.row(k) = d.b.transpose();
  // element-wise: a Map over a 1-element array draws a GCC -Warray-bounds false positive
  F.resize(static_cast<Eigen::Index>(k + 1));
  for (std::size_t a = 0; a <= k; ++a) F(static_cast<Eigen::Index>(a)) = f[a];
}

// projects q onto {f = 0, phi_c = 0}
template <typename Model>
double project(std::size_t contact, std::array<double, Model::kN>& q,
               const typename Model::template Parameters<double>& params) {
  return gauss_newton_project(q, Model::kLength, [&](const auto& x, auto& F, auto& jac) {
    contact_rows<Model>(contact, x, params, F, jac);
  });
}

}  // namespace detail

// Draws parameters near the defaults: each mass parameter scaled by a log-uniform factor in
// [1/mass_factor, mass_factor], every other parameter by 1 + U(-0.02, 0.02) (a zero one set to
// U(-0.02, 0.02)); the last `fixed_trailing` parameters are left alone.
template <typename Model>
void perturb_parameters(typename Model::template Parameters<double>& params,
                        const std::array<bool, Model::kP>& is_mass, Random& rng, double mass_factor,
                        std::size_t fixed_trailing = 0) {
  std::size_t j = 0;
  for_each_parameter<Model::kP>(params, [&](double& x) {
    const std::size_t index = j++;
    if (index + fixed_trailing >= Model::kP) return;
    if (is_mass[index]) {
      x *= std::exp(rng.uniform(-std::log(mass_factor), std::log(mass_factor)));
    } else if (x != 0) {
      x *= 1 + rng.uniform(-0.02, 0.02);
    } else {
      x = rng.uniform(-0.02, 0.02);
    }
  });
}

// `count` admissible states of contact `contact`, reproducible from `seed`; every odd-numbered
// state has random parameters: each mass parameter scaled by a log-uniform factor in
// [1/mass_factor, mass_factor],
// every other parameter by 1 + U(-0.02, 0.02) (a zero one set to U(-0.02, 0.02)). Stops after
// 50 * count attempts (stats tell).
template <typename Model>
StateSet<Model> admissible_states(std::size_t contact, std::size_t count, std::uint64_t seed,
                                  double mass_factor = 4) {
  constexpr std::size_t n = Model::kN;
  StateSet<Model> out;
  GenerationStats& stats = out.stats;
  Random rng(seed);
  const std::array<bool, Model::kP> is_mass = mass_parameters<Model>();
  const int max_attempts = 50 * static_cast<int>(count);
  while (out.states.size() < count && stats.attempts < max_attempts) {
    ++stats.attempts;
    AdmissibleState<Model> s;
    s.contact = contact;
    s.perturbed = out.states.size() % 2 == 1;
    if (s.perturbed) perturb_parameters<Model>(s.params, is_mass, rng, mass_factor);
    // positions
    for (std::size_t i = 0; i < n; ++i) s.q[i] = 0.7 * Model::kLength * rng.normal();
    s.manifold_residual = detail::project<Model>(contact, s.q, s.params);
    if (!(s.manifold_residual <= kManifoldTolerance)) {
      ++stats.projection_failures;
      continue;
    }
    bool penetrating = false;
    for (std::size_t c = 0; c < Model::kContacts; ++c)
      if (c != contact && Model::phi(c, s.q.data(), s.params) < 0) penetrating = true;
    if (penetrating) {
      ++stats.penetrating;
      continue;
    }
    s.data = model_data<Model, double>(contact, s.q.data(), s.params);
    if (!((s.data.masses.array() > 0).all())) {  // cannot happen: factors are positive
      ++stats.ill_conditioned;
      continue;
    }
    s.mass_ratio = s.data.masses.maxCoeff() / s.data.masses.minCoeff();
    s.cond = conditioning(s.data.G, s.data.b, s.data.masses);
    if (!(s.cond.cond_j <= kMaxCondJ) || !(s.cond.normal_ratio >= kMinNormalRatio)) {
      ++stats.ill_conditioned;
      continue;
    }
    // velocities: random in the kinetic metric, tangent to the constraint manifold
    const Eigen::VectorXd inv_sqrt_m = s.data.masses.cwiseSqrt().cwiseInverse();
    const Eigen::Index k = s.data.G.rows();
    Eigen::MatrixXd tangent_basis = Eigen::MatrixXd::Identity(n, n);
    if (k > 0) {
      const Eigen::MatrixXd J = s.data.G * inv_sqrt_m.asDiagonal();
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
      tangent_basis = svd.matrixV().rightCols(static_cast<Eigen::Index>(n) - k);
    }
    Eigen::VectorXd z(tangent_basis.cols());
    const double speed = std::exp(rng.uniform(-1, 1));
    for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = speed * rng.normal();
    Eigen::VectorXd v0 = inv_sqrt_m.cwiseProduct(tangent_basis * z);
    double gamma0 = s.data.b.dot(v0);
    s.approach_ratio = std::abs(gamma0) / (s.data.b.norm() * v0.norm());
    if (!(s.approach_ratio >= kMinApproachRatio)) {
      ++stats.grazing;
      continue;
    }
    if (gamma0 > 0) v0 = -v0;
    for (std::size_t i = 0; i < n; ++i) s.v0[i] = v0(static_cast<Eigen::Index>(i));
    stats.max_manifold_residual = std::max(stats.max_manifold_residual, s.manifold_residual);
    out.states.push_back(s);
  }
  return out;
}

}  // namespace impactgen_test
