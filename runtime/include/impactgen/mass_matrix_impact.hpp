// @file mass_matrix_impact.hpp: the generic impact routines with a dense mass matrix M (issue 12).
//
// Kinetic energy T = 1/2 v^T M v with M symmetric positive definite (generalized coordinates,
// rigid bodies; docs/theory.md section 5). Every routine of generic_impact.hpp and
// multi_contact.hpp is overloaded here on a square M in place of the vector of masses, with the
// same names, template parameters, defaults, result types and statuses. Only the lower triangle
// of M is read (M is taken as symmetric).
//
// Method: Cholesky M = L L^T and the change of variables w = L^T v, in which T = 1/2 |w|^2 and
// every constraint row g stays a row g L^-T (g.v = (L^-1 g^T).w). The existing routine runs on
// G~ = G L^-T, b~ = L^-1 b, w0 = L^T v0 with unit masses; then v = L^-T w. Multipliers (lambda,
// mu, the contact impulses, kappa) are unchanged by the change of variables: M (v - v0) =
// L (w - w0) and L G~^T = G^T. The normal velocities are recomputed as b.v + off in the original
// coordinates. The statistics keep their meaning: L^-T = M^-1/2 U with U = M^1/2 L^-T orthogonal,
// so J = G~ = G M^-1/2 U has the singular values of G M^-1/2 (cond_j is cond(G M^-1/2), the
// bilateral rank of the multi-contact law is unchanged); tangent_ratio is an angle in the
// M^-1 metric (|L^-1 p|^2 = p^T M^-1 p), and the energies 1/2 |w|^2 are 1/2 v^T M v. The inner
// routines equilibrate their data by its largest entries as before.
//
// Accuracy. Cholesky is backward stable componentwise in the diagonal scaling of M:
// L L^T = M + dM with |dM_ij| <= gamma_{n+1} sqrt(M_ii M_jj) (Higham, ASNA 2nd ed., Thm 10.3
// with |l_i|^2 = M_ii), and the triangular solves that form G~, b~ and v are backward stable
// componentwise (Thm 8.5). A symmetric diagonal scaling S M S before the factorization therefore
// changes no error bound: the bounds are already in terms of H = D^-1 M D^-1, D = diag(M)^1/2
// (Thm 10.7: Cholesky succeeds and is accurate when cond(H) < 1 / (n gamma_{n+1})), and with S a
// power of two per entry the factor of S M S is exactly S L. The factorization is nevertheless
// done on S M S with S = 2^-round(log2(M_jj) / 2) (diagonal of S M S in [1/2, 2)), for one reason:
// the test of positive definiteness at working precision (mass_matrix_threshold) is then
// invariant to the units of each coordinate, so masses 1e-9..1e9 on the diagonal are not
// mistaken for a singular M.
//
// Status, in order of precedence: non_finite_input (a NaN or Inf also in M), then as in
// generic_impact.hpp / multi_contact.hpp with "a mass <= 0" read as "M is not positive definite
// at working precision" (Cholesky fails or rcond(S M S) <= mass_matrix_threshold: degenerate;
// multi_contact_impact reports detail non_positive_mass), and an intermediate that overflows in
// the change of variables (M near the limits of the range) is degenerate. For any status other
// than ok the velocities hold v0 exactly (never L^-T L^T v0). In the one-contact routines the
// inner routine's offset is chosen so that its gamma0 is the original b.v0 + off (to a
// rounding of relative size u), so not_approaching means b.v0 + off >= 0 in the original
// coordinates; multi_contact_impact passes its offsets unchanged (its LCP classification reads
// b0 = 0 exactly), so a contact whose approach is at the rounding level of the change of
// variables (|gamma_j| <~ n u |B_j|_{M^-1} |v0|_M) is classified by its transformed value.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <concepts>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "impactgen/generic_impact.hpp"
#include "impactgen/multi_contact.hpp"

namespace impactgen {

// M is not positive definite at working precision when LLT's reciprocal condition estimate of
// H = S M S (unit diagonal up to a factor 2) is at or below 4 (n + 1) eps: the Cholesky backward
// error is |dH| <= gamma_{n+1} |L_H| |L_H^T|, whose entries are <= ~2 (n + 1) u since
// |l_i|^2 = h_ii < 2, and rcond (a 1-norm estimate, within a factor ~n of the truth) at that
// level means a perturbation of H of the size of that error can make it singular.
template <typename Scalar>
Scalar mass_matrix_threshold(Eigen::Index n) {
  return Scalar(4) * Scalar(n + 1) * std::numeric_limits<Scalar>::epsilon();
}

namespace detail {

// returns 2^-floor(e / 2) for M_jj = f 2^e (f in [1/2, 1)): s^2 M_jj lies in [1/2, 2)
template <typename Scalar>
Scalar power_of_two_scale(Scalar diagonal) {
  int exponent = 0;
  (void)std::frexp(diagonal, &exponent);
  const int half = exponent >= 0 ? exponent / 2 : -((1 - exponent) / 2);  // floor(e / 2)
  return std::ldexp(Scalar(1), -half);
}

// Hager's estimate of ||H^-1||_1 for H = L L^T from its factor (a lower bound, usually within
// a factor ~n of the truth; Higham, ASNA 2nd ed., Alg. 15.1, as Eigen's LLT::rcond). Written
// here rather than calling rcond() because GCC 12 at -O2 warns (-Wmaybe-uninitialized, a false
// positive in Eigen 3.4's estimator) for fixed sizes from 7, in every user's build.
template <typename Scalar, int N>
Scalar inverse_one_norm_estimate(const Eigen::LLT<Eigen::Matrix<Scalar, N, N>>& llt) {
  const Eigen::Index n = llt.rows();
  Eigen::Matrix<Scalar, N, 1> x = Eigen::Matrix<Scalar, N, 1>::Constant(n, Scalar(1) / Scalar(n));
  Scalar estimate = Scalar(0);
  for (int iteration = 0; iteration < 5; ++iteration) {
    const Eigen::Matrix<Scalar, N, 1> y = llt.solve(x);  // H^-1 x
    estimate = y.template lpNorm<1>();
    const Eigen::Matrix<Scalar, N, 1> sign =
        y.unaryExpr([](Scalar value) { return value < Scalar(0) ? Scalar(-1) : Scalar(1); });
    const Eigen::Matrix<Scalar, N, 1> z = llt.solve(sign);  // H^-T sign, H symmetric
    Eigen::Index largest = 0;
    const Scalar z_max = z.cwiseAbs().maxCoeff(&largest);
    if (!(z_max > z.dot(x))) break;
    x.setZero();
    x(largest) = Scalar(1);
  }
  return estimate;
}

// Factors M = L L^T through the Cholesky factor of S M S (see the file comment). Returns false
// when M is not positive definite at working precision.
template <typename Scalar, int N>
bool factor_mass_matrix(const Eigen::Matrix<Scalar, N, N>& M, Eigen::Matrix<Scalar, N, N>& L) {
  const Eigen::Index n = M.rows();
  L.setZero(n, n);
  if (n == 0) return true;
  Eigen::Matrix<Scalar, N, 1> scale(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    if (!(M(j, j) > Scalar(0))) return false;
    scale(j) = power_of_two_scale(M(j, j));
  }
  const Eigen::Matrix<Scalar, N, N> scaled = scale.asDiagonal() * M * scale.asDiagonal();
  const Eigen::LLT<Eigen::Matrix<Scalar, N, N>> llt(scaled);
  if (llt.info() != Eigen::Success) return false;
  const Scalar one_norm = scaled.cwiseAbs().colwise().sum().maxCoeff();
  const Scalar rcond = Scalar(1) / (one_norm * inverse_one_norm_estimate(llt));
  if (!(rcond > mass_matrix_threshold<Scalar>(n))) return false;
  L = scale.cwiseInverse().asDiagonal() * Eigen::Matrix<Scalar, N, N>(llt.matrixL());
  return L.allFinite();
}

// The one-contact problem in the coordinates w = L^T v, with unit masses.
template <typename Scalar, int N, int K>
struct UnitMassProblem {
  ImpactStatus status = ImpactStatus::ok;  // non_finite_input or degenerate: no problem formed
  Scalar gamma0 = Scalar(0);               // b.v0 + off in the original coordinates
  Eigen::Matrix<Scalar, N, N> L;           // M = L L^T, lower triangular
  Eigen::Matrix<Scalar, K, N> G;           // G L^-T
  Eigen::Matrix<Scalar, N, 1> b;           // L^-1 b
  Eigen::Matrix<Scalar, N, 1> masses;      // ones
  Eigen::Matrix<Scalar, N, 1> w0;          // L^T v0
  Scalar gamma_offset = Scalar(0);         // gamma0 - b~.w0: the inner gamma0 is gamma0

  // returns v = L^-T w
  Eigen::Matrix<Scalar, N, 1> velocities(const Eigen::Matrix<Scalar, N, 1>& w) const {
    return L.transpose().template triangularView<Eigen::Upper>().solve(w);
  }
};

// returns the unit-mass problem of (G, b, M, v0, off); throws std::invalid_argument on
// mismatched sizes
template <typename Scalar, int N, int K>
UnitMassProblem<Scalar, N, K> unit_mass_problem(const Eigen::Matrix<Scalar, K, N>& G,
                                                const Eigen::Matrix<Scalar, N, 1>& b,
                                                const Eigen::Matrix<Scalar, N, N>& M,
                                                const Eigen::Matrix<Scalar, N, 1>& v0,
                                                Scalar gamma_offset) {
  const Eigen::Index n = b.size();
  if (G.cols() != n || M.rows() != n || M.cols() != n || v0.size() != n) {
    throw std::invalid_argument(
        "impactgen: G must have n = b.size() columns, M must be n x n and v0 must have n entries");
  }
  UnitMassProblem<Scalar, N, K> p;
  p.gamma0 = b.dot(v0) + gamma_offset;
  if (!(G.allFinite() && b.allFinite() && M.allFinite() && v0.allFinite() &&
        std::isfinite(gamma_offset))) {
    p.status = ImpactStatus::non_finite_input;
    return p;
  }
  if (!factor_mass_matrix(M, p.L)) {
    p.status = ImpactStatus::degenerate;
    return p;
  }
  const auto lower = p.L.template triangularView<Eigen::Lower>();
  p.G = G;  // k = 0: the empty G
  if constexpr (K != 0) {
    if (G.rows() > 0) p.G = lower.solve(G.transpose()).transpose();
  }
  p.b = lower.solve(b);
  p.masses = Eigen::Matrix<Scalar, N, 1>::Ones(n);
  p.w0 = p.L.transpose().template triangularView<Eigen::Upper>() * v0;
  p.gamma_offset = p.gamma0 - p.b.dot(p.w0);
  if (!(p.G.allFinite() && p.b.allFinite() && p.w0.allFinite() && std::isfinite(p.gamma_offset))) {
    p.status = ImpactStatus::degenerate;  // an intermediate overflowed
  }
  return p;
}

// returns the inner status as seen by the caller: non_finite_input of transformed data that came
// from finite input is an overflow, hence degenerate
inline ImpactStatus outer_status(ImpactStatus inner) {
  return inner == ImpactStatus::non_finite_input ? ImpactStatus::degenerate : inner;
}

// returns the result of generic_impact / kkt_impact in the original coordinates
template <typename Scalar, int N, int K>
GenericImpact<Scalar, N, K> from_unit_mass(const GenericImpact<Scalar, N, K>& inner,
                                           const UnitMassProblem<Scalar, N, K>& p,
                                           const Eigen::Matrix<Scalar, N, 1>& b,
                                           const Eigen::Matrix<Scalar, N, 1>& v0,
                                           Scalar gamma_offset) {
  const Eigen::Index k = p.G.rows();
  auto not_an_impact = [&](ImpactStatus status) {
    GenericImpact<Scalar, N, K> r = detail::unchanged<Scalar, N, K>(status, v0, k, p.gamma0);
    r.cond_j = inner.cond_j;
    r.tangent_ratio = inner.tangent_ratio;
    return r;
  };
  if (inner.status != ImpactStatus::ok) return not_an_impact(outer_status(inner.status));
  GenericImpact<Scalar, N, K> r = inner;
  r.velocities_after = p.velocities(inner.velocities_after);
  r.normal_velocity_before = p.gamma0;
  r.normal_velocity_after = b.dot(r.velocities_after) + gamma_offset;
  if (!(r.velocities_after.allFinite() && std::isfinite(r.normal_velocity_after))) {
    return not_an_impact(ImpactStatus::degenerate);
  }
  return r;
}

// returns the result of two_phase_impact in the original coordinates
template <typename Scalar, int N, int K>
TwoPhaseImpact<Scalar, N, K> from_unit_mass(const TwoPhaseImpact<Scalar, N, K>& inner,
                                            const UnitMassProblem<Scalar, N, K>& p,
                                            const Eigen::Matrix<Scalar, N, 1>& b,
                                            const Eigen::Matrix<Scalar, N, 1>& v0,
                                            Scalar gamma_offset) {
  const Eigen::Index k = p.G.rows();
  const Scalar e = inner.restitution;
  if (inner.status != ImpactStatus::ok) {
    return unchanged_two_phase<Scalar, N, K>(outer_status(inner.status), v0, k, p.gamma0, e);
  }
  TwoPhaseImpact<Scalar, N, K> r = inner;
  r.velocities_inelastic = p.velocities(inner.velocities_inelastic);
  r.velocities_after = p.velocities(inner.velocities_after);
  r.normal_velocity_before = p.gamma0;
  r.normal_velocity_inelastic = b.dot(r.velocities_inelastic) + gamma_offset;
  r.normal_velocity_after = b.dot(r.velocities_after) + gamma_offset;
  if (!(r.velocities_inelastic.allFinite() && r.velocities_after.allFinite() &&
        std::isfinite(r.normal_velocity_inelastic) && std::isfinite(r.normal_velocity_after))) {
    return unchanged_two_phase<Scalar, N, K>(ImpactStatus::degenerate, v0, k, p.gamma0, e);
  }
  return r;
}

// returns the multi-contact impact with a dense M (mass_matrix_multi_contact.cpp)
MultiContactImpact multi_contact_impact_mass_matrix(
    const Eigen::MatrixXd& C, const Eigen::VectorXd& c, const Eigen::MatrixXd& B,
    const Eigen::VectorXd& b0, const Eigen::MatrixXd& M, const Eigen::VectorXd& v0,
    const Eigen::VectorXd& restitution);

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// The routines. N = 1 is left to the masses overloads (a 1 x 1 M is a mass, and the two
// signatures coincide there); for every other N, and for Eigen::Dynamic (VectorX vs MatrixX),
// the type of the third argument selects the overload.

// returns the one-contact impact of generic_impact (Householder QR, backward stable in the M
// metric) with T = 1/2 v^T M v
template <typename Scalar, int N, int K>
requires(N != 1) GenericImpact<Scalar, N, K> generic_impact(
    const Eigen::Matrix<Scalar, K, N>& G, const Eigen::Matrix<Scalar, N, 1>& b,
    const Eigen::Matrix<Scalar, N, N>& M, const Eigen::Matrix<Scalar, N, 1>& v0,
    std::type_identity_t<Scalar> gamma_offset = Scalar(0)) {
  const auto p = detail::unit_mass_problem(G, b, M, v0, Scalar(gamma_offset));
  if (p.status != ImpactStatus::ok) {
    return detail::unchanged<Scalar, N, K>(p.status, v0, G.rows(), p.gamma0);
  }
  return detail::from_unit_mass(generic_impact(p.G, p.b, p.masses, p.w0, p.gamma_offset), p, b, v0,
                                Scalar(gamma_offset));
}

// returns the Section 2 two-phase impact of two_phase_impact (dense KKT) with T = 1/2 v^T M v;
// restitution outside [0, 1] throws std::invalid_argument (after the non_finite_input check)
template <typename Scalar, int N, int K>
requires(N != 1) TwoPhaseImpact<Scalar, N, K> two_phase_impact(
    const Eigen::Matrix<Scalar, K, N>& G, const Eigen::Matrix<Scalar, N, 1>& b,
    const Eigen::Matrix<Scalar, N, N>& M, const Eigen::Matrix<Scalar, N, 1>& v0,
    std::type_identity_t<Scalar> restitution = Scalar(1),
    std::type_identity_t<Scalar> gamma_offset = Scalar(0)) {
  const Scalar e = restitution;
  const auto p = detail::unit_mass_problem(G, b, M, v0, Scalar(gamma_offset));
  if (p.status == ImpactStatus::non_finite_input || !std::isfinite(e)) {
    return detail::unchanged_two_phase<Scalar, N, K>(ImpactStatus::non_finite_input, v0, G.rows(),
                                                     p.gamma0, e);
  }
  if (e < Scalar(0) || e > Scalar(1)) {
    throw std::invalid_argument("impactgen: restitution must lie in [0, 1]");
  }
  if (p.status != ImpactStatus::ok) {
    return detail::unchanged_two_phase<Scalar, N, K>(p.status, v0, G.rows(), p.gamma0, e);
  }
  return detail::from_unit_mass(two_phase_impact(p.G, p.b, p.masses, p.w0, e, p.gamma_offset), p, b,
                                v0, Scalar(gamma_offset));
}

// returns the impact of kkt_impact (one dense KKT solve, a baseline) with T = 1/2 v^T M v
template <typename Scalar, int N, int K>
requires(N != 1) GenericImpact<Scalar, N, K> kkt_impact(
    const Eigen::Matrix<Scalar, K, N>& G, const Eigen::Matrix<Scalar, N, 1>& b,
    const Eigen::Matrix<Scalar, N, N>& M, const Eigen::Matrix<Scalar, N, 1>& v0,
    std::type_identity_t<Scalar> gamma_offset = Scalar(0)) {
  const auto p = detail::unit_mass_problem(G, b, M, v0, Scalar(gamma_offset));
  if (p.status != ImpactStatus::ok) {
    return detail::unchanged<Scalar, N, K>(p.status, v0, G.rows(), p.gamma0);
  }
  return detail::from_unit_mass(kkt_impact(p.G, p.b, p.masses, p.w0, p.gamma_offset), p, b, v0,
                                Scalar(gamma_offset));
}

// returns the two-phase multi-contact impact with one restitution coefficient per contact and
// T = 1/2 v^T M v. A template only so that M must be an Eigen::MatrixXd: an expression (such as
// VectorXd::Ones(n)) converts to VectorXd and MatrixXd alike, and still selects the masses
// overload unambiguously.
template <typename MassMatrix>
requires std::same_as<MassMatrix, Eigen::MatrixXd> MultiContactImpact
multi_contact_impact(const Eigen::MatrixXd& C, const Eigen::VectorXd& c, const Eigen::MatrixXd& B,
                     const Eigen::VectorXd& b0, const MassMatrix& M, const Eigen::VectorXd& v0,
                     const Eigen::VectorXd& restitution) {
  return detail::multi_contact_impact_mass_matrix(C, c, B, b0, M, v0, restitution);
}

// returns the two-phase multi-contact impact with the same restitution e in [0, 1] for every
// contact and T = 1/2 v^T M v
template <typename MassMatrix>
requires std::same_as<MassMatrix, Eigen::MatrixXd> MultiContactImpact
multi_contact_impact(const Eigen::MatrixXd& C, const Eigen::VectorXd& c, const Eigen::MatrixXd& B,
                     const Eigen::VectorXd& b0, const MassMatrix& M, const Eigen::VectorXd& v0,
                     double restitution = 1.0) {
  return detail::multi_contact_impact_mass_matrix(
      C, c, B, b0, M, v0, Eigen::VectorXd::Constant(b0.size(), restitution));
}

// ---------------------------------------------------------------------------------------------
// Explicit instantiations of the dynamic-size versions live in mass_matrix_impact.cpp.

#define IMPACTGEN_MASS_MATRIX_IMPACT_INSTANTIATION(EXTERN, T)                         \
  EXTERN template GenericImpact<T, Eigen::Dynamic, Eigen::Dynamic> generic_impact(    \
      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&,                        \
      const Eigen::Matrix<T, Eigen::Dynamic, 1>&,                                     \
      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&,                        \
      const Eigen::Matrix<T, Eigen::Dynamic, 1>&, T);                                 \
  EXTERN template TwoPhaseImpact<T, Eigen::Dynamic, Eigen::Dynamic> two_phase_impact( \
      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&,                        \
      const Eigen::Matrix<T, Eigen::Dynamic, 1>&,                                     \
      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&,                        \
      const Eigen::Matrix<T, Eigen::Dynamic, 1>&, T, T);                              \
  EXTERN template GenericImpact<T, Eigen::Dynamic, Eigen::Dynamic> kkt_impact(        \
      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&,                        \
      const Eigen::Matrix<T, Eigen::Dynamic, 1>&,                                     \
      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&,                        \
      const Eigen::Matrix<T, Eigen::Dynamic, 1>&, T);

IMPACTGEN_MASS_MATRIX_IMPACT_INSTANTIATION(extern, float)
IMPACTGEN_MASS_MATRIX_IMPACT_INSTANTIATION(extern, double)
IMPACTGEN_MASS_MATRIX_IMPACT_INSTANTIATION(extern, long double)

}  // namespace impactgen
