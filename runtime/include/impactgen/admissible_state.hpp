// @file admissible_state.hpp: puts a state on the constraint manifold (positions by
// Gauss-Newton on f = 0 and the closed contact phi = 0) and velocities into its tangent space.
// Used by the demo and the tests to build admissible impact states; also handy against drift.
#pragma once

#include <Eigen/Dense>
#include <functional>

namespace impactgen {

// residuals r(q) of the equations to satisfy and their Jacobian (rows = equations)
struct ManifoldEquations {
  std::function<Eigen::VectorXd(const Eigen::VectorXd& q)> residuals;
  std::function<Eigen::MatrixXd(const Eigen::VectorXd& q)> jacobian;
};

// minimum-norm Newton steps q <- q - J^+ r(q) until |r| <= tolerance * (1 + |q|); returns true
// when it converged within max_iterations (q is updated either way)
inline bool project_positions(const ManifoldEquations& eq, Eigen::VectorXd& q,
                              double tolerance = 1e-15, int max_iterations = 50) {
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::VectorXd r = eq.residuals(q);
    if (r.norm() <= tolerance * (1 + q.norm())) return true;
    const Eigen::MatrixXd J = eq.jacobian(q);
    // J^+ r through a complete orthogonal decomposition: robust when rows are nearly dependent
    q -= J.completeOrthogonalDecomposition().solve(r);
  }
  return eq.residuals(q).norm() <= tolerance * (1 + q.norm());
}

// M-orthogonal projection of v onto {G v = 0}: v - M^-1 G^T (G M^-1 G^T)^-1 G v, via QR of
// J^T = M^-1/2 G^T (backward stable)
inline Eigen::VectorXd project_velocities(const Eigen::MatrixXd& G, const Eigen::VectorXd& masses,
                                          const Eigen::VectorXd& v) {
  if (G.rows() == 0) return v;
  const Eigen::VectorXd root = masses.cwiseSqrt();
  const Eigen::MatrixXd Jt = (G * root.cwiseInverse().asDiagonal()).transpose();
  const Eigen::VectorXd w = root.cwiseProduct(v);  // M^1/2 v
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Jt);
  const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(Jt.rows(), Jt.cols());
  Eigen::VectorXd tangent = w - Q * (Q.transpose() * w);
  tangent -= Q * (Q.transpose() * tangent);  // a second pass keeps it orthogonal
  return tangent.cwiseQuotient(root);
}

}  // namespace impactgen
