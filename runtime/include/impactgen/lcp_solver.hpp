// @file lcp_solver.hpp: Lemke's complementary pivoting for the linear complementarity problem.
//
// LCP(M, q): find z >= 0 with w = M z + q >= 0 and z.w = 0 (M p x p, q p).
//
// Algorithm (solve_lcp):
//   1. trivial solution z = 0 when q >= 0 (no pivot).
//   2. symmetric diagonal scaling: Ms = S M S, qs = S q / sigma with S = diag(1 / sqrt(M_jj))
//      (1 where M_jj <= 0) and sigma = max |S q|; z = sigma S zs. The scaled problem has a unit
//      diagonal, |Ms_ij| <= 1 when M is PSD, and max |qs| = 1, so every tolerance below is
//      relative and the result does not depend on the units of q or of each row.
//   3. Lemke's algorithm on (Ms, qs) with the covering vector d = (1, ..., 1) and the
//      lexicographic minimum-ratio rule on the rows of [xB | B^-1] (no cycling on degenerate
//      problems, e.g. duplicated rows, ties in q, singular M). Floating-point safeguards:
//      - a pivot entry must exceed pivot_tolerance max(1, |col|) and its own rounding level
//        64 eps |B^-1_i|_1 (smaller entries are noise of a near-singular basis);
//      - ratios tie when they differ by less than their rounding uncertainties
//        (64 eps max(1, |ratio|), or 64 eps |B^-1_i|_1 (1 + |ratio|) / col_i if larger);
//      - the artificial variable z0 leaves whenever it is among the tied rows, and the method
//        also stops when z0 is basic at its rounding level (degenerate termination: the
//        almost-complementary basis is then a solution);
//      - the basis inverse is recomputed (FullPivLU) after every pivot for p <= 16, otherwise
//        updated by Gauss-Jordan pivots and recomputed every 8 pivots.
//   4. validation and polish: the natural residual |min(zs, ws)|_inf / max(1, |zs|_inf) on the
//      scaled problem (negative rounding-level z entries are clamped to 0 first); then two
//      refinements on the active columns S = {i : zs_i > max(ws_i, 0)}: the minimum-norm
//      least-squares solution (complete orthogonal decomposition) of Ms_RS zs_S = -qs_R with
//      rows R = S, and with R = S plus the rows with ws_i <= sqrt(eps) max(1, |zs|) ("tight"
//      rows: w_i = 0 in exact arithmetic, e.g. several contacts pinning a body, whose residual
//      an ill-conditioned active block would otherwise amplify). A refinement is kept only if
//      it does not increase the residual; w is finally recomputed from the unscaled M and q.
//
// For a positive semidefinite M (the Delassus matrices of impacts) Lemke's method terminates
// either with a solution or on a secondary ray, and in exact arithmetic a ray proves that the
// LCP is infeasible (no z >= 0 with M z + q >= 0). For symmetric PSD M the vector w (and M z) is
// unique over the solution set even when z is not (singular M): compare w, not z. Other matrix
// classes are accepted (e.g. P-matrices, copositive-plus) but a ray is then not a proof.
#pragma once

#include <Eigen/Dense>
#include <string>

namespace impactgen {

// Outcome of solve_lcp.
enum class LcpStatus : int {
  solved = 0,            // z, w satisfy the LCP within residual_tolerance
  ray_termination = 1,   // secondary ray: no solution (infeasible) when M is PSD
  iteration_limit = 2,   // max_iterations pivots without termination
  inaccurate = 3,        // terminated, but the validated residual exceeds residual_tolerance
  non_finite_input = 4,  // a NaN or Inf in M or q; z = 0, w = q
};

// returns a short lowercase name of the status ("solved", "ray_termination", ...)
const char* to_string(LcpStatus status) noexcept;

// Options of solve_lcp; a value <= 0 selects the default given in the comment.
struct LcpOptions {
  int max_iterations = 0;         // pivots allowed; default 50 (p + 1)
  double pivot_tolerance = 0;     // a ratio-test entry must exceed this times max(1, |col|)
                                  // (scaled data); default 16 (p + 1) eps
  double residual_tolerance = 0;  // accepted natural residual (scaled, see above); default
                                  // 256 (p + 1) eps
  bool polish = true;             // the active-set refinements of step 4
};

// Result of solve_lcp.
struct LcpResult {
  LcpStatus status = LcpStatus::non_finite_input;
  Eigen::VectorXd z;      // the solution (or the last iterate if not solved)
  Eigen::VectorXd w;      // M z + q, evaluated from the unscaled data
  int iterations = 0;     // pivots performed, the initial z0 pivot included
  double residual = 0;    // |min(zs, ws)|_inf / max(1, |zs|_inf) on the scaled problem
  bool polished = false;  // a refinement replaced the pivoting solution
};

// returns the solution of LCP(M, q) by Lemke's method with lexicographic degeneracy resolution,
// validated and polished (see the file comment); M must be square with q.size() rows, otherwise
// std::invalid_argument is thrown.
LcpResult solve_lcp(const Eigen::MatrixXd& M, const Eigen::VectorXd& q,
                    const LcpOptions& options = {});

}  // namespace impactgen
