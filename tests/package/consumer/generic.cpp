// An outside program linking impactgen::runtime: the generic Eigen path agrees with the
// generated routine on one double-pendulum impact (within n cond(J) u of each other), through the
// masses overload and the mass-matrix overload (format v2's path, here with M = diag(masses)).
// A format v2 model (mass_matrix(q, params, M) in place of masses) takes the second path only.
#include <cmath>
#include <cstdio>
#include <limits>

#include "double_pendulum_wall.hpp"
#include "impactgen/generic_impact.hpp"
#include "impactgen/mass_matrix_impact.hpp"

int main() {
  using Model = double_pendulum_wall::Model;
  constexpr int n = static_cast<int>(Model::kNumCoordinates);
  constexpr int k = static_cast<int>(Model::kNumConstraints);
  const Model::Parameters<double> params;
  const double q[n] = {0.6, -0.8, 2.2, -2.0};
  const double v0[n] = {0.8, 0.6, 2.0, 2.2};
  Model::ImpactResult<double> out;
  if (Model::impact(Model::Contact::wall, q, v0, params, &out) != impactgen::ImpactStatus::ok)
    return 1;
  double G[k * n], b[n], m[n];
  Model::constraint_jacobian(q, params, G);
  Model::contact_jacobian(Model::Contact::wall, q, params, b);
  Model::masses(params, m);
  Eigen::MatrixXd C(k, n);
  for (int a = 0; a < k; ++a)
    for (int i = 0; i < n; ++i) C(a, i) = G[a * n + i];
  const Eigen::VectorXd bv = Eigen::Map<const Eigen::VectorXd>(b, n);
  const Eigen::VectorXd mv = Eigen::Map<const Eigen::VectorXd>(m, n);
  const Eigen::VectorXd v0v = Eigen::Map<const Eigen::VectorXd>(v0, n);
  const auto generic = impactgen::generic_impact<double>(C, bv, mv, v0v, 0.0);
  const Eigen::MatrixXd M = mv.asDiagonal();
  const auto with_matrix = impactgen::generic_impact<double>(C, bv, M, v0v, 0.0);
  double worst = 0, scale = 0;
  for (int i = 0; i < n; ++i) {
    worst = std::fmax(worst, std::fabs(generic.velocities_after(i) - out.velocities_after[i]));
    worst = std::fmax(worst, std::fabs(with_matrix.velocities_after(i) - out.velocities_after[i]));
    scale = std::fmax(scale, std::fabs(v0[i]));
  }
  const double bound = 10 * n * (generic.cond_j + out.conditioning()) *
                       std::numeric_limits<double>::epsilon() * scale;
  std::printf("generic: status %s, |generic - generated| = %.3g (bound %.3g)\n",
              impactgen::to_string(generic.status), worst, bound);
  return generic.status == impactgen::ImpactStatus::ok &&
                 with_matrix.status == impactgen::ImpactStatus::ok && worst <= bound
             ? 0
             : 1;
}
