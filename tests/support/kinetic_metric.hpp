// @file kinetic_metric.hpp: the error bounds of the format v2 tests (test_v2_equivalence.cpp,
// test_v2_closed_forms.cpp) and the Eigen helpers they measure with: velocities compared in the
// kinetic metric |v|_M = sqrt(v^T M v) relative to V = |v0|_M (docs/theory.md;
// tests/models/test_model_properties.cpp derives the one-contact bounds).
//
// A one-contact routine's result is within kC n kappa u of the exact impact (u = epsilon / 2, n
// its coordinates), kappa = (cond(J) + 1) / sqrt(nr) for the orthogonal strategies and
// (cond(J)^2 + 1) / sqrt(nr) for the cofactor form, J = C L^-T with M = L L^T, nr the normal
// ratio, both from an SVD at the state (cond(J) = 1 and nr = 1 without bilateral rows). A v2
// routine also factors M(q): a backward-stable factorisation (|dM| <= c n u |M|) moves M^-1 b by
// at most c n u cond(M) in the M metric, so its kappa gains cond(M). Mapping a v2 velocity to
// Cartesian velocities (each entry a sum of at most n products of rounded sines and cosines)
// adds (n + 3) u. A comparison of two methods uses the sum of their bounds. Impact sets are held
// to the bound of docs/theory.md, "Error bounds of the impact-set tests", with no bilateral rows
// (delta = 2 (n + 3) u, T = E = B L^-T; the mass ratio there is cond(M) here), for both phases.
// A quantity linear in the velocities, h . v, is then within |h|_{M^-1} times the velocity
// bound, plus the rounding of its own sum ((n + 3) u sum |h_i v_i|). kC = 16, as in the property
// tests.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string_view>

namespace impactgen_test::kinetic {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

inline constexpr double kC = 16;  // see the file comment
inline constexpr double kU = std::numeric_limits<double>::epsilon() / 2;

// an Eigen copy of a generated routine's velocity array
template <std::size_t N>
Vec to_vec(const std::array<double, N>& a) {
  return Eigen::Map<const Vec>(a.data(), static_cast<Eigen::Index>(N));
}

// M(q) of a v2 model from its generated mass_matrix routine (row-major n x n)
template <std::size_t N, typename Params, typename Fn>
Mat mass_matrix_at(Fn mass_matrix, const std::array<double, N>& q, const Params& params) {
  std::array<double, N * N> m{};
  mass_matrix(q.data(), params, m.data());
  return Eigen::Map<const RowMajor>(m.data(), N, N);
}

// the diagonal M of a v1 model from its generated masses routine
template <std::size_t N, typename Params, typename Fn>
Mat diagonal_mass_matrix(Fn masses, const Params& params) {
  std::array<double, N> m{};
  masses(params, m.data());
  return to_vec(m).asDiagonal();
}

// |v|_M
inline double m_norm(const Mat& mass, const Vec& v) { return std::sqrt(v.dot(mass * v)); }

// cond_2(M) of a symmetric positive definite M
inline double condition_of(const Mat& mass) {
  const Eigen::SelfAdjointEigenSolver<Mat> eig(mass);
  return eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
}

// rows C M^-1/2 (as C L^-T, M = L L^T): the rows in the kinetic metric
inline Mat kinetic_rows(const Mat& mass, const Mat& rows) {
  if (rows.rows() == 0) return rows;  // Eigen's triangular solve binds a null reference on none
  const Eigen::LLT<Mat> llt(mass);
  return llt.matrixL().solve(rows.transpose()).transpose();
}

// the strategy's kappa at a state (file comment): C the bilateral rows, b the contact gradient
inline double kappa_of(std::string_view strategy, const Mat& mass, const Mat& rows, const Vec& b) {
  const Vec c = kinetic_rows(mass, b.transpose()).transpose();
  if (rows.rows() == 0) return 2;  // cond(J) = 1, nr = 1
  const Mat j = kinetic_rows(mass, rows);
  const Eigen::JacobiSVD<Mat> svd(j, Eigen::ComputeThinV);
  const double cond_j = svd.singularValues()(0) / svd.singularValues().tail(1)(0);
  const Mat& basis = svd.matrixV();  // orthonormal basis of the row space of J
  const double nr = (c - basis * (basis.transpose() * c)).squaredNorm() / c.squaredNorm();
  const double conditioning = strategy == "cofactor" ? cond_j * cond_j : cond_j;
  return (conditioning + 1) / std::sqrt(nr);
}

// kC n kappa u: a one-contact routine's bound relative to V
inline double one_contact_bound(std::size_t n, double kappa) {
  return kC * static_cast<double>(n) * kappa * kU;
}

// the bound of a v2 routine: its strategy's kappa plus the factorisation of M (file comment)
inline double v2_bound(std::string_view strategy, const Mat& mass, const Mat& rows, const Vec& b) {
  const auto n = static_cast<std::size_t>(mass.rows());
  return one_contact_bound(n, kappa_of(strategy, mass, rows, b) + condition_of(mass));
}

// the mapping of a v2 velocity to Cartesian velocities, (n + 3) u (file comment)
inline double mapping_bound(std::size_t n) { return kC * static_cast<double>(n + 3) * kU; }

// docs/theory.md's impact-set bound without bilateral rows, both phases, plus M's factorisation
inline double set_bound(const Mat& mass, const Mat& normals) {
  const auto n = static_cast<double>(mass.rows());
  const auto p = static_cast<double>(normals.rows());
  const Eigen::JacobiSVD<Mat> svd(kinetic_rows(mass, normals));
  const double rho = svd.singularValues()(0) / svd.singularValues().tail(1)(0);  // = cond(T)
  const double delta = 2 * (n + 3) * kU;
  const double cond_m = condition_of(mass);
  const double phase = 3 * std::sqrt(p) * delta * rho * rho + n * kU * std::sqrt(cond_m) * rho +
                       3 * p * std::pow(2.0, p - 1) * rho * rho * kU +
                       (p + 1) * (1 + std::sqrt(p) * rho) * kU;
  return 2 * phase + kC * n * cond_m * kU;
}

// |h|_{M^-1}: how much an M-metric velocity error moves h . v
inline double dual_norm(const Mat& mass, const Vec& h) {
  return std::sqrt(h.dot(mass.ldlt().solve(h)));
}

// the rounding of h . v itself
inline double dot_rounding(const Vec& h, const Vec& v) {
  return static_cast<double>(h.size() + 3) * kU * h.cwiseProduct(v).cwiseAbs().sum();
}

}  // namespace impactgen_test::kinetic
