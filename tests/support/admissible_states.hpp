// @file admissible_states.hpp: random admissible impact states of a generated model
// (TestModel<M>, model_adapter.hpp), reproducible from a fixed seed, with the conditioning numbers
// the tests derive their tolerances from.
//
// A state of contact c is admissible when
//   time:        t uniform in [-L, L] for a model with moving constraints (else 0);
//   positions:   f(q, t) = 0 and phi_c(q, t) = 0 (to kManifoldTolerance relative), no other
//                contact penetrated;
//   velocities:  C v0 + c = 0 (C: every velocity-level bilateral row, the constraint gradients
//                and the velocity constraints; c: their offsets) and gamma0 = b.v0 + b0 < 0
//                (approaching; b0 = dphi_c/dt);
//   parameters:  the defaults, or (every other state) random values near them, masses > 0; the
//                restitution parameters keep their defaults.
// L = length_of<Model>() is derived from the model (see there). Positions come from a random
// start of size ~L projected onto {f = 0, phi_c = 0} by minimum-norm Gauss-Newton steps on
// [f; phi_c] with the generated Jacobians [G; b]; a contact that the projected state penetrates
// is added to the projection with a random positive gap (held open) and the state projected again.
// Velocities are random in the kinetic metric, projected in the M metric onto the affine space
// {C v + c = 0}: v0 = v_p + M^-1/2 N z, N an orthonormal basis of null(J), J = C M^-1/2,
// v_p = -M^-1/2 J^+ c (the M-smallest admissible velocity, 0 without offsets), z ~ N(0, s^2 I),
// with z negated if that makes the contact approach. For a format v2 model M = M(q) is dense and
// M^-1/2 stands for W = L^-T, M = L L^T (mass_metric.hpp: the same metric, J with the singular
// values of C M^-1/2); for v1 M = diag(m) and every number is as before format v2.
// Rejected (and counted): projections that do not converge, states penetrating another contact
// after the repairs, ill-conditioned states (cond(J) > kMaxCondJ or normal ratio <
// kMinNormalRatio), velocities left with |C_a v0 + c_a| above their construction rounding
// (velocity_tolerance), draws that do not approach either way, and grazing states
// (|gamma0| < kMinApproachRatio (|b| |v0| + |b0|)).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "mass_metric.hpp"
#include "model_adapter.hpp"

namespace impactgen_test {

inline constexpr double kMaxCondJ = 1e4;             // cond(a) = cond(J)^2 <= 1e8
inline constexpr double kMinNormalRatio = 1e-6;      // contact normal well out of span(C)
inline constexpr double kMinApproachRatio = 1e-3;    // not grazing
inline constexpr double kManifoldTolerance = 1e-14;  // relative residual of [f; phi_c]
inline constexpr int kRepairRounds = 4;  // projections again with penetrated contacts held open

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
  double cond_j = 1;        // cond2(J), J = C M^-1/2 (1 without bilateral rows); cond(a) = cond_j^2
  double normal_ratio = 1;  // |P b|_M^2 / (b^T M^-1 b): sin^2 of the angle between M^-1/2 b and
                            // the row space of J (1 without bilateral rows)
  double mass_factor = 0;   // v2: cond(D^-1/2 M D^-1/2), what the factorization of M(q) amplifies
                            // its rounding by (MassMetric::scaled_condition); 0 for v1 (exact)
};

// the conditioning of (C, b) in the metric M
inline Conditioning conditioning(const Eigen::MatrixXd& C, const Eigen::VectorXd& b,
                                 const MassMetric<double>& metric) {
  Conditioning out;
  if (!metric.diagonal()) out.mass_factor = metric.scaled_condition();
  const Eigen::VectorXd c = metric.unit_gradient(b);
  const Eigen::Index k = C.rows();
  if (k == 0) return out;
  const Eigen::MatrixXd J = metric.unit_rows(C);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  out.cond_j = s(k - 1) > 0 ? s(0) / s(k - 1) : std::numeric_limits<double>::infinity();
  const Eigen::MatrixXd row_space = svd.matrixV().leftCols(k);
  const Eigen::VectorXd tangent = c - row_space * (row_space.transpose() * c);
  out.normal_ratio = tangent.squaredNorm() / c.squaredNorm();
  return out;
}

// Numeric data of a model at (q, t, params) for one contact, in scalar S, as Eigen objects.
template <typename S>
struct ModelData {
  Eigen::MatrixX<S> C;   // R x n velocity-level bilateral rows (the constraint gradients first)
  Eigen::VectorX<S> c;   // their offsets: admissible velocities satisfy C v + c = 0
  Eigen::VectorX<S> b;   // contact gradient
  S b0 = 0;              // contact offset dphi/dt
  S e = 1;               // restitution
  MassMetric<S> metric;  // M(q, t): diag(masses) for v1
};

// the data of contact `contact` at (q, t, params)
template <typename Model, typename S>
ModelData<S> model_data(std::size_t contact, const S* q, S t,
                        const typename Model::template Parameters<S>& params) {
  constexpr std::size_t n = Model::kN, r = Model::kR;
  ModelData<S> d;
  std::array<S, r * n + 1> rows{};
  std::array<S, r + 1> offsets{};
  Model::bilateral_rows(q, t, params, rows.data());
  Model::bilateral_offsets(q, t, params, offsets.data());
  d.C.resize(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(n));
  d.c.resize(static_cast<Eigen::Index>(r));
  for (std::size_t a = 0; a < r; ++a) {
    d.c(static_cast<Eigen::Index>(a)) = offsets[a];
    for (std::size_t i = 0; i < n; ++i)
      d.C(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i)) = rows[a * n + i];
  }
  std::array<S, n> tmp{};
  Model::contact_jacobian(contact, q, t, params, tmp.data());
  d.b = Eigen::Map<const Eigen::VectorX<S>>(tmp.data(), static_cast<Eigen::Index>(n));
  d.b0 = Model::contact_offset(contact, q, t, params);
  d.e = Model::restitution(contact, params);
  d.metric = mass_metric_at<Model, S>(q, t, params);
  return d;
}

// The admissible velocities {C v + c = 0} in the kinetic metric: v = v_p + M^-1/2 N z.
struct VelocitySpace {
  Eigen::MatrixXd N;    // orthonormal basis of null(J), J = C M^-1/2 (n x (n - R))
  Eigen::VectorXd v_p;  // -M^-1/2 J^+ c: the M-smallest admissible velocity
};

// the admissible velocities of rows C, offsets c in the metric
inline VelocitySpace velocity_space(const Eigen::MatrixXd& C, const Eigen::VectorXd& c,
                                    const MassMetric<double>& metric) {
  VelocitySpace s;
  const Eigen::Index n = metric.size(), r = C.rows();
  s.N = Eigen::MatrixXd::Identity(n, n);
  s.v_p = Eigen::VectorXd::Zero(n);
  if (r > 0) {
    const Eigen::MatrixXd J = metric.unit_rows(C);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    s.N = svd.matrixV().rightCols(n - r);
    // exactly 0 when c = 0 (scleronomic rows)
    s.v_p = -metric.from_unit(svd.solve(c));
  }
  return s;
}

// The rounding left in C_a v0 + c_a by constructing v0 = v_p + M^-1/2 N z in double (the SVD
// null vectors are orthogonal to the rows of J to n u |J_a| |z|, and |J_a| |z| <= sqrt(cond(M))
// |C_a| |v0|, cond(M) = max m / min m for v1: MassMetric::ratio; the particular solution leaves n u
// (|C_a| |v_p| + |c_a|)), with a factor 4: an acceptance tolerance of the states, as
// kManifoldTolerance is for the positions.
inline double velocity_tolerance(const Eigen::MatrixXd& C, const Eigen::VectorXd& c, Eigen::Index a,
                                 const Eigen::VectorXd& v0, double mass_ratio) {
  constexpr double u = std::numeric_limits<double>::epsilon() / 2;
  const double n = static_cast<double>(v0.size());
  return 4 * n * u * (std::sqrt(mass_ratio) * C.row(a).norm() * v0.norm() + std::abs(c(a)));
}

// max_a |C_a v0 + c_a| / velocity_tolerance (0 without bilateral rows), the products in long
// double
inline double velocity_residual_ratio(const Eigen::MatrixXd& C, const Eigen::VectorXd& c,
                                      const Eigen::VectorXd& v0, double mass_ratio) {
  double worst = 0;
  for (Eigen::Index a = 0; a < C.rows(); ++a) {
    long double s = c(a);
    for (Eigen::Index i = 0; i < v0.size(); ++i)
      s += static_cast<long double>(C(a, i)) * static_cast<long double>(v0(i));
    const double tol = velocity_tolerance(C, c, a, v0, mass_ratio);
    worst = std::max(worst, static_cast<double>(std::abs(s)) / tol);
  }
  return worst;
}

// One admissible state with what the tests derive tolerances from.
template <typename Model>
struct AdmissibleState {
  std::size_t contact = 0;
  double t = 0;  // the impact instant (0 unless Model::kUsesTime)
  std::array<double, Model::kN> q{}, v0{};
  typename Model::template Parameters<double> params{};
  bool perturbed = false;  // parameters drawn near the defaults (else the defaults)
  ModelData<double> data;
  Conditioning cond;
  double gamma0 = 0;             // b.v0 + b0 (< 0)
  double approach_ratio = 0;     // |gamma0| / (|b| |v0| + |b0|)
  double manifold_residual = 0;  // max relative residual of [f; phi_c] at q
  double mass_ratio = 1;         // cond(M) (max m / min m for v1)
  double v0_m = 0;               // |v0|_M
  // The velocity scale of the error bounds: V = max(|v0|_M, |gamma0| / (|b|_{M^-1} sqrt(nr))).
  // The impact changes v by dv = (1 + e) nu R with |nu R|_M = |gamma0| / |P b|_M, so |dv|_M <=
  // 2 V; without offsets (c = 0, b0 = 0) |gamma0| = |t.w0| <= |t| |v0|_M and V = |v0|_M.
  double scale = 0;
};

// Counts of the rejected draws.
struct GenerationStats {
  int attempts = 0;
  int projection_failures = 0;  // Gauss-Newton did not reach kManifoldTolerance
  int penetrating = 0;          // another contact has phi < 0 after kRepairRounds repairs
  int repaired = 0;             // accepted states that needed a contact held open
  int ill_conditioned = 0;      // cond(J) > kMaxCondJ or normal ratio < kMinNormalRatio
  int velocity_failures = 0;    // |C_a v0 + c_a| > velocity_tolerance
  int not_approaching = 0;      // the contact approaches for neither sign of z
  int grazing = 0;              // |gamma0| < kMinApproachRatio (|b| |v0| + |b0|)
  double max_manifold_residual = 0;
};

template <typename Model>
struct StateSet {
  std::vector<AdmissibleState<Model>> states;
  GenerationStats stats;
};

// |v0|_M of a drawn state (v1: sqrt(sum m v0^2) in double, as before format v2)
inline double v0_norm(const MassMetric<double>& metric, const Eigen::VectorXd& v0) {
  if (metric.diagonal()) return std::sqrt((metric.masses().array() * v0.array().square()).sum());
  return static_cast<double>(metric.norm(v0));
}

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

// A contact held at a gap: phi_j(q, t) = gap (0: closed).
struct ContactTarget {
  std::size_t contact = 0;
  double gap = 0;
};

// [f; phi_j - gap_j for every target] and its Jacobian [G; b_j] at (q, t)
template <typename Model>
void position_rows(const std::vector<ContactTarget>& targets,
                   const std::array<double, Model::kN>& q, double t,
                   const typename Model::template Parameters<double>& params, Eigen::VectorXd& F,
                   Eigen::MatrixXd& jac) {
  constexpr std::size_t n = Model::kN, k = Model::kK;
  const auto rows = static_cast<Eigen::Index>(k + targets.size());
  std::array<double, k + 1> f{};
  std::array<double, k * n + 1> g{};
  std::array<double, n> b{};
  Model::constraint_residuals(q.data(), t, params, f.data());
  Model::constraint_jacobian(q.data(), t, params, g.data());
  F.resize(rows);
  jac.resize(rows, static_cast<Eigen::Index>(n));
  // element-wise: a Map over a 1-element array draws a GCC -Warray-bounds false positive
  for (std::size_t a = 0; a < k; ++a) {
    F(static_cast<Eigen::Index>(a)) = f[a];
    for (std::size_t i = 0; i < n; ++i)
      jac(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i)) = g[a * n + i];
  }
  for (std::size_t j = 0; j < targets.size(); ++j) {
    const auto row = static_cast<Eigen::Index>(k + j);
    F(row) = Model::phi(targets[j].contact, q.data(), t, params) - targets[j].gap;
    Model::contact_jacobian(targets[j].contact, q.data(), t, params, b.data());
    for (std::size_t i = 0; i < n; ++i) jac(row, static_cast<Eigen::Index>(i)) = b[i];
  }
}

enum class Placement { ok, projection_failure, penetrating };

// Projects q onto {f = 0, phi_j = 0 for j in `closed`}; a contact the result penetrates is then
// held open at a random gap U(0.05, 0.5) |b_j| L and q projected again, up to kRepairRounds
// times. Sets `residual` to the relative residual of [f; phi_closed] and `repaired` when a
// contact was held open.
template <typename Model>
Placement place(const std::vector<std::size_t>& closed, std::array<double, Model::kN>& q, double t,
                const typename Model::template Parameters<double>& params, double length,
                Random& rng, double& residual, bool& repaired) {
  std::vector<ContactTarget> targets;
  targets.reserve(closed.size());
  for (std::size_t c : closed) targets.push_back({c, 0.0});
  repaired = false;
  for (int round = 0; round <= kRepairRounds; ++round) {
    const double r = gauss_newton_project(q, length, [&](const auto& x, auto& F, auto& jac) {
      position_rows<Model>(targets, x, t, params, F, jac);
    });
    if (!(r <= kManifoldTolerance)) return Placement::projection_failure;
    std::vector<std::size_t> penetrated;
    for (std::size_t c = 0; c < Model::kContacts; ++c) {
      const bool targeted = std::any_of(targets.begin(), targets.end(),
                                        [&](const ContactTarget& x) { return x.contact == c; });
      if (!targeted && Model::phi(c, q.data(), t, params) < 0) penetrated.push_back(c);
    }
    if (penetrated.empty()) {
      Eigen::VectorXd F;
      Eigen::MatrixXd jac;
      const std::vector<ContactTarget> closed_only(
          targets.begin(), targets.begin() + static_cast<std::ptrdiff_t>(closed.size()));
      position_rows<Model>(closed_only, q, t, params, F, jac);
      residual =
          relative_residual(F, jac, Eigen::Map<const Eigen::VectorXd>(q.data(), Model::kN), length);
      return Placement::ok;
    }
    repaired = true;
    std::array<double, Model::kN> b{};
    for (std::size_t c : penetrated) {
      Model::contact_jacobian(c, q.data(), t, params, b.data());
      const double b_norm = Eigen::Map<const Eigen::VectorXd>(b.data(), Model::kN).norm();
      targets.push_back({c, rng.uniform(0.05, 0.5) * b_norm * length});
    }
  }
  return Placement::penetrating;
}

}  // namespace detail

// The characteristic length L of a model (where random positions are drawn, and the floor of the
// position scale in relative residuals): the distance from the origin of the configuration with
// every bilateral constraint and every contact closed (at t = 0) that minimum-norm Gauss-Newton
// steps reach from a fixed start near the origin, at least 1. It is where the model's points lie
// when they touch (the radius of a sphere, the reach of a pendulum at its wall, the spread of a
// cradle's balls); when the contacts cannot all close together the steps end at a least-squares
// point, of the same size.
template <typename Model>
double length_of() {
  static const double length = [] {
    std::array<double, Model::kN> q{};
    // not the origin itself: it can be a singular point of a constraint (x^2 + y^2 - l^2)
    Random rng(0x1e9f);
    for (double& x : q) x = 0.1 * rng.normal();
    std::vector<detail::ContactTarget> every;
    for (std::size_t c = 0; c < Model::kContacts; ++c) every.push_back({c, 0.0});
    const typename Model::template Parameters<double> defaults{};
    const double r = detail::gauss_newton_project(q, 1.0, [&](const auto& x, auto& F, auto& jac) {
      detail::position_rows<Model>(every, x, 0.0, defaults, F, jac);
    });
    const double norm = Eigen::Map<const Eigen::VectorXd>(q.data(), Model::kN).norm();
    return std::isfinite(r) && std::isfinite(norm) ? std::max(1.0, norm) : 1.0;
  }();
  return length;
}

// Draws parameters near the defaults: each mass parameter scaled by a log-uniform factor in
// [1/mass_factor, mass_factor], every other parameter by 1 + U(-0.02, 0.02) (a zero one set to
// U(-0.02, 0.02)); the parameters marked `fixed` are left alone.
template <typename Model>
void perturb_parameters(typename Model::template Parameters<double>& params,
                        const std::array<bool, Model::kP>& is_mass,
                        const std::array<bool, Model::kP>& fixed, Random& rng, double mass_factor) {
  std::size_t j = 0;
  for_each_parameter<Model::kP>(params, [&](double& x) {
    const std::size_t index = j++;
    if (fixed[index]) return;
    if (is_mass[index]) {
      x *= std::exp(rng.uniform(-std::log(mass_factor), std::log(mass_factor)));
    } else if (x != 0) {
      x *= 1 + rng.uniform(-0.02, 0.02);
    } else {
      x = rng.uniform(-0.02, 0.02);
    }
  });
}

// the impact instant of a draw: uniform in [-L, L] for a model with moving constraints (the
// drawn speeds are O(1), so L is the time they need to cross the model), else 0
template <typename Model>
double draw_time(Random& rng) {
  return Model::kUsesTime ? rng.uniform(-1, 1) * length_of<Model>() : 0.0;
}

// `count` admissible states of contact `contact`, reproducible from `seed`; every odd-numbered
// state has random parameters (perturb_parameters). Stops after 50 * count attempts (stats tell).
template <typename Model>
StateSet<Model> admissible_states(std::size_t contact, std::size_t count, std::uint64_t seed,
                                  double mass_factor = 4) {
  constexpr std::size_t n = Model::kN;
  StateSet<Model> out;
  GenerationStats& stats = out.stats;
  Random rng(seed);
  const std::array<bool, Model::kP> is_mass = mass_parameters<Model>();
  const std::array<bool, Model::kP> fixed = restitution_parameters<Model>();
  const double length = length_of<Model>();
  const int max_attempts = 50 * static_cast<int>(count);
  while (out.states.size() < count && stats.attempts < max_attempts) {
    ++stats.attempts;
    AdmissibleState<Model> s;
    s.contact = contact;
    s.perturbed = out.states.size() % 2 == 1;
    if (s.perturbed) perturb_parameters<Model>(s.params, is_mass, fixed, rng, mass_factor);
    s.t = draw_time<Model>(rng);
    // positions
    for (std::size_t i = 0; i < n; ++i) s.q[i] = 0.7 * length * rng.normal();
    bool repaired = false;
    const detail::Placement placed = detail::place<Model>({contact}, s.q, s.t, s.params, length,
                                                          rng, s.manifold_residual, repaired);
    if (placed == detail::Placement::projection_failure) {
      ++stats.projection_failures;
      continue;
    }
    if (placed == detail::Placement::penetrating) {
      ++stats.penetrating;
      continue;
    }
    s.data = model_data<Model, double>(contact, s.q.data(), s.t, s.params);
    // v1: cannot happen (factors are positive); v2: M(q) singular at this configuration
    if (!s.data.metric.positive_definite()) {
      ++stats.ill_conditioned;
      continue;
    }
    s.mass_ratio = s.data.metric.ratio();
    s.cond = conditioning(s.data.C, s.data.b, s.data.metric);
    if (!(s.cond.cond_j <= kMaxCondJ) || !(s.cond.normal_ratio >= kMinNormalRatio)) {
      ++stats.ill_conditioned;
      continue;
    }
    // velocities: random in the kinetic metric, admissible (C v0 + c = 0)
    const VelocitySpace space = velocity_space(s.data.C, s.data.c, s.data.metric);
    Eigen::VectorXd z(space.N.cols());
    const double speed = std::exp(rng.uniform(-1, 1));
    for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = speed * rng.normal();
    const Eigen::VectorXd free = s.data.metric.from_unit(space.N * z);
    const double gamma_p = s.data.b.dot(space.v_p) + s.data.b0;
    Eigen::VectorXd v0 = space.v_p + free;
    if (!(gamma_p + s.data.b.dot(free) < 0)) v0 = space.v_p - free;
    s.gamma0 = s.data.b.dot(v0) + s.data.b0;
    if (!(s.gamma0 < 0)) {
      ++stats.not_approaching;
      continue;
    }
    s.approach_ratio = std::abs(s.gamma0) / (s.data.b.norm() * v0.norm() + std::abs(s.data.b0));
    if (!(s.approach_ratio >= kMinApproachRatio)) {
      ++stats.grazing;
      continue;
    }
    if (!(velocity_residual_ratio(s.data.C, s.data.c, v0, s.mass_ratio) <= 1)) {
      ++stats.velocity_failures;
      continue;
    }
    for (std::size_t i = 0; i < n; ++i) s.v0[i] = v0(static_cast<Eigen::Index>(i));
    s.v0_m = v0_norm(s.data.metric, v0);
    const double b_m = s.data.metric.inverse_norm(s.data.b);
    s.scale = std::max(s.v0_m, std::abs(s.gamma0) / (b_m * std::sqrt(s.cond.normal_ratio)));
    stats.repaired += repaired;
    stats.max_manifold_residual = std::max(stats.max_manifold_residual, s.manifold_residual);
    out.states.push_back(s);
  }
  return out;
}

}  // namespace impactgen_test
