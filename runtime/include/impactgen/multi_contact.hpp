// @file multi_contact.hpp: the generic two-phase impact law with several closed contacts
// (paper Section 3; docs/theory.md section 3), with moving and nonholonomic constraints.
//
// Data (n coordinates, M = diag(masses)):
//   bilateral rows   C v + c = 0           (r x n; holonomic Jacobian rows with c = df/dt and
//                                           nonholonomic rows linear in v)
//   closed contacts  gamma = B v + b0 >= 0 (p x n; rows grad phi_j, b0 = dphi_j/dt);
//                    gamma_j < 0 is approaching
//   impulse on the system: B^T Lambda (Lambda >= 0 pushes the contacts apart) + C^T kappa.
//
// The law, with P = M^-1 - M^-1 C^T (C M^-1 C^T)^+ C M^-1 (M-orthogonal projector on null C),
// u_free = v0 - M^-1 C^T (C M^-1 C^T)^+ (C v0 + c) and the Delassus matrix D = B P B^T:
//   phase 1 (inelastic, Gauss/Moreau): Lambda1 >= 0 _|_ g1 = D Lambda1 + (B u_free + b0) >= 0,
//            u = u_free + P B^T Lambda1 = argmin |v - v0|_M over K = {C v + c = 0, B v + b0 >= 0}
//   release: w = u + P B^T (e .* Lambda1)           (= u + e (u - v0) if C v0 + c = 0, e uniform)
//   phase 2 (Mayer): Lambda2 >= 0 _|_ g2 = D Lambda2 + (B w + b0) >= 0,
//            v+ = w + P B^T Lambda2 = argmin |v - w|_M over K
//   Lambda_total = (1 + e) .* Lambda1 + Lambda2; kappa: M (v+ - v0) = C^T kappa + B^T Lambda_total
//   (minimum-norm least squares: kappa is not unique for redundant bilateral rows).
// Only the contact impulses are released: if v0 violates C v + c = 0, the correction
// u_free - v0 is a projection, not part of the released impulse.
//
// Numerics. J = C M^-1/2 is factored by a complete orthogonal decomposition of J^T
// (Householder QR with column pivoting, rank-revealing: redundant bilateral rows are dropped at
// rank_tolerance = 8 max(n, r) eps relative to the largest pivot, the same rule as
// generic_impact). With Q2 an orthonormal basis of null J, T = B M^-1/2 Q2 and D = T T^T (PSD by
// construction); P B^T Lambda = M^-1/2 Q2 T^T Lambda. A contact with |T_j|^2 <= n eps |E_j|^2
// (E = B M^-1/2; sin^2 of its angle to span C) lies in span C (generic_impact's rule). gamma0 = B
// v0 + b0 is computed directly and B u_free + b0 = gamma0 - B (v0 - u_free), so an admissible v0
// keeps a tiny approach exact. Both LCPs are solved by solve_lcp (Lemke, lexicographic;
// lcp_solver.hpp); with a singular D (duplicated or redundant contacts) the impulses are not unique
// but all velocities are. The phase-2 data q2 = B w + b0 are formed as q1 + D (Lambda1 + e .*
// Lambda1) (consistent with the computed D, exact in relative terms for tiny approaches); if that
// LCP fails they are formed directly as B w + b0 (better when large impulses cancel: contacts
// jamming the body). Rounding-level inconsistency: when contacts pin the body (opposite normals, or
// more contacts than tangent directions), q is consistent with D only up to rounding and the
// computed LCP can be infeasible although the exact one is not. An LCP that ends on a secondary ray
// is therefore solved once more with q + tau, tau_j = 16 (n + r + 1) eps (|E_j| |v|_M + |b0_j| +
// (|D| |L|)_j) its rounding level; if that succeeds the impact is ok (exact for data perturbed at
// the rounding level) and relaxed_phase1 / relaxed_phase2 say so, the contacts may then penetrate
// by up to tau. Limits: D = T T^T squares the conditioning, so contacts whose tangent normals
// are within ~sqrt(eps) (1e-8 rad) of opposite make D singular in double; the impact is then
// reported degenerate (ill_conditioned) rather than guessed.
//
// Status, in order of precedence:
//   non_finite_input   a NaN or Inf among the inputs
//   degenerate         a mass <= 0 (detail non_positive_mass)
//   not_approaching    every gamma0_j >= 0 (also p = 0): v+ = u = w = v0, all impulses 0
//   degenerate         detail says why: bilateral_inconsistent (C v + c = 0 has no solution:
//                      redundant rows with conflicting offsets), unstrikeable_contact (a contact
//                      whose normal lies in span C is approaching after the bilateral step: no
//                      impulse can stop it), infeasible (phase-1 Lemke ray, also after the
//                      relaxation, with moving constraints: the contacts cannot all be
//                      satisfied, e.g. opposite normals closing together), ill_conditioned (a
//                      ray although the exact problem is feasible: phase 2, or phase 1 with
//                      c = 0 and b0 = 0 where v = 0 is admissible), lcp_did_not_converge
//                      (iteration limit), lcp_inaccurate (the validated LCP residual is too
//                      large), non_finite_result (overflow); message says more, failed_phase
//                      which LCP failed
//   ok
// For every status other than ok the velocities (v+, u, w) hold v0, impulses are zero and the
// energies all equal T0; gamma_before is always filled. No output is NaN for finite input.
// Contacts whose normal lies in span C and that are not approaching cannot carry impulse; they
// are dropped from the LCPs (in_bilateral_span) and the impact proceeds (status ok).
// Mismatched sizes, and restitution outside [0, 1], throw std::invalid_argument.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "impactgen/impact_types.hpp"
#include "impactgen/lcp_solver.hpp"

namespace impactgen {

// Why a multi-contact impact is degenerate (or none).
enum class MultiContactDetail : int {
  none = 0,                    // ok, not_approaching, non_finite_input
  non_positive_mass = 1,       // a mass <= 0
  bilateral_inconsistent = 2,  // the bilateral rows C v + c = 0 admit no velocity
  unstrikeable_contact = 3,    // an approaching contact with its normal in span C
  infeasible = 4,              // LCP ray termination: no admissible impulse exists
  lcp_did_not_converge = 5,    // LCP iteration limit reached
  lcp_inaccurate = 6,          // LCP solution failed validation
  non_finite_result = 7,       // an intermediate overflowed
  ill_conditioned = 8,         // LCP ray although the exact problem is feasible (see above)
};

// returns a short lowercase name of the detail ("none", "infeasible", ...)
const char* to_string(MultiContactDetail detail) noexcept;

// Result of multi_contact_impact.
struct MultiContactImpact {
  ImpactStatus status = ImpactStatus::degenerate;
  MultiContactDetail detail = MultiContactDetail::none;  // why degenerate
  std::string message;          // human-readable explanation of a degenerate status (else empty)
  bool solver_failure = false;  // degenerate because an LCP failed (infeasible, ill_conditioned,
                                // lcp_did_not_converge, lcp_inaccurate), not because of the input
  int failed_phase = 0;         // 1 or 2 when an LCP failed, else 0

  Eigen::VectorXd velocities_after;     // v+
  Eigen::VectorXd u;                    // end of phase 1 (inelastic)
  Eigen::VectorXd w;                    // released state
  Eigen::VectorXd lambda_phase1;        // Lambda1 (p)
  Eigen::VectorXd lambda_phase2;        // Lambda2, the Mayer correction (p)
  Eigen::VectorXd lambda_total;         // (1 + e) .* Lambda1 + Lambda2 (p)
  Eigen::VectorXd kappa;                // bilateral impulse (r): M (v+ - v0) = C^T kappa + B^T L
  std::vector<bool> carried_impulse;    // lambda_total_j > carried_tolerance_j (see .cpp)
  std::vector<bool> in_bilateral_span;  // contact normal in span C: no impulse can act on it
  Eigen::VectorXd gamma_before;         // B v0 + b0
  Eigen::VectorXd gamma_after;          // B v+ + b0 as computed from v+

  double energy_before = 0;   // T0 = 1/2 v0^T M v0
  double energy_phase1 = 0;   // T(u)
  double energy_release = 0;  // T(w)
  double energy_after = 0;    // T(v+)

  int iterations = 0;               // Lemke pivots, both phases
  int iterations_phase1 = 0;        // Lemke pivots of phase 1
  int iterations_phase2 = 0;        // Lemke pivots of phase 2
  double lcp_residual = 0;          // max of the two phases' scaled natural residuals
  bool relaxed_phase1 = false;      // phase 1 needed q relaxed by its rounding level (see above)
  bool relaxed_phase2 = false;      // the same for phase 2
  Eigen::Index bilateral_rank = 0;  // numerical rank of C M^-1/2
};

// returns the two-phase impact with one restitution coefficient per contact (e_j in [0, 1];
// 1 = the paper's absolutely elastic impact, 0 = inelastic)
MultiContactImpact multi_contact_impact(const Eigen::MatrixXd& C, const Eigen::VectorXd& c,
                                        const Eigen::MatrixXd& B, const Eigen::VectorXd& b0,
                                        const Eigen::VectorXd& masses, const Eigen::VectorXd& v0,
                                        const Eigen::VectorXd& restitution);

// returns the two-phase impact with the same restitution e in [0, 1] for every contact
MultiContactImpact multi_contact_impact(const Eigen::MatrixXd& C, const Eigen::VectorXd& c,
                                        const Eigen::MatrixXd& B, const Eigen::VectorXd& b0,
                                        const Eigen::VectorXd& masses, const Eigen::VectorXd& v0,
                                        double restitution = 1.0);

}  // namespace impactgen
