// @file impact_checks.cpp: the residual checks of an impact result (see impact_checks.hpp).
#include "impactgen/impact_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "check_helpers.hpp"

namespace impactgen {

using checks::ratio;
using checks::require;

template <typename Scalar>
Scalar kinetic_energy(const Eigen::VectorX<Scalar>& masses, const Eigen::VectorX<Scalar>& v) {
  require(masses.size() == v.size(), "impactgen::kinetic_energy: masses and v differ in size");
  return Scalar(0.5) * (masses.array() * v.array().square()).sum();
}

template <typename Scalar>
Scalar normal_reversal_residual(const Eigen::VectorX<Scalar>& b, const Eigen::VectorX<Scalar>& v0,
                                const Eigen::VectorX<Scalar>& v,
                                std::type_identity_t<Scalar> gamma_offset) {
  require(b.size() == v0.size() && b.size() == v.size(),
          "impactgen::normal_reversal_residual: b, v0, v differ in size");
  const Scalar num = std::abs((b.dot(v) + gamma_offset) + (b.dot(v0) + gamma_offset));
  const Scalar den = b.norm() * (v0.norm() + v.norm()) + Scalar(2) * std::abs(gamma_offset);
  return ratio(num, den);
}

template <typename Scalar>
Scalar bilateral_velocity_residual(const Eigen::MatrixX<Scalar>& G,
                                   const Eigen::VectorX<Scalar>& v0,
                                   const Eigen::VectorX<Scalar>& v) {
  require(G.cols() == v0.size() && v.size() == v0.size(),
          "impactgen::bilateral_velocity_residual: G, v0, v differ in size");
  const Eigen::VectorX<Scalar> dv = v - v0;
  const Scalar speed = std::max(v0.norm(), v.norm());
  Scalar worst = Scalar(0);
  for (Eigen::Index a = 0; a < G.rows(); ++a) {
    worst = std::max(worst, ratio(std::abs(G.row(a).dot(dv)), G.row(a).norm() * speed));
  }
  return worst;
}

template <typename Scalar>
Scalar bilateral_velocity_residual(const Eigen::MatrixX<Scalar>& G,
                                   const Eigen::VectorX<Scalar>& masses,
                                   const Eigen::VectorX<Scalar>& v0,
                                   const Eigen::VectorX<Scalar>& v) {
  require(G.cols() == v0.size() && v.size() == v0.size() && masses.size() == v0.size(),
          "impactgen::bilateral_velocity_residual: G, masses, v0, v differ in size");
  const Eigen::VectorX<Scalar> sqrt_m = masses.cwiseSqrt();
  const Eigen::VectorX<Scalar> dv = v - v0;
  const Scalar speed = std::max(sqrt_m.cwiseProduct(v0).norm(), sqrt_m.cwiseProduct(v).norm());
  Scalar worst = Scalar(0);
  for (Eigen::Index a = 0; a < G.rows(); ++a) {
    const Scalar g_norm = G.row(a).transpose().cwiseQuotient(sqrt_m).norm();  // |G_a|_{M^-1}
    worst = std::max(worst, ratio(std::abs(G.row(a).dot(dv)), g_norm * speed));
  }
  return worst;
}

template <typename Scalar>
Scalar energy_residual(const Eigen::VectorX<Scalar>& masses, const Eigen::VectorX<Scalar>& v0,
                       const Eigen::VectorX<Scalar>& v) {
  const Scalar t0 = kinetic_energy(masses, v0);
  const Scalar t = kinetic_energy(masses, v);
  return ratio(std::abs(t - t0), t0);
}

template <typename Scalar>
Scalar kkt_residual(const Eigen::MatrixX<Scalar>& G, const Eigen::VectorX<Scalar>& b,
                    const Eigen::VectorX<Scalar>& masses, const Eigen::VectorX<Scalar>& v0,
                    const Eigen::VectorX<Scalar>& v, const Eigen::VectorX<Scalar>& lambda,
                    std::type_identity_t<Scalar> mu) {
  const Eigen::Index n = b.size();
  require(G.cols() == n && masses.size() == n && v0.size() == n && v.size() == n &&
              lambda.size() == G.rows(),
          "impactgen::kkt_residual: G, b, masses, v0, v, lambda differ in size");
  const Eigen::VectorX<Scalar> sqrt_m = masses.cwiseSqrt();
  // M^-1/2 (M (v - v0) + G^T lambda + mu b) = M^1/2 (v - v0) + J^T lambda + mu c
  const Eigen::MatrixX<Scalar> J = G * sqrt_m.cwiseInverse().asDiagonal();
  const Eigen::VectorX<Scalar> c = b.cwiseQuotient(sqrt_m);
  const Eigen::VectorX<Scalar> r = sqrt_m.cwiseProduct(v - v0) + J.transpose() * lambda + mu * c;
  Scalar den =
      sqrt_m.cwiseProduct(v0).norm() + sqrt_m.cwiseProduct(v).norm() + std::abs(mu) * c.norm();
  for (Eigen::Index a = 0; a < G.rows(); ++a) den += std::abs(lambda(a)) * J.row(a).norm();
  return ratio(r.norm(), den);
}

template <typename Scalar>
Scalar minimum_property_gap(const Eigen::MatrixX<Scalar>& G, const Eigen::VectorX<Scalar>& b,
                            const Eigen::VectorX<Scalar>& masses, const Eigen::VectorX<Scalar>& v0,
                            const Eigen::VectorX<Scalar>& v, const Eigen::VectorX<Scalar>& v_star,
                            std::type_identity_t<Scalar> gamma_offset,
                            std::type_identity_t<Scalar>* competitor_violation) {
  const Eigen::Index n = b.size();
  require(
      G.cols() == n && masses.size() == n && v0.size() == n && v.size() == n && v_star.size() == n,
      "impactgen::minimum_property_gap: G, b, masses, v0, v, v_star differ in size");
  if (competitor_violation != nullptr) {
    *competitor_violation = std::max(bilateral_velocity_residual(G, masses, v0, v_star),
                                     normal_reversal_residual(b, v0, v_star, gamma_offset));
  }
  const Eigen::VectorX<Scalar> w = v_star - v;
  const Eigen::VectorX<Scalar> dv = v - v0;
  const Scalar d = Scalar(0.5) * (masses.array() * dv.array().square()).sum();
  const Scalar num = Scalar(0.5) * (masses.array() * w.array().square()).sum() +
                     (masses.array() * w.array() * dv.array()).sum();
  if (d > Scalar(0)) return num / d;
  if (num == Scalar(0)) return Scalar(0);
  return num > Scalar(0) ? std::numeric_limits<Scalar>::infinity()
                         : -std::numeric_limits<Scalar>::infinity();
}

#define IMPACTGEN_CHECKS_INSTANTIATION(T)                                                     \
  template T kinetic_energy(const Eigen::VectorX<T>&, const Eigen::VectorX<T>&);              \
  template T normal_reversal_residual(const Eigen::VectorX<T>&, const Eigen::VectorX<T>&,     \
                                      const Eigen::VectorX<T>&, T);                           \
  template T bilateral_velocity_residual(const Eigen::MatrixX<T>&, const Eigen::VectorX<T>&,  \
                                         const Eigen::VectorX<T>&);                           \
  template T bilateral_velocity_residual(const Eigen::MatrixX<T>&, const Eigen::VectorX<T>&,  \
                                         const Eigen::VectorX<T>&, const Eigen::VectorX<T>&); \
  template T energy_residual(const Eigen::VectorX<T>&, const Eigen::VectorX<T>&,              \
                             const Eigen::VectorX<T>&);                                       \
  template T kkt_residual(const Eigen::MatrixX<T>&, const Eigen::VectorX<T>&,                 \
                          const Eigen::VectorX<T>&, const Eigen::VectorX<T>&,                 \
                          const Eigen::VectorX<T>&, const Eigen::VectorX<T>&, T);             \
  template T minimum_property_gap(const Eigen::MatrixX<T>&, const Eigen::VectorX<T>&,         \
                                  const Eigen::VectorX<T>&, const Eigen::VectorX<T>&,         \
                                  const Eigen::VectorX<T>&, const Eigen::VectorX<T>&, T, T*);

IMPACTGEN_CHECKS_INSTANTIATION(float)
IMPACTGEN_CHECKS_INSTANTIATION(double)
IMPACTGEN_CHECKS_INSTANTIATION(long double)

#undef IMPACTGEN_CHECKS_INSTANTIATION

}  // namespace impactgen
