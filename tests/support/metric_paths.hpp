// @file metric_paths.hpp: the runtime library's generic paths and checks in a model's kinetic
// metric (MassMetric, mass_metric.hpp): the masses overloads for a v1 model (M = diag(m), the
// numbers of the tests before format v2), the mass-matrix overloads of
// impactgen/mass_matrix_impact.hpp and impact_checks.hpp for a v2 model.
#pragma once

#include <Eigen/Dense>

#include "impactgen/generic_impact.hpp"
#include "impactgen/impact_checks.hpp"
#include "impactgen/mass_matrix_impact.hpp"
#include "impactgen/multi_contact.hpp"
#include "mass_metric.hpp"

namespace impactgen_test {

// generic_impact (Householder QR) with T = 1/2 v^T M v
template <typename S>
impactgen::GenericImpact<S> generic_impact_in(const MassMetric<S>& m, const Eigen::MatrixX<S>& C,
                                              const Eigen::VectorX<S>& b,
                                              const Eigen::VectorX<S>& v0, S gamma_offset) {
  if (m.diagonal()) return impactgen::generic_impact(C, b, m.masses(), v0, gamma_offset);
  return impactgen::generic_impact(C, b, m.matrix(), v0, gamma_offset);
}

// two_phase_impact (dense KKT, restitution e) with T = 1/2 v^T M v
template <typename S>
impactgen::TwoPhaseImpact<S> two_phase_impact_in(const MassMetric<S>& m, const Eigen::MatrixX<S>& C,
                                                 const Eigen::VectorX<S>& b,
                                                 const Eigen::VectorX<S>& v0, S e, S gamma_offset) {
  if (m.diagonal()) return impactgen::two_phase_impact(C, b, m.masses(), v0, e, gamma_offset);
  return impactgen::two_phase_impact(C, b, m.matrix(), v0, e, gamma_offset);
}

// kkt_impact (one dense KKT solve) with T = 1/2 v^T M v
template <typename S>
impactgen::GenericImpact<S> kkt_impact_in(const MassMetric<S>& m, const Eigen::MatrixX<S>& C,
                                          const Eigen::VectorX<S>& b, const Eigen::VectorX<S>& v0,
                                          S gamma_offset) {
  if (m.diagonal()) return impactgen::kkt_impact(C, b, m.masses(), v0, gamma_offset);
  return impactgen::kkt_impact(C, b, m.matrix(), v0, gamma_offset);
}

// multi_contact_impact (two-phase LCP law, one restitution per contact) with T = 1/2 v^T M v
inline impactgen::MultiContactImpact multi_contact_impact_in(
    const MassMetric<double>& m, const Eigen::MatrixXd& C, const Eigen::VectorXd& c,
    const Eigen::MatrixXd& B, const Eigen::VectorXd& b0, const Eigen::VectorXd& v0,
    const Eigen::VectorXd& restitution) {
  if (m.diagonal())
    return impactgen::multi_contact_impact(C, c, B, b0, m.masses(), v0, restitution);
  return impactgen::multi_contact_impact(C, c, B, b0, m.matrix(), v0, restitution);
}

// impactgen::kinetic_energy, 1/2 v^T M v
template <typename S>
S kinetic_energy_in(const MassMetric<S>& m, const Eigen::VectorX<S>& v) {
  if (m.diagonal()) return impactgen::kinetic_energy<S>(m.masses(), v);
  return impactgen::kinetic_energy<S>(m.matrix(), v);
}

// impactgen::kkt_residual in the M^-1 metric
template <typename S>
S kkt_residual_in(const MassMetric<S>& m, const Eigen::MatrixX<S>& C, const Eigen::VectorX<S>& b,
                  const Eigen::VectorX<S>& v0, const Eigen::VectorX<S>& v,
                  const Eigen::VectorX<S>& lambda, S mu) {
  if (m.diagonal()) return impactgen::kkt_residual<S>(C, b, m.masses(), v0, v, lambda, mu);
  return impactgen::kkt_residual<S>(C, b, m.matrix(), v0, v, lambda, mu);
}

// impactgen::bilateral_velocity_residual in the kinetic metric
template <typename S>
S bilateral_velocity_residual_in(const MassMetric<S>& m, const Eigen::MatrixX<S>& C,
                                 const Eigen::VectorX<S>& v0, const Eigen::VectorX<S>& v) {
  if (m.diagonal()) return impactgen::bilateral_velocity_residual<S>(C, m.masses(), v0, v);
  return impactgen::bilateral_velocity_residual<S>(C, m.matrix(), v0, v);
}

// impactgen::minimum_property_gap in the M metric
template <typename S>
S minimum_property_gap_in(const MassMetric<S>& m, const Eigen::MatrixX<S>& C,
                          const Eigen::VectorX<S>& b, const Eigen::VectorX<S>& v0,
                          const Eigen::VectorX<S>& v, const Eigen::VectorX<S>& v_star,
                          S gamma_offset, S* competitor_violation) {
  if (m.diagonal()) {
    return impactgen::minimum_property_gap<S>(C, b, m.masses(), v0, v, v_star, gamma_offset,
                                              competitor_violation);
  }
  return impactgen::minimum_property_gap<S>(C, b, m.matrix(), v0, v, v_star, gamma_offset,
                                            competitor_violation);
}

}  // namespace impactgen_test
