// @file unit_metric.hpp: eval's generic double path for a full mass matrix M (format v2). The
// generic routines take M = diag(masses); with M = L L^T (Eigen LLT) the coordinates w = L^T v
// have the unit metric, T = 1/2 |w|^2, rows R acting on v become R L^-T acting on w, and the
// impulses are unchanged (M dv = C^T lambda + mu b  <=>  dw = (C L^-T)^T lambda + mu L^-1 b).
#pragma once

#include <Eigen/Dense>

namespace impactgen {

// The change of coordinates w = L^T v of a positive definite M = L L^T.
class UnitMetric {
 public:
  // factors M (symmetric); positive_definite() is false when the Cholesky factorization fails
  explicit UnitMetric(const Eigen::MatrixXd& M);
  // whether M could be factored
  bool positive_definite() const { return ok_; }
  // rows R (r x n) acting on v -> the rows acting on w: R L^-T
  Eigen::MatrixXd rows(const Eigen::MatrixXd& R) const;
  // a gradient b acting on v -> L^-1 b acting on w
  Eigen::VectorXd gradient(const Eigen::VectorXd& b) const;
  // v -> w = L^T v
  Eigen::VectorXd to_unit(const Eigen::VectorXd& v) const;
  // w -> v = L^-T w
  Eigen::VectorXd from_unit(const Eigen::VectorXd& w) const;
  // the masses of the unit metric: n ones
  Eigen::VectorXd masses() const;

 private:
  Eigen::LLT<Eigen::MatrixXd> llt_;
  bool ok_ = false;
};

}  // namespace impactgen
