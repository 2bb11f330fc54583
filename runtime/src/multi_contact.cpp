// @file multi_contact.cpp: the generic two-phase multi-contact impact (see multi_contact.hpp).
#include "impactgen/multi_contact.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace impactgen {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Thresholds (eps = double epsilon).
//
// Rank of J = C M^-1/2 (complete orthogonal decomposition of J^T, column-pivoted Householder
// QR): a pivot at or below 8 max(n, r) eps times the largest is zero. Householder QR has a
// backward error ~ max(n, r) eps |J|; rounding-level dependent rows give ratios below
// ~0.7 max(n, r) eps, so the factor 8 leaves a margin of ~10 (same rule as generic_impact).
double rank_tolerance(Index n, Index r) {
  return 8.0 * static_cast<double>(std::max<Index>({n, r, 1})) * kEps;
}

// A contact normal lies in span C (no impulse can act on the contact) when
// sin^2(angle between M^-1/2 b and range J^T) = |T_j|^2 / |E_j|^2 <= n eps: the computed ratio
// carries an absolute error of a few eps (same rule as generic_impact's tangent_threshold).
double span_tolerance(Index n) { return static_cast<double>(std::max<Index>(n, 1)) * kEps; }

// Residuals of quantities formed from O(n + r) products of the data: |x| <= 16 (n + r + 1) eps
// times the sum of the magnitudes of the terms is rounding (the bilateral consistency of
// C u_free + c, and whether a contact in span C is approaching).
double rounding_tolerance(Index n, Index r) { return 16.0 * static_cast<double>(n + r + 1) * kEps; }

// carried_impulse_j: the velocity change Lambda_j sqrt(D_jj) (M^1/2 coordinates) exceeds
// 8 (p + 1) eps (|v0|_M + |v+|_M), the rounding level of the LCP solution.
double carried_tolerance(Index p) { return 8.0 * static_cast<double>(p + 1) * kEps; }

// returns 1/2 v^T M v
double kinetic_energy(const VectorXd& masses, const VectorXd& v) {
  return 0.5 * masses.dot(v.cwiseAbs2());
}

// returns a result that is not an impact: velocities v0, zero impulses, energies T0
MultiContactImpact unchanged(ImpactStatus status, const VectorXd& v0, const VectorXd& masses,
                             const VectorXd& gamma0, Index r) {
  const Index p = gamma0.size();
  MultiContactImpact out;
  out.status = status;
  out.velocities_after = v0;
  out.u = v0;
  out.w = v0;
  out.lambda_phase1 = VectorXd::Zero(p);
  out.lambda_phase2 = VectorXd::Zero(p);
  out.lambda_total = VectorXd::Zero(p);
  out.kappa = VectorXd::Zero(r);
  out.carried_impulse.assign(static_cast<std::size_t>(p), false);
  out.in_bilateral_span.assign(static_cast<std::size_t>(p), false);
  out.gamma_before = gamma0;
  out.gamma_after = gamma0;
  const double t0 = kinetic_energy(masses, v0);
  out.energy_before = out.energy_phase1 = out.energy_release = out.energy_after = t0;
  return out;
}

// returns a degenerate result with its detail and message
MultiContactImpact degenerate(MultiContactDetail detail, std::string message, int phase,
                              const VectorXd& v0, const VectorXd& masses, const VectorXd& gamma0,
                              Index r) {
  MultiContactImpact out = unchanged(ImpactStatus::degenerate, v0, masses, gamma0, r);
  out.detail = detail;
  out.message = std::move(message);
  out.failed_phase = phase;
  return out;
}

// returns the detail corresponding to a failed LCP status
MultiContactDetail lcp_detail(LcpStatus status) {
  switch (status) {
    case LcpStatus::ray_termination:
      return MultiContactDetail::infeasible;  // or ill_conditioned
    case LcpStatus::iteration_limit:
      return MultiContactDetail::lcp_did_not_converge;
    case LcpStatus::inaccurate:
      return MultiContactDetail::lcp_inaccurate;
    case LcpStatus::non_finite_input:
      return MultiContactDetail::non_finite_result;
    case LcpStatus::solved:
      return MultiContactDetail::none;
  }
  return MultiContactDetail::lcp_inaccurate;
}

// returns the message explaining a failed LCP of the given phase
std::string lcp_message(const LcpResult& res, int phase, MultiContactDetail detail) {
  std::string m = "phase " + std::to_string(phase) + " LCP: " + to_string(res.status) + " after " +
                  std::to_string(res.iterations) + " Lemke pivots";
  switch (detail) {
    case MultiContactDetail::infeasible:
      m += ", also with q relaxed by its rounding level (secondary ray; the Delassus matrix is "
           "PSD, so no impulses >= 0 make every closed contact non-approaching: the contacts "
           "are incompatible)";
      break;
    case MultiContactDetail::ill_conditioned:
      m += ", also with q relaxed by its rounding level, although the exact problem is "
           "feasible (" +
           std::string(phase == 1 ? "fixed constraints: v = 0 is admissible"
                                  : "the Mayer phase starts from the admissible u") +
           "): the Delassus matrix is singular at working precision (nearly opposed contact "
           "normals), so the impact is ill-posed in double";
      break;
    case MultiContactDetail::lcp_did_not_converge:
      m += " (iteration limit reached)";
      break;
    case MultiContactDetail::lcp_inaccurate: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3g", res.residual);
      m += std::string(" (validated natural residual ") + buf + " above tolerance)";
    } break;
    default:
      break;
  }
  return m;
}

// returns the LCP solution of one phase; on a secondary ray the LCP is solved again with q
// relaxed by tau (its rounding level), and relaxed reports whether that retry was used
LcpResult solve_phase(const MatrixXd& d, const VectorXd& q, const VectorXd& tau, bool& relaxed) {
  relaxed = false;
  LcpResult res = solve_lcp(d, q);
  if (res.status != LcpStatus::ray_termination) return res;
  LcpResult retry = solve_lcp(d, q + tau);
  retry.iterations += res.iterations;
  if (retry.status == LcpStatus::solved) {
    relaxed = true;
    retry.w = d * retry.z + q;
  }
  return retry;
}

// returns the rows of x selected by idx
VectorXd gather(const VectorXd& x, const std::vector<Index>& idx) {
  VectorXd out(static_cast<Index>(idx.size()));
  for (std::size_t a = 0; a < idx.size(); ++a) out(static_cast<Index>(a)) = x(idx[a]);
  return out;
}

// returns a p-vector with x scattered into the rows idx, zero elsewhere
VectorXd scatter(const VectorXd& x, const std::vector<Index>& idx, Index p) {
  VectorXd out = VectorXd::Zero(p);
  for (std::size_t a = 0; a < idx.size(); ++a) out(idx[a]) = x(static_cast<Index>(a));
  return out;
}

}  // namespace

// returns a short lowercase name of the detail
const char* to_string(MultiContactDetail detail) noexcept {
  switch (detail) {
    case MultiContactDetail::none:
      return "none";
    case MultiContactDetail::non_positive_mass:
      return "non_positive_mass";
    case MultiContactDetail::bilateral_inconsistent:
      return "bilateral_inconsistent";
    case MultiContactDetail::unstrikeable_contact:
      return "unstrikeable_contact";
    case MultiContactDetail::infeasible:
      return "infeasible";
    case MultiContactDetail::lcp_did_not_converge:
      return "lcp_did_not_converge";
    case MultiContactDetail::lcp_inaccurate:
      return "lcp_inaccurate";
    case MultiContactDetail::non_finite_result:
      return "non_finite_result";
    case MultiContactDetail::ill_conditioned:
      return "ill_conditioned";
  }
  return "unknown";
}

namespace {

// The bilateral step in M^1/2 coordinates y = M^1/2 v: the rank of J = C M^-1/2, an orthonormal
// basis Q2 of null J and the correction dy = J^+ (C v0 + c), with y_free = y0 - dy.
struct BilateralStep {
  Index rank = 0;
  MatrixXd Q2;                                           // orthonormal basis of null J
  VectorXd dy;                                           // J^+ (C v0 + c)
  Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod;  // of J^T / j_max (kappa reuses it)
  double j_max = 0;
};

// Factors J^T once, scaled by 1 / max |J_ai| (range, rank and least-squares solutions up to that
// factor are unchanged) so that squares of its entries cannot overflow.
BilateralStep bilateral_step(const MatrixXd& C, const VectorXd& c, const VectorXd& v0,
                             const VectorXd& inv_sqrt_m) {
  const Index n = v0.size(), r = c.size();
  BilateralStep s;
  s.Q2 = MatrixXd::Identity(n, n);
  s.dy = VectorXd::Zero(n);
  if (r == 0) return s;
  MatrixXd jt = inv_sqrt_m.asDiagonal() * C.transpose();
  s.j_max = jt.cwiseAbs().maxCoeff();
  if (!(s.j_max > 0)) return s;
  jt /= s.j_max;
  s.cod.setThreshold(rank_tolerance(n, r));
  s.cod.compute(jt);
  s.rank = s.cod.rank();
  const MatrixXd Q = s.cod.householderQ();
  s.Q2 = Q.rightCols(n - s.rank);
  const VectorXd r0 = C * v0 + c;
  // J^+ = (jt^+)^T / j_max, and jt^+ r0-like solves are minimum-norm least squares.
  const MatrixXd jt_pinv = s.cod.pseudoInverse();  // r x n
  s.dy = jt_pinv.transpose() * r0 / s.j_max;
  return s;
}

// Redundant bilateral rows with conflicting offsets leave a residual above rounding in
// C u_free + c: returns the first such row, or -1 when all rows hold.
Index inconsistent_bilateral_row(const MatrixXd& C, const VectorXd& c, const VectorXd& inv_sqrt_m,
                                 const VectorXd& y_free, const VectorXd& u_free) {
  const Index n = u_free.size(), r = c.size();
  if (r == 0) return -1;
  const VectorXd res = C * u_free + c;
  const double tol = rounding_tolerance(n, r);
  const double y_norm = y_free.norm();
  for (Index a = 0; a < r; ++a) {
    const double scale =
        (C.row(a).cwiseProduct(inv_sqrt_m.transpose())).norm() * y_norm + std::abs(c(a));
    if (!(std::abs(res(a)) <= tol * scale)) return a;
  }
  return -1;
}

// The contacts a phase's LCP sees (active: the normal has a component outside span C) and
// those in span C, which no impulse can reach.
struct ContactSplit {
  std::vector<bool> in_span;
  std::vector<Index> active;
  Index unstrikeable = -1;  // a contact in span C that approaches (the first), or -1
};

// Splits by the tangent share |T_j|^2 / |E_j|^2; a contact in span C that approaches beyond
// the rounding level of q1 makes the impact impossible (reported in unstrikeable).
ContactSplit split_contacts(const MatrixXd& E, const MatrixXd& T, const VectorXd& q1,
                            const VectorXd& b0, double y_scale, Index r) {
  const Index n = E.cols(), p = E.rows();
  ContactSplit split;
  split.in_span.assign(static_cast<std::size_t>(p), false);
  const double tol_span = span_tolerance(n);
  const double tol_span_q = rounding_tolerance(n, r);
  for (Index j = 0; j < p; ++j) {
    const double e2 = E.row(j).squaredNorm();
    const double t2 = T.row(j).squaredNorm();
    if (e2 > 0 && t2 > tol_span * e2) {
      split.active.push_back(j);
      continue;
    }
    split.in_span[static_cast<std::size_t>(j)] = true;
    const double scale = std::sqrt(e2) * y_scale + std::abs(b0(j));
    if (q1(j) < -tol_span_q * scale) {
      split.unstrikeable = j;
      return split;
    }
  }
  return split;
}

// The LCP matrices are the Delassus block of the active contacts only.
MatrixXd active_block(const MatrixXd& D, const std::vector<Index>& active) {
  const Index pa = static_cast<Index>(active.size());
  MatrixXd Da(pa, pa);
  for (Index a = 0; a < pa; ++a) {
    for (Index b = 0; b < pa; ++b) {
      Da(a, b) = D(active[static_cast<std::size_t>(a)], active[static_cast<std::size_t>(b)]);
    }
  }
  return Da;
}

// Everything both LCP phases share: the Delassus block, the contacts' rows and the scales of
// their rounding levels.
struct PhaseData {
  const MatrixXd& E;   // contacts in y coordinates, p x n
  const MatrixXd& D;   // Delassus matrix, p x p
  const MatrixXd& Da;  // its active block
  const std::vector<Index>& active;
  const VectorXd& q1;  // B u_free + b0
  const VectorXd& b0;
  double y_scale;  // |y0| + |dy|
  double tol_q;    // rounding_tolerance(n, r)
};

// Rounding level of q1: rounding_tolerance times |E_j| (|y0| + |dy|) + |b0_j|. Used only to
// retry an LCP that ended on a ray (e.g. a ball pinned between opposite walls: q is then
// consistent with D only up to rounding).
VectorXd phase1_tolerances(const PhaseData& d) {
  const Index pa = static_cast<Index>(d.active.size());
  VectorXd tau1(pa);
  for (Index a = 0; a < pa; ++a) {
    const Index j = d.active[static_cast<std::size_t>(a)];
    tau1(a) = d.tol_q * (d.E.row(j).norm() * d.y_scale + std::abs(d.b0(j)));
  }
  return tau1;
}

// Phase 2 (Mayer). q2 = B w + b0 is first formed through the impulses, q1 + D (Lambda1 +
// e .* Lambda1): consistent with the computed D and exact in relative terms for tiny
// approaches (rounding ~ eps (|E_j| |y0| + |b0_j| + |D| |Lambda|)). If that LCP fails, it is
// formed directly, E w_y + b0 (rounding ~ eps (|E_j| |w_y| + |b0_j|)), which is better when large
// impulses cancel (contacts jamming the body: Lambda1 with a large component in null D).
LcpResult solve_mayer_phase(const PhaseData& d, const VectorXd& lambda_sum, const VectorXd& w_y,
                            bool& relaxed) {
  const Index p = d.q1.size(), pa = static_cast<Index>(d.active.size());
  // rounding bound of q1 + D Lambda: that of q1 (as in phase 1) plus eps |D| |Lambda|
  VectorXd bound_impulse = d.D.cwiseAbs() * lambda_sum.cwiseAbs();
  for (Index j = 0; j < p; ++j) {
    bound_impulse(j) += d.E.row(j).norm() * d.y_scale + std::abs(d.b0(j));
  }
  VectorXd tau2(pa), tau2_direct(pa);
  for (Index a = 0; a < pa; ++a) {
    const Index j = d.active[static_cast<std::size_t>(a)];
    tau2(a) = d.tol_q * bound_impulse(j);
    tau2_direct(a) =
        d.tol_q * (d.E.row(j).norm() * w_y.norm() + std::abs(d.b0(j)) + bound_impulse(j));
  }
  LcpResult lcp2 =
      solve_phase(d.Da, gather(VectorXd(d.q1 + d.D * lambda_sum), d.active), tau2, relaxed);
  if (lcp2.status == LcpStatus::solved) return lcp2;
  bool relaxed_direct = false;
  LcpResult direct =
      solve_phase(d.Da, gather(VectorXd(d.E * w_y + d.b0), d.active), tau2_direct, relaxed_direct);
  if (direct.status == LcpStatus::solved) {
    direct.iterations += lcp2.iterations;
    relaxed = relaxed_direct;
    return direct;
  }
  lcp2.iterations += direct.iterations;
  return lcp2;
}

// The velocities before the impact, for the results that leave them unchanged.
struct Before {
  const VectorXd& v0;
  const VectorXd& masses;
  const VectorXd& gamma0;
  Index r;
};

// The degenerate result of a failed phase; a secondary ray where the exact problem is known
// feasible (phase 2, or fixed constraints) is ill-conditioning, not infeasibility.
MultiContactImpact failed_phase(const Before& before, const LcpResult& lcp, int phase,
                                int iterations_before, bool fixed_constraints) {
  MultiContactDetail detail = lcp_detail(lcp.status);
  if (detail == MultiContactDetail::infeasible && (phase == 2 || fixed_constraints)) {
    detail = MultiContactDetail::ill_conditioned;
  }
  MultiContactImpact out = degenerate(detail, lcp_message(lcp, phase, detail), phase, before.v0,
                                      before.masses, before.gamma0, before.r);
  out.iterations = iterations_before + lcp.iterations;
  out.iterations_phase1 = phase == 1 ? lcp.iterations : iterations_before;
  out.iterations_phase2 = phase == 2 ? lcp.iterations : 0;
  out.lcp_residual = lcp.residual;
  out.solver_failure = true;
  return out;
}

// The two phases' results in y coordinates, as the result is assembled from them.
struct PhaseResults {
  LcpResult lcp1, lcp2;
  bool relaxed1 = false, relaxed2 = false;
  VectorXd lambda1, released, lambda2;
  VectorXd u_y, w_y, vp_y;  // after phase 1, after the release, after phase 2
};

// Fills the impact from the phases: velocities back in v coordinates, the bilateral impulse
// kappa (J^T kappa = M^1/2 (v+ - v0) - E^T Lambda_total, minimum-norm least squares), which
// contacts carried an impulse, the energies and the solver's counts.
MultiContactImpact assemble_impact(const PhaseResults& ph, const BilateralStep& bil,
                                   const ContactSplit& split, const MatrixXd& B, const VectorXd& b0,
                                   const MatrixXd& E, const MatrixXd& D, const VectorXd& inv_sqrt_m,
                                   const VectorXd& y0, const Before& before) {
  const Index p = b0.size(), r = before.r;
  MultiContactImpact out;
  out.status = ImpactStatus::ok;
  out.bilateral_rank = bil.rank;
  out.velocities_after = inv_sqrt_m.cwiseProduct(ph.vp_y);
  out.u = inv_sqrt_m.cwiseProduct(ph.u_y);
  out.w = inv_sqrt_m.cwiseProduct(ph.w_y);
  out.lambda_phase1 = ph.lambda1;
  out.lambda_phase2 = ph.lambda2;
  out.lambda_total = ph.lambda1 + ph.released + ph.lambda2;
  out.kappa = VectorXd::Zero(r);
  if (r > 0 && bil.j_max > 0) {
    const VectorXd rhs = (ph.vp_y - y0) - E.transpose() * out.lambda_total;
    out.kappa = bil.cod.solve(rhs) / bil.j_max;
  }
  out.in_bilateral_span = split.in_span;
  out.carried_impulse.assign(static_cast<std::size_t>(p), false);
  const double carried_scale = carried_tolerance(p) * (y0.norm() + ph.vp_y.norm());
  for (Index j = 0; j < p; ++j) {
    out.carried_impulse[static_cast<std::size_t>(j)] =
        !split.in_span[static_cast<std::size_t>(j)] &&
        out.lambda_total(j) * std::sqrt(D(j, j)) > carried_scale;
  }
  out.gamma_before = before.gamma0;
  out.gamma_after = B * out.velocities_after + b0;
  out.energy_before = kinetic_energy(before.masses, before.v0);
  out.energy_phase1 = kinetic_energy(before.masses, out.u);
  out.energy_release = kinetic_energy(before.masses, out.w);
  out.energy_after = kinetic_energy(before.masses, out.velocities_after);
  out.iterations_phase1 = ph.lcp1.iterations;
  out.iterations_phase2 = ph.lcp2.iterations;
  out.iterations = ph.lcp1.iterations + ph.lcp2.iterations;
  out.lcp_residual = std::max(ph.lcp1.residual, ph.lcp2.residual);
  out.relaxed_phase1 = ph.relaxed1;
  out.relaxed_phase2 = ph.relaxed2;
  return out;
}

// Any NaN or overflow in the results makes the whole impact degenerate.
bool finite_impact(const MultiContactImpact& out) {
  return out.velocities_after.allFinite() && out.u.allFinite() && out.w.allFinite() &&
         out.lambda_total.allFinite() && out.kappa.allFinite() && out.gamma_after.allFinite() &&
         std::isfinite(out.energy_after) && std::isfinite(out.energy_release);
}

// The public entry point throws on misuse (shapes), unlike the statuses for bad values.
void check_shapes(const MatrixXd& C, const VectorXd& c, const MatrixXd& B, const VectorXd& b0,
                  const VectorXd& masses, const VectorXd& v0, const VectorXd& restitution) {
  const Index n = v0.size(), r = c.size(), p = b0.size();
  if (C.rows() != r || C.cols() != n || B.rows() != p || B.cols() != n || masses.size() != n ||
      restitution.size() != p) {
    throw std::invalid_argument(
        "impactgen::multi_contact_impact: C must be c.size() x n, B b0.size() x n, masses n "
        "and restitution b0.size() entries (n = v0.size())");
  }
}

}  // namespace

// returns the two-phase impact with per-contact restitution (see multi_contact.hpp)
MultiContactImpact multi_contact_impact(const MatrixXd& C_in, const VectorXd& c,
                                        const MatrixXd& B_in, const VectorXd& b0,
                                        const VectorXd& masses, const VectorXd& v0,
                                        const VectorXd& restitution) {
  const Index n = v0.size(), r = c.size(), p = b0.size();
  // An empty C or B may be given as 0 x 0.
  const MatrixXd C = (C_in.rows() == 0 && r == 0) ? MatrixXd(0, n) : C_in;
  const MatrixXd B = (B_in.rows() == 0 && p == 0) ? MatrixXd(0, n) : B_in;
  check_shapes(C, c, B, b0, masses, v0, restitution);
  if (!(C.allFinite() && c.allFinite() && B.allFinite() && b0.allFinite() && masses.allFinite() &&
        v0.allFinite() && restitution.allFinite())) {
    return unchanged(ImpactStatus::non_finite_input, v0, masses, B * v0 + b0, r);
  }
  if ((restitution.array() < 0).any() || (restitution.array() > 1).any()) {
    throw std::invalid_argument("impactgen::multi_contact_impact: restitution must lie in [0, 1]");
  }
  const VectorXd gamma0 = B * v0 + b0;
  const Before before{v0, masses, gamma0, r};
  if (!(masses.array() > 0).all()) {
    return degenerate(MultiContactDetail::non_positive_mass, "a mass is <= 0", 0, v0, masses,
                      gamma0, r);
  }
  if ((gamma0.array() >= 0).all()) {
    return unchanged(ImpactStatus::not_approaching, v0, masses, gamma0, r);
  }

  const VectorXd inv_sqrt_m = masses.cwiseSqrt().cwiseInverse();
  const VectorXd y0 = masses.cwiseSqrt().cwiseProduct(v0);
  const MatrixXd E = B * inv_sqrt_m.asDiagonal();  // contacts, p x n
  const BilateralStep bil = bilateral_step(C, c, v0, inv_sqrt_m);
  const VectorXd y_free = y0 - bil.dy;
  const VectorXd u_free = inv_sqrt_m.cwiseProduct(y_free);
  if (const Index a = inconsistent_bilateral_row(C, c, inv_sqrt_m, y_free, u_free); a >= 0) {
    return degenerate(MultiContactDetail::bilateral_inconsistent,
                      "bilateral row " + std::to_string(a) +
                          " cannot be satisfied together with the others (redundant rows "
                          "with conflicting offsets c)",
                      0, v0, masses, gamma0, r);
  }

  // Contacts: tangent components T = E Q2, Delassus D = T T^T.
  const MatrixXd T = E * bil.Q2;
  MatrixXd D = T * T.transpose();
  D = 0.5 * (D + D.transpose()).eval();
  const VectorXd q1 = gamma0 - E * bil.dy;  // B u_free + b0 without cancellation
  const double y_scale = y0.norm() + bil.dy.norm();
  const ContactSplit split = split_contacts(E, T, q1, b0, y_scale, r);
  if (split.unstrikeable >= 0) {
    return degenerate(MultiContactDetail::unstrikeable_contact,
                      "contact " + std::to_string(split.unstrikeable) +
                          " is approaching but its normal lies in the span of the bilateral "
                          "rows: no impulse can stop it",
                      0, v0, masses, gamma0, r);
  }
  if (!(y0.allFinite() && E.allFinite() && D.allFinite() && q1.allFinite() && bil.dy.allFinite())) {
    return degenerate(MultiContactDetail::non_finite_result,
                      "an intermediate overflowed (inputs too large for double)", 0, v0, masses,
                      gamma0, r);
  }
  const MatrixXd Da = active_block(D, split.active);
  const PhaseData data{E, D, Da, split.active, q1, b0, y_scale, rounding_tolerance(n, r)};
  // returns the y-coordinate velocity change M^1/2 P B^T lambda = Q2 T^T lambda
  auto kick = [&](const VectorXd& lambda) -> VectorXd { return bil.Q2 * (T.transpose() * lambda); };
  const bool fixed_constraints = (c.array() == 0).all() && (b0.array() == 0).all();

  // Phase 1: inelastic; then the release w = u + kick(e .* Lambda1); then phase 2.
  PhaseResults ph;
  ph.lcp1 = solve_phase(Da, gather(q1, split.active), phase1_tolerances(data), ph.relaxed1);
  if (ph.lcp1.status != LcpStatus::solved) {
    return failed_phase(before, ph.lcp1, 1, 0, fixed_constraints);
  }
  ph.lambda1 = scatter(ph.lcp1.z, split.active, p);
  ph.u_y = y_free + kick(ph.lambda1);
  ph.released = restitution.cwiseProduct(ph.lambda1);
  ph.w_y = ph.u_y + kick(ph.released);
  ph.lcp2 = solve_mayer_phase(data, ph.lambda1 + ph.released, ph.w_y, ph.relaxed2);
  if (ph.lcp2.status != LcpStatus::solved) {
    return failed_phase(before, ph.lcp2, 2, ph.lcp1.iterations, fixed_constraints);
  }
  ph.lambda2 = scatter(ph.lcp2.z, split.active, p);
  ph.vp_y = ph.w_y + kick(ph.lambda2);

  MultiContactImpact out = assemble_impact(ph, bil, split, B, b0, E, D, inv_sqrt_m, y0, before);
  if (!finite_impact(out)) {
    MultiContactImpact bad = degenerate(MultiContactDetail::non_finite_result,
                                        "an intermediate overflowed (inputs too large for double)",
                                        0, v0, masses, gamma0, r);
    bad.iterations = out.iterations;
    return bad;
  }
  return out;
}

// returns the two-phase impact with one restitution coefficient for every contact
MultiContactImpact multi_contact_impact(const MatrixXd& C, const VectorXd& c, const MatrixXd& B,
                                        const VectorXd& b0, const VectorXd& masses,
                                        const VectorXd& v0, double restitution) {
  return multi_contact_impact(C, c, B, b0, masses, v0, VectorXd::Constant(b0.size(), restitution));
}

}  // namespace impactgen
