// @file mass_matrix_multi_contact.cpp: the two-phase multi-contact impact with a dense mass
// matrix M, by the change of variables w = L^T v (M = L L^T) around multi_contact_impact
// (mass_matrix_impact.hpp).
#include <stdexcept>
#include <utility>

#include "impactgen/mass_matrix_impact.hpp"

namespace impactgen::detail {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// returns 1/2 v^T M v
double kinetic_energy(const MatrixXd& M, const VectorXd& v) { return 0.5 * v.dot(M * v); }

// returns a result that is not an impact (as multi_contact_impact's): velocities v0, zero
// impulses, energies T0, gamma_before = gamma_after = B v0 + b0
MultiContactImpact unchanged(MultiContactImpact out, const MatrixXd& M, const VectorXd& v0,
                             const VectorXd& gamma0) {
  out.velocities_after = out.u = out.w = v0;
  out.lambda_phase1.setZero(gamma0.size());
  out.lambda_phase2.setZero(gamma0.size());
  out.lambda_total.setZero(gamma0.size());
  out.kappa.setZero();
  out.gamma_before = out.gamma_after = gamma0;
  const double t0 = kinetic_energy(M, v0);
  out.energy_before = out.energy_phase1 = out.energy_release = out.energy_after = t0;
  return out;
}

// returns a degenerate result of the given detail, without an impact
MultiContactImpact degenerate(MultiContactDetail detail, std::string message, const MatrixXd& M,
                              const VectorXd& v0, const VectorXd& gamma0, Index r) {
  MultiContactImpact out;
  out.status = ImpactStatus::degenerate;
  out.detail = detail;
  out.message = std::move(message);
  out.kappa = VectorXd::Zero(r);
  out.carried_impulse.assign(static_cast<std::size_t>(gamma0.size()), false);
  out.in_bilateral_span.assign(static_cast<std::size_t>(gamma0.size()), false);
  return unchanged(std::move(out), M, v0, gamma0);
}

// returns rows R L^-T of R (r x n), L lower triangular
MatrixXd rows_times_inverse_lt(const MatrixXd& L, const MatrixXd& R) {
  if (R.rows() == 0) return R;
  return L.triangularView<Eigen::Lower>().solve(R.transpose()).transpose();
}

// throws std::invalid_argument unless the shapes agree (multi_contact_impact's rule, M n x n)
void check_shapes(const MatrixXd& C, const VectorXd& c, const MatrixXd& B, const VectorXd& b0,
                  const MatrixXd& M, const VectorXd& v0, const VectorXd& restitution) {
  const Index n = v0.size(), r = c.size(), p = b0.size();
  if (C.rows() != r || C.cols() != n || B.rows() != p || B.cols() != n || M.rows() != n ||
      M.cols() != n || restitution.size() != p) {
    throw std::invalid_argument(
        "impactgen::multi_contact_impact: C must be c.size() x n, B b0.size() x n, M n x n "
        "and restitution b0.size() entries (n = v0.size())");
  }
}

}  // namespace

// returns the multi-contact impact with a dense M (see mass_matrix_impact.hpp)
MultiContactImpact multi_contact_impact_mass_matrix(const MatrixXd& C_in, const VectorXd& c,
                                                    const MatrixXd& B_in, const VectorXd& b0,
                                                    const MatrixXd& M, const VectorXd& v0,
                                                    const VectorXd& restitution) {
  const Index n = v0.size(), r = c.size(), p = b0.size();
  // An empty C or B may be given as 0 x 0 (as multi_contact_impact accepts).
  const MatrixXd C = (C_in.rows() == 0 && r == 0) ? MatrixXd(0, n) : C_in;
  const MatrixXd B = (B_in.rows() == 0 && p == 0) ? MatrixXd(0, n) : B_in;
  check_shapes(C, c, B, b0, M, v0, restitution);
  if (!(C.allFinite() && c.allFinite() && B.allFinite() && b0.allFinite() && M.allFinite() &&
        v0.allFinite() && restitution.allFinite())) {
    MultiContactImpact out = degenerate(MultiContactDetail::none, "", M, v0, B * v0 + b0, r);
    out.status = ImpactStatus::non_finite_input;
    return out;
  }
  if ((restitution.array() < 0).any() || (restitution.array() > 1).any()) {
    throw std::invalid_argument("impactgen::multi_contact_impact: restitution must lie in [0, 1]");
  }
  const VectorXd gamma0 = B * v0 + b0;
  const VectorXd ones = VectorXd::Ones(n);
  MatrixXd L;
  if (!factor_mass_matrix<double, Eigen::Dynamic>(M, L)) {
    return degenerate(MultiContactDetail::non_positive_mass,
                      "the mass matrix is not positive definite at working precision", M, v0,
                      gamma0, r);
  }
  const VectorXd w0 = L.transpose().triangularView<Eigen::Upper>() * v0;
  MultiContactImpact out = multi_contact_impact(rows_times_inverse_lt(L, C), c,
                                                rows_times_inverse_lt(L, B), b0, ones, w0,
                                                restitution);
  if (out.status == ImpactStatus::non_finite_input) {
    return degenerate(MultiContactDetail::non_finite_result,
                      "an intermediate overflowed in the change of variables w = L^T v", M, v0,
                      gamma0, r);
  }
  if (out.status != ImpactStatus::ok) return unchanged(std::move(out), M, v0, gamma0);
  const auto lt = L.transpose().triangularView<Eigen::Upper>();
  out.velocities_after = lt.solve(out.velocities_after);
  out.u = lt.solve(out.u);
  out.w = lt.solve(out.w);
  out.gamma_before = gamma0;
  out.gamma_after = B * out.velocities_after + b0;
  out.energy_before = kinetic_energy(M, v0);
  out.energy_phase1 = kinetic_energy(M, out.u);
  out.energy_release = kinetic_energy(M, out.w);
  out.energy_after = kinetic_energy(M, out.velocities_after);
  if (!(out.velocities_after.allFinite() && out.u.allFinite() && out.w.allFinite() &&
        out.gamma_after.allFinite())) {
    return degenerate(MultiContactDetail::non_finite_result,
                      "an intermediate overflowed in the change of variables w = L^T v", M, v0,
                      gamma0, r);
  }
  return out;
}

}  // namespace impactgen::detail
