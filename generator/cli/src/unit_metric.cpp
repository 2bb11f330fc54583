// @file unit_metric.cpp: the change of coordinates w = L^T v of M = L L^T (see the header).
#include "impactgen/cli/unit_metric.hpp"

namespace impactgen {

UnitMetric::UnitMetric(const Eigen::MatrixXd& M) : llt_(M) {
  ok_ = M.allFinite() && llt_.info() == Eigen::Success;
}

Eigen::MatrixXd UnitMetric::rows(const Eigen::MatrixXd& R) const {
  return llt_.matrixL().solve(R.transpose()).transpose();
}

Eigen::VectorXd UnitMetric::gradient(const Eigen::VectorXd& b) const {
  return llt_.matrixL().solve(b);
}

Eigen::VectorXd UnitMetric::to_unit(const Eigen::VectorXd& v) const { return llt_.matrixU() * v; }

Eigen::VectorXd UnitMetric::from_unit(const Eigen::VectorXd& w) const {
  return llt_.matrixU().solve(w);
}

Eigen::VectorXd UnitMetric::masses() const { return Eigen::VectorXd::Ones(llt_.rows()); }

}  // namespace impactgen
