// @file mass_matrix_checks.cpp: the residual checks of an impact result in the metric of a dense
// mass matrix M (see impact_checks.hpp).
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "check_helpers.hpp"
#include "impactgen/impact_checks.hpp"

namespace impactgen {

using checks::ratio;
using checks::require;

namespace {

// returns the Cholesky factor L of M = L L^T; throws unless M is positive definite
template <typename Scalar>
Eigen::MatrixX<Scalar> cholesky_factor(const Eigen::MatrixX<Scalar>& M, const char* what) {
  const Eigen::LLT<Eigen::MatrixX<Scalar>> llt(M);
  require(llt.info() == Eigen::Success, what);
  return llt.matrixL();
}

// returns |w|_M = |L^T w|
template <typename Scalar>
Scalar m_norm(const Eigen::MatrixX<Scalar>& L, const Eigen::VectorX<Scalar>& w) {
  return (L.transpose().template triangularView<Eigen::Upper>() * w).norm();
}

// returns the M^-1 norms |L^-1 G_a^T| of the rows of G
template <typename Scalar>
Eigen::VectorX<Scalar> row_inverse_norms(const Eigen::MatrixX<Scalar>& L,
                                         const Eigen::MatrixX<Scalar>& G) {
  if (G.rows() == 0) return Eigen::VectorX<Scalar>(0);
  const Eigen::MatrixX<Scalar> jt = L.template triangularView<Eigen::Lower>().solve(G.transpose());
  return jt.colwise().norm().transpose();
}

}  // namespace

template <typename Scalar>
Scalar kinetic_energy(const Eigen::MatrixX<Scalar>& M, const Eigen::VectorX<Scalar>& v) {
  require(M.rows() == v.size() && M.cols() == v.size(),
          "impactgen::kinetic_energy: M is not n x n, n = v.size()");
  return Scalar(0.5) * v.dot(M * v);
}

template <typename Scalar>
Scalar energy_residual(const Eigen::MatrixX<Scalar>& M, const Eigen::VectorX<Scalar>& v0,
                       const Eigen::VectorX<Scalar>& v) {
  const Scalar t0 = kinetic_energy(M, v0);
  const Scalar t = kinetic_energy(M, v);
  return ratio(std::abs(t - t0), t0);
}

template <typename Scalar>
Scalar bilateral_velocity_residual(const Eigen::MatrixX<Scalar>& G, const Eigen::MatrixX<Scalar>& M,
                                   const Eigen::VectorX<Scalar>& v0,
                                   const Eigen::VectorX<Scalar>& v) {
  const Eigen::Index n = v0.size();
  require(G.cols() == n && v.size() == n && M.rows() == n && M.cols() == n,
          "impactgen::bilateral_velocity_residual: G, M, v0, v differ in size");
  const Eigen::MatrixX<Scalar> L =
      cholesky_factor(M, "impactgen::bilateral_velocity_residual: M is not positive definite");
  const Eigen::VectorX<Scalar> g_norms = row_inverse_norms(L, G);
  const Eigen::VectorX<Scalar> dv = v - v0;
  const Scalar speed = std::max(m_norm(L, v0), m_norm(L, v));
  Scalar worst = Scalar(0);
  for (Eigen::Index a = 0; a < G.rows(); ++a) {
    worst = std::max(worst, ratio(std::abs(G.row(a).dot(dv)), g_norms(a) * speed));
  }
  return worst;
}

template <typename Scalar>
Scalar kkt_residual(const Eigen::MatrixX<Scalar>& G, const Eigen::VectorX<Scalar>& b,
                    const Eigen::MatrixX<Scalar>& M, const Eigen::VectorX<Scalar>& v0,
                    const Eigen::VectorX<Scalar>& v, const Eigen::VectorX<Scalar>& lambda,
                    std::type_identity_t<Scalar> mu) {
  const Eigen::Index n = b.size();
  require(G.cols() == n && M.rows() == n && M.cols() == n && v0.size() == n && v.size() == n &&
              lambda.size() == G.rows(),
          "impactgen::kkt_residual: G, b, M, v0, v, lambda differ in size");
  const Eigen::MatrixX<Scalar> L =
      cholesky_factor(M, "impactgen::kkt_residual: M is not positive definite");
  const auto lower = L.template triangularView<Eigen::Lower>();
  // L^-1 (M (v - v0) + G^T lambda + mu b) = L^T (v - v0) + L^-1 (G^T lambda + mu b)
  const Eigen::VectorX<Scalar> impulse = G.transpose() * lambda + mu * b;
  const Eigen::VectorX<Scalar> r =
      L.transpose().template triangularView<Eigen::Upper>() * (v - v0) + lower.solve(impulse);
  const Eigen::VectorX<Scalar> g_norms = row_inverse_norms(L, G);
  Scalar den = m_norm(L, v0) + m_norm(L, v) + std::abs(mu) * lower.solve(b).norm();
  for (Eigen::Index a = 0; a < G.rows(); ++a) den += std::abs(lambda(a)) * g_norms(a);
  return ratio(r.norm(), den);
}

template <typename Scalar>
Scalar minimum_property_gap(const Eigen::MatrixX<Scalar>& G, const Eigen::VectorX<Scalar>& b,
                            const Eigen::MatrixX<Scalar>& M, const Eigen::VectorX<Scalar>& v0,
                            const Eigen::VectorX<Scalar>& v, const Eigen::VectorX<Scalar>& v_star,
                            std::type_identity_t<Scalar> gamma_offset,
                            std::type_identity_t<Scalar>* competitor_violation) {
  const Eigen::Index n = b.size();
  require(G.cols() == n && M.rows() == n && M.cols() == n && v0.size() == n && v.size() == n &&
              v_star.size() == n,
          "impactgen::minimum_property_gap: G, b, M, v0, v, v_star differ in size");
  if (competitor_violation != nullptr) {
    *competitor_violation = std::max(bilateral_velocity_residual(G, M, v0, v_star),
                                     normal_reversal_residual(b, v0, v_star, gamma_offset));
  }
  const Eigen::VectorX<Scalar> w = v_star - v;
  const Eigen::VectorX<Scalar> dv = v - v0;
  const Eigen::VectorX<Scalar> m_dv = M * dv;
  const Scalar d = Scalar(0.5) * dv.dot(m_dv);
  const Scalar num = Scalar(0.5) * w.dot(M * w) + w.dot(m_dv);
  if (d > Scalar(0)) return num / d;
  if (num == Scalar(0)) return Scalar(0);
  return num > Scalar(0) ? std::numeric_limits<Scalar>::infinity()
                         : -std::numeric_limits<Scalar>::infinity();
}

#define IMPACTGEN_MASS_MATRIX_CHECKS_INSTANTIATION(T)                                         \
  template T kinetic_energy(const Eigen::MatrixX<T>&, const Eigen::VectorX<T>&);              \
  template T energy_residual(const Eigen::MatrixX<T>&, const Eigen::VectorX<T>&,              \
                             const Eigen::VectorX<T>&);                                       \
  template T bilateral_velocity_residual(const Eigen::MatrixX<T>&, const Eigen::MatrixX<T>&,  \
                                         const Eigen::VectorX<T>&, const Eigen::VectorX<T>&); \
  template T kkt_residual(const Eigen::MatrixX<T>&, const Eigen::VectorX<T>&,                 \
                          const Eigen::MatrixX<T>&, const Eigen::VectorX<T>&,                 \
                          const Eigen::VectorX<T>&, const Eigen::VectorX<T>&, T);             \
  template T minimum_property_gap(const Eigen::MatrixX<T>&, const Eigen::VectorX<T>&,         \
                                  const Eigen::MatrixX<T>&, const Eigen::VectorX<T>&,         \
                                  const Eigen::VectorX<T>&, const Eigen::VectorX<T>&, T, T*);

IMPACTGEN_MASS_MATRIX_CHECKS_INSTANTIATION(float)
IMPACTGEN_MASS_MATRIX_CHECKS_INSTANTIATION(double)
IMPACTGEN_MASS_MATRIX_CHECKS_INSTANTIATION(long double)

#undef IMPACTGEN_MASS_MATRIX_CHECKS_INSTANTIATION

}  // namespace impactgen
