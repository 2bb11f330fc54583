// @file mass_metric.hpp: the kinetic metric of a model at a state, T = 1/2 v^T M v, for the
// tests' norms, energies and changes of variables in both model formats.
//
// A format v1 model has M = diag(m) (MassMetric::from_masses): every operation is then the one
// the tests did on the masses before format v2 (M^-1/2 = 1 / sqrt(m) entry-wise), so the states
// and the numbers of a v1 model do not change. A format v2 model has a dense symmetric M(q)
// (MassMetric::from_matrix), factored by Cholesky M = L L^T (Eigen::LLT), and M^-1/2 is replaced by
// W = L^-T: W W^T = M^-1 and W^T M W = I, so W maps the unit metric (z, |z| = |W z|_M) onto the
// velocities, J = C W has the singular values of C M^-1/2 (C W = C M^-1/2 U with U = M^1/2 L^-T
// orthogonal) and |W^T b| = |b|_{M^-1}. cond(M) (ratio) takes the place of max m / min m.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace impactgen_test {

template <typename S>
class MassMetric {
 public:
  MassMetric() = default;

  // M = diag(masses) (format v1)
  static MassMetric from_masses(const Eigen::VectorX<S>& masses) {
    MassMetric out;
    out.diagonal_ = true;
    out.masses_ = masses;
    out.matrix_ = masses.asDiagonal();
    out.inv_sqrt_m_ = masses.cwiseSqrt().cwiseInverse();
    out.positive_ = (masses.array() > S(0)).all();
    return out;
  }

  // a dense symmetric M (format v2), factored by LLT (positive_definite() false if that fails)
  static MassMetric from_matrix(const Eigen::MatrixX<S>& M) {
    MassMetric out;
    out.diagonal_ = false;
    out.matrix_ = M;
    out.masses_ = M.diagonal();
    const Eigen::LLT<Eigen::MatrixX<S>> llt(M);
    out.positive_ = llt.info() == Eigen::Success && M.allFinite();
    out.L_ = llt.matrixL();
    return out;
  }

  // true for M = diag(m) built from the masses (format v1)
  bool diagonal() const { return diagonal_; }
  // M is positive definite (v1: every mass > 0; v2: the Cholesky factorization succeeded)
  bool positive_definite() const { return positive_; }
  // the number of coordinates
  Eigen::Index size() const { return matrix_.rows(); }
  // the masses of a v1 model (the diagonal of M for v2)
  const Eigen::VectorX<S>& masses() const { return masses_; }
  // M (n x n)
  const Eigen::MatrixX<S>& matrix() const { return matrix_; }

  // W z, W W^T = M^-1: a velocity from unit-metric coordinates (|W z|_M = |z|)
  Eigen::VectorX<S> from_unit(const Eigen::VectorX<S>& z) const {
    if (diagonal_) return inv_sqrt_m_.cwiseProduct(z);
    return L_.transpose().template triangularView<Eigen::Upper>().solve(z);
  }
  // W Z column by column
  Eigen::MatrixX<S> from_unit_columns(const Eigen::MatrixX<S>& Z) const {
    if (diagonal_) return inv_sqrt_m_.asDiagonal() * Z;
    if (Z.cols() == 0) return Z;  // Eigen's triangular solve binds a null reference on none
    return L_.transpose().template triangularView<Eigen::Upper>().solve(Z);
  }
  // W^T b: a gradient in the unit metric (|W^T b| = |b|_{M^-1}, b.(W z) = (W^T b).z)
  Eigen::VectorX<S> unit_gradient(const Eigen::VectorX<S>& b) const {
    if (diagonal_) return b.cwiseProduct(inv_sqrt_m_);
    return L_.template triangularView<Eigen::Lower>().solve(b);
  }
  // C W: rows in the unit metric (J = C M^-1/2 for v1)
  Eigen::MatrixX<S> unit_rows(const Eigen::MatrixX<S>& C) const {
    if (diagonal_) return C * inv_sqrt_m_.asDiagonal();
    if (C.rows() == 0) return C;  // no rows (Eigen's triangular solve binds a null reference)
    return L_.template triangularView<Eigen::Lower>().solve(C.transpose()).transpose();
  }
  // M^-1 b
  Eigen::VectorX<S> solve(const Eigen::VectorX<S>& b) const {
    if (diagonal_) return b.cwiseQuotient(masses_);
    return from_unit(unit_gradient(b));
  }
  // |b|_{M^-1} = sqrt(b^T M^-1 b)
  S inverse_norm(const Eigen::VectorX<S>& b) const {
    if (diagonal_) return b.cwiseQuotient(masses_.cwiseSqrt()).norm();
    return unit_gradient(b).norm();
  }
  // |w|_M = sqrt(w^T M w), the products and sums in long double
  template <typename T>
  long double norm(const Eigen::VectorX<T>& w) const {
    return std::sqrt(std::max(squared_norm(w), 0.0L));
  }
  // w^T M w (sum m w^2 for v1), the products and sums in long double
  template <typename T>
  long double squared_norm(const Eigen::VectorX<T>& w) const {
    using LD = long double;
    LD sum = 0;
    if (diagonal_) {
      for (Eigen::Index i = 0; i < w.size(); ++i)
        sum += static_cast<LD>(masses_(i)) * static_cast<LD>(w(i)) * static_cast<LD>(w(i));
    } else {
      for (Eigen::Index i = 0; i < w.size(); ++i)
        for (Eigen::Index j = 0; j < w.size(); ++j)
          sum += static_cast<LD>(matrix_(i, j)) * static_cast<LD>(w(i)) * static_cast<LD>(w(j));
    }
    return sum;
  }
  // kappa_M = |H|_F tr(H^-1) (1 for a diagonal M), H = D^-1/2 M D^-1/2, D = diag(M): the
  // factor by which the generated routines of a v2 model multiply their conditioning estimate
  // (mass_factorization.hpp), from H's eigenvalues (|H|_F^2 = sum lambda^2, tr(H^-1) = sum
  // 1 / lambda); +inf when H is not positive definite. 1 also for a v2 M whose off-diagonal
  // entries are all 0 at the state: the generator gives a structurally diagonal M the v1 code (a
  // structurally dense one has nonzero off-diagonal entries at the tests' random states)
  double condition_bound() const {
    if (diagonal_) return 1;
    const Eigen::MatrixX<S> off_diagonal =
        matrix_ - Eigen::MatrixX<S>(matrix_.diagonal().asDiagonal());
    if (off_diagonal.cwiseAbs().maxCoeff() == S(0)) return 1;
    const Eigen::VectorX<S> ev = scaled_eigenvalues();
    if (!(ev(0) > S(0))) return std::numeric_limits<double>::infinity();
    return static_cast<double>(ev.norm() * ev.cwiseInverse().sum());
  }
  // cond2(H), H = D^-1/2 M D^-1/2 with D = diag(M): the condition number that the rounding of a
  // Cholesky or LDL^T factorization of M is amplified by (Higham, ASNA 2nd ed., Thm 10.7); 1 for
  // a diagonal M
  double scaled_condition() const {
    if (diagonal_) return 1;
    const Eigen::VectorX<S> ev = scaled_eigenvalues();
    return ev(0) > S(0) ? static_cast<double>(ev(ev.size() - 1) / ev(0))
                        : std::numeric_limits<double>::infinity();
  }
  // cond2(M): max m / min m for v1, the ratio of M's extreme eigenvalues for v2 (bounds
  // |C_a W| |W^-1 v| by sqrt(ratio) |C_a| |v|)
  double ratio() const {
    if (diagonal_) return static_cast<double>(masses_.maxCoeff() / masses_.minCoeff());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixX<S>> eig(matrix_, Eigen::EigenvaluesOnly);
    const auto& ev = eig.eigenvalues();
    return ev(0) > S(0) ? static_cast<double>(ev(ev.size() - 1) / ev(0))
                        : std::numeric_limits<double>::infinity();
  }

 private:
  // the eigenvalues of H = D^-1/2 M D^-1/2, D = diag(M), ascending (a non-diagonal M only)
  Eigen::VectorX<S> scaled_eigenvalues() const {
    const Eigen::VectorX<S> inv_sqrt_d = matrix_.diagonal().cwiseSqrt().cwiseInverse();
    const Eigen::MatrixX<S> H = inv_sqrt_d.asDiagonal() * matrix_ * inv_sqrt_d.asDiagonal();
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixX<S>>(H, Eigen::EigenvaluesOnly)
        .eigenvalues();
  }
  bool diagonal_ = true;
  bool positive_ = false;
  Eigen::VectorX<S> masses_, inv_sqrt_m_;
  Eigen::MatrixX<S> matrix_, L_;
};

// the metric of M(q, t) of a TestModel (model_adapter.hpp): from the masses for v1, from
// mass_matrix for v2
template <typename Model, typename S>
MassMetric<S> mass_metric_at(const S* q, S t,
                             const typename Model::template Parameters<S>& params) {
  constexpr auto n = static_cast<Eigen::Index>(Model::kN);
  if constexpr (Model::kGeneralized) {
    Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(n, n);
    Model::mass_matrix_at(q, t, params, M.data());
    return MassMetric<S>::from_matrix(M);
  } else {
    Eigen::VectorX<S> m(n);
    Model::masses(params, m.data());
    return MassMetric<S>::from_masses(m);
  }
}

}  // namespace impactgen_test
