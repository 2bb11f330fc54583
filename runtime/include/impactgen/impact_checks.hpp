// @file impact_checks.hpp: the checks users need to trust an impact result.
//
// Each check returns a dimensionless relative residual, scaled by the sizes of the terms it
// combines, so that a correct result computed in precision eps gives about cond * eps (cond: the
// conditioning of the impact, e.g. GenericImpact::cond_j). The functions are templates on the
// scalar (float, double, long double are instantiated in impact_checks.cpp) over Eigen dynamic
// vectors and matrices; convert fixed-size results with Eigen::VectorX<Scalar>(v). Mismatched
// sizes throw std::invalid_argument. A zero scale with a zero numerator gives 0.
//
// Notation: G (k x n) bilateral Jacobian, b contact gradient, masses m, v0 before, v after,
// off = dphi/dt (moving contact), |.| Euclidean norms, |w|_M = sqrt(w^T M w),
// |p|_{M^-1} = sqrt(p^T M^-1 p) (the kinetic metric for velocities and impulses).
#pragma once

#include <Eigen/Core>
#include <type_traits>

namespace impactgen {

// returns T = 1/2 sum_i m_i v_i^2
template <typename Scalar>
Scalar kinetic_energy(const Eigen::VectorX<Scalar>& masses, const Eigen::VectorX<Scalar>& v);

// returns |(b.v + off) + (b.v0 + off)| / (|b| (|v0| + |v|) + 2 |off|): the normal velocity is
// reversed (paper (1.8)). Rounding alone in b.v is bounded by n eps |b| |v|.
template <typename Scalar>
Scalar normal_reversal_residual(const Eigen::VectorX<Scalar>& b, const Eigen::VectorX<Scalar>& v0,
                                const Eigen::VectorX<Scalar>& v,
                                std::type_identity_t<Scalar> gamma_offset = Scalar(0));

// returns max_a |G_a (v - v0)| / (|G_a| max(|v0|, |v|)): the bilateral constraints are held
// through the impact, G v = G v0 (0 when k = 0).
template <typename Scalar>
Scalar bilateral_velocity_residual(const Eigen::MatrixX<Scalar>& G,
                                   const Eigen::VectorX<Scalar>& v0,
                                   const Eigen::VectorX<Scalar>& v);

// returns max_a |G_a (v - v0)| / (|G_a|_{M^-1} max(|v0|_M, |v|_M)): the same check in the
// kinetic metric (Cauchy-Schwarz: |G_a w| <= |G_a|_{M^-1} |w|_M), invariant to the units of the
// coordinates and the masses. Prefer it when the masses differ widely: the Euclidean version
// above can exceed cond * eps by up to sqrt(max m / min m) on a correct result.
template <typename Scalar>
Scalar bilateral_velocity_residual(const Eigen::MatrixX<Scalar>& G,
                                   const Eigen::VectorX<Scalar>& masses,
                                   const Eigen::VectorX<Scalar>& v0,
                                   const Eigen::VectorX<Scalar>& v);

// returns |T - T0| / T0 with T = kinetic_energy(masses, v), T0 = kinetic_energy(masses, v0)
// (+inf if T0 = 0 < T).
template <typename Scalar>
Scalar energy_residual(const Eigen::VectorX<Scalar>& masses, const Eigen::VectorX<Scalar>& v0,
                       const Eigen::VectorX<Scalar>& v);

// returns |M (v - v0) + G^T lambda + mu b|_{M^-1} /
//         (|v0|_M + |v|_M + sum_a |lambda_a| |G_a|_{M^-1} + |mu| |b|_{M^-1}):
// the first-order (Lagrange) condition of the minimum property, paper's signs. The kinetic
// metric makes it invariant to the units of each coordinate and of the masses.
template <typename Scalar>
Scalar kkt_residual(const Eigen::MatrixX<Scalar>& G, const Eigen::VectorX<Scalar>& b,
                    const Eigen::VectorX<Scalar>& masses, const Eigen::VectorX<Scalar>& v0,
                    const Eigen::VectorX<Scalar>& v, const Eigen::VectorX<Scalar>& lambda,
                    std::type_identity_t<Scalar> mu);

// returns (D(v*) - D(v)) / D(v), D(w) = sum_i m_i/2 (w_i - v0_i)^2, evaluated without
// cancellation as (1/2 |v* - v|_M^2 + (v* - v)^T M (v - v0)) / D(v) (+-inf or 0 if D(v) = 0).
// Non-negative (up to rounding) for every admissible competitor v* (G v* = G v0 and
// b.v* + off = -(b.v0 + off)) if v is the real impact (paper (1.8)). If competitor_violation is
// given it receives max(bilateral_velocity_residual(G, masses, v0, v*),
// normal_reversal_residual(b, v0, v*, off)), the bilateral part in the kinetic metric (the
// overload with masses): how far v* is from admissible.
template <typename Scalar>
Scalar minimum_property_gap(const Eigen::MatrixX<Scalar>& G, const Eigen::VectorX<Scalar>& b,
                            const Eigen::VectorX<Scalar>& masses, const Eigen::VectorX<Scalar>& v0,
                            const Eigen::VectorX<Scalar>& v, const Eigen::VectorX<Scalar>& v_star,
                            std::type_identity_t<Scalar> gamma_offset = Scalar(0),
                            std::type_identity_t<Scalar>* competitor_violation = nullptr);

// ---------------------------------------------------------------------------------------------
// The same checks with a dense symmetric positive definite mass matrix M (T = 1/2 v^T M v,
// issue 12; implemented in mass_matrix_checks.cpp). |w|_M = sqrt(w^T M w) and
// |p|_{M^-1} = |L^-1 p| with M = L L^T (Eigen::LLT); the overloads that need M^-1 throw
// std::invalid_argument when M is not positive definite. The masses overloads above are these
// with M = diag(masses). The normal reversal and the Euclidean bilateral residual do not
// involve the masses and serve both.

// returns T = 1/2 v^T M v
template <typename Scalar>
Scalar kinetic_energy(const Eigen::MatrixX<Scalar>& M, const Eigen::VectorX<Scalar>& v);

// returns |T - T0| / T0 with T = kinetic_energy(M, v), T0 = kinetic_energy(M, v0)
// (+inf if T0 = 0 < T).
template <typename Scalar>
Scalar energy_residual(const Eigen::MatrixX<Scalar>& M, const Eigen::VectorX<Scalar>& v0,
                       const Eigen::VectorX<Scalar>& v);

// returns max_a |G_a (v - v0)| / (|G_a|_{M^-1} max(|v0|_M, |v|_M)): bilateral_velocity_residual
// in the kinetic metric of M.
template <typename Scalar>
Scalar bilateral_velocity_residual(const Eigen::MatrixX<Scalar>& G, const Eigen::MatrixX<Scalar>& M,
                                   const Eigen::VectorX<Scalar>& v0,
                                   const Eigen::VectorX<Scalar>& v);

// returns |M (v - v0) + G^T lambda + mu b|_{M^-1} /
//         (|v0|_M + |v|_M + sum_a |lambda_a| |G_a|_{M^-1} + |mu| |b|_{M^-1}),
// the residual in the M^-1 metric formed as |L^T (v - v0) + L^-1 (G^T lambda + mu b)| (M (v - v0)
// is never formed and then divided).
template <typename Scalar>
Scalar kkt_residual(const Eigen::MatrixX<Scalar>& G, const Eigen::VectorX<Scalar>& b,
                    const Eigen::MatrixX<Scalar>& M, const Eigen::VectorX<Scalar>& v0,
                    const Eigen::VectorX<Scalar>& v, const Eigen::VectorX<Scalar>& lambda,
                    std::type_identity_t<Scalar> mu);

// returns (D(v*) - D(v)) / D(v), D(w) = 1/2 |w - v0|_M^2, evaluated as
// (1/2 |v* - v|_M^2 + (v* - v)^T M (v - v0)) / D(v): the minimum property in the M metric
// (docs/theory.md section 5), non-negative up to rounding for every admissible competitor v* if
// v is the impact. competitor_violation as in the masses overload, the bilateral part in the
// kinetic metric of M.
template <typename Scalar>
Scalar minimum_property_gap(const Eigen::MatrixX<Scalar>& G, const Eigen::VectorX<Scalar>& b,
                            const Eigen::MatrixX<Scalar>& M, const Eigen::VectorX<Scalar>& v0,
                            const Eigen::VectorX<Scalar>& v, const Eigen::VectorX<Scalar>& v_star,
                            std::type_identity_t<Scalar> gamma_offset = Scalar(0),
                            std::type_identity_t<Scalar>* competitor_violation = nullptr);

}  // namespace impactgen
