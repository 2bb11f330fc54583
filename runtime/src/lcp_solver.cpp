// @file lcp_solver.cpp: Lemke's method with lexicographic pivoting, validation and polish.
#include "impactgen/lcp_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace impactgen {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Refactor the basis inverse from scratch (FullPivLU) after every pivot for p <= 16, otherwise
// after every 8 Gauss-Jordan updates (cost O(p^3) per refactorisation).
constexpr Eigen::Index kRefactorAlways = 16;
constexpr int kRefactorPeriod = 8;

// Ties in the lexicographic ratio test: two ratios are equal when they differ by at most
// kTieFactor eps max(1, |a|, |b|). The scaled data are O(1), so this is a rounding-level band
// (rounding in xB and B^-1 after a few pivots is a small multiple of eps).
constexpr double kTieFactor = 64;

// Tableau of Lemke's method on the scaled problem. Variables: w_i = i, z_i = p + i, z0 = 2p.
class Lemke {
 public:
  // builds the initial basis (all w basic, B = I)
  Lemke(const MatrixXd& ms, const VectorXd& qs)
      : ms_(ms), qs_(qs), p_(qs.size()), basis_(static_cast<std::size_t>(qs.size())) {
    for (Index i = 0; i < p_; ++i) basis_[static_cast<std::size_t>(i)] = i;
    binv_ = MatrixXd::Identity(p_, p_);
    xb_ = qs_;
  }

  // returns the column of [I, -Ms, -d] belonging to variable var
  VectorXd column(Index var) const {
    if (var < p_) return VectorXd::Unit(p_, var);
    if (var < 2 * p_) return -ms_.col(var - p_);
    return -VectorXd::Ones(p_);
  }

  // returns the complementary variable of var (w_i <-> z_i)
  Index complement(Index var) const { return var < p_ ? var + p_ : var - p_; }

  // returns the index of the artificial variable z0
  Index z0() const { return 2 * p_; }

  // returns the variable basic in row r
  Index basic(Index r) const { return basis_[static_cast<std::size_t>(r)]; }

  // returns B^-1 times the column of variable var
  VectorXd entering_column(Index var) const { return binv_ * column(var); }

  // returns the leaving row by the lexicographic minimum-ratio rule, or -1 (ray). With
  // initial = true the rule of the first pivot (z0 entering, divisor -col_i = d_i for every
  // row) is used; otherwise rows with col_i > pivot_tol max(1, |col|) are candidates. Ratios
  // within their rounding uncertainty of the minimum tie (see ratio_uncertainty); z0 leaves
  // whenever it is among the tied rows, other ties are broken lexicographically on B^-1.
  Index choose_row(const VectorXd& col, double pivot_tol, bool initial) const {
    std::vector<Index> rows;
    VectorXd div(p_);
    const double col_max = std::max(1.0, col.cwiseAbs().maxCoeff());
    for (Index i = 0; i < p_; ++i) {
      div(i) = initial ? -col(i) : col(i);
      // a pivot must exceed the tolerance and its own rounding level eps |B^-1_i|_1 |a|
      // (|a| <= 1 for the scaled data): smaller entries are noise of a near-singular basis
      const double noise = kTieFactor * kEps * binv_.row(i).lpNorm<1>();
      if (initial ? div(i) > 0 : div(i) > std::max(pivot_tol * col_max, noise)) rows.push_back(i);
    }
    if (rows.empty()) return -1;
    // first component: xB_i / div_i, with rounding uncertainties
    Index best = rows.front();
    for (Index i : rows) {
      if (xb_(i) / div(i) < xb_(best) / div(best)) best = i;
    }
    const double best_ratio = xb_(best) / div(best);
    const double best_unc = ratio_uncertainty(best, best_ratio, div(best));
    std::vector<Index> ties;
    for (Index i : rows) {
      const double ratio = xb_(i) / div(i);
      if (ratio - best_ratio <= best_unc + ratio_uncertainty(i, ratio, div(i))) ties.push_back(i);
    }
    if (!initial) {
      for (Index i : ties) {
        if (basic(i) == z0()) return i;
      }
    }
    for (Index k = 0; k < p_ && ties.size() > 1; ++k) {
      ties = min_band(ties, [&](Index i) { return binv_(i, k) / div(i); });
    }
    return ties.front();
  }

  // pivots variable var (with B^-1 column col) into row r
  void pivot(Index r, Index var, const VectorXd& col) {
    const double piv = col(r);
    binv_.row(r) /= piv;
    xb_(r) /= piv;
    for (Index i = 0; i < p_; ++i) {
      if (i == r || col(i) == 0) continue;
      binv_.row(i) -= col(i) * binv_.row(r);
      xb_(i) -= col(i) * xb_(r);
    }
    basis_[static_cast<std::size_t>(r)] = var;
    if (p_ <= kRefactorAlways || ++updates_ % kRefactorPeriod == 0) refactor();
  }

  // returns whether z0 is basic at its rounding level eps |B^-1_r|_1 (|qs| = 1): the current
  // almost-complementary basis is then a solution (degenerate termination)
  bool z0_at_zero() const {
    for (Index r = 0; r < p_; ++r) {
      if (basic(r) == z0()) {
        return xb_(r) <= kTieFactor * kEps * std::max(1.0, binv_.row(r).lpNorm<1>());
      }
    }
    return false;
  }

  // returns the z part of the current basic solution (z0 and w dropped)
  VectorXd z() const {
    VectorXd z = VectorXd::Zero(p_);
    for (Index r = 0; r < p_; ++r) {
      const Index var = basic(r);
      if (var >= p_ && var < 2 * p_) z(var - p_) = xb_(r);
    }
    return z;
  }

 private:
  // returns the rounding uncertainty of the ratio xB_i / div_i: xB_i and col_i = (B^-1 a)_i
  // carry errors ~ eps |B^-1_i|_1 (|qs| + |ratio| |a|) with |qs|_inf = 1 and |a|_inf <= 1 for
  // the scaled data, so the ratio is uncertain by that over div_i (times kTieFactor), and by
  // at least the plain band kTieFactor eps max(1, |ratio|). Near-singular bases (singular D:
  // duplicated or jammed contacts) give tiny col_i whose ratios are ties in exact arithmetic.
  double ratio_uncertainty(Index i, double ratio, double div) const {
    const double band = kTieFactor * kEps * std::max(1.0, std::abs(ratio));
    const double rounding =
        kTieFactor * kEps * binv_.row(i).lpNorm<1>() * (1.0 + std::abs(ratio)) / div;
    return std::max(band, rounding);
  }

  // returns the candidates whose value lies within the tie band of the smallest value
  template <typename F>
  std::vector<Index> min_band(const std::vector<Index>& rows, F value) const {
    double best = std::numeric_limits<double>::infinity();
    for (Index i : rows) best = std::min(best, value(i));
    std::vector<Index> out;
    for (Index i : rows) {
      const double v = value(i);
      if (v - best <= kTieFactor * kEps * std::max({1.0, std::abs(v), std::abs(best)})) {
        out.push_back(i);
      }
    }
    return out;
  }

  // recomputes B^-1 and xB from the basis columns (kept as is if numerically singular)
  void refactor() {
    MatrixXd basis_matrix(p_, p_);
    for (Index r = 0; r < p_; ++r) basis_matrix.col(r) = column(basic(r));
    const Eigen::FullPivLU<MatrixXd> lu(basis_matrix);
    if (!lu.isInvertible()) return;
    binv_ = lu.inverse();
    xb_ = binv_ * qs_;
  }

  const MatrixXd& ms_;
  const VectorXd& qs_;
  Index p_;
  std::vector<Index> basis_;
  MatrixXd binv_;
  VectorXd xb_;
  int updates_ = 0;
};

// returns |min(z, w)|_inf / max(1, |z|_inf) with w = m z + q (the scaled natural residual)
double natural_residual(const MatrixXd& m, const VectorXd& q, const VectorXd& z) {
  if (z.size() == 0) return 0;
  const VectorXd w = m * z + q;
  const double res = z.cwiseMin(w).cwiseAbs().maxCoeff();
  return res / std::max(1.0, z.cwiseAbs().maxCoeff());
}

// Rows outside the active set whose scaled w_i is at most kTightFactor max(1, |zs|) are also
// "tight" (w_i = 0 in exact arithmetic, as when several contacts pin a body) for the second
// refinement: their residual is then minimised too instead of being left to rounding
// amplified by an ill-conditioned active block. sqrt(eps): far above rounding, far below
// meaningful positive gaps in scaled units; a refinement is kept only if it lowers the
// residual, so this heuristic cannot make a result worse.
constexpr double kTightFactor = 1.4901161193847656e-08;  // sqrt(eps)

// returns the active-set refinement of z: on the columns S = {i : z_i > max(w_i, 0)}, the
// minimum-norm least-squares solution of Ms_RS z_S = -qs_R with rows R = S (tight = false) or
// R = S and the tight rows (tight = true); zero outside S
VectorXd polish_solution(const MatrixXd& ms, const VectorXd& qs, const VectorXd& z, bool tight) {
  const Index p = qs.size();
  const VectorXd w = ms * z + qs;
  const double tight_level = kTightFactor * std::max(1.0, z.cwiseAbs().maxCoeff());
  std::vector<Index> cols, rows;
  for (Index i = 0; i < p; ++i) {
    if (z(i) > 0 && z(i) > w(i)) {
      cols.push_back(i);
      rows.push_back(i);
    } else if (tight && w(i) <= tight_level) {
      rows.push_back(i);
    }
  }
  VectorXd out = VectorXd::Zero(p);
  if (cols.empty()) return out;
  const Index nc = static_cast<Index>(cols.size()), nr = static_cast<Index>(rows.size());
  MatrixXd a(nr, nc);
  VectorXd rhs(nr);
  for (Index i = 0; i < nr; ++i) {
    rhs(i) = -qs(rows[static_cast<std::size_t>(i)]);
    for (Index j = 0; j < nc; ++j) {
      a(i, j) = ms(rows[static_cast<std::size_t>(i)], cols[static_cast<std::size_t>(j)]);
    }
  }
  Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod;
  cod.setThreshold(16.0 * static_cast<double>(p + 1) * kEps);
  cod.compute(a);
  const VectorXd zs = cod.solve(rhs);
  for (Index j = 0; j < nc; ++j) out(cols[static_cast<std::size_t>(j)]) = zs(j);
  return out;
}

}  // namespace

// returns a short lowercase name of the status
const char* to_string(LcpStatus status) noexcept {
  switch (status) {
    case LcpStatus::solved:
      return "solved";
    case LcpStatus::ray_termination:
      return "ray_termination";
    case LcpStatus::iteration_limit:
      return "iteration_limit";
    case LcpStatus::inaccurate:
      return "inaccurate";
    case LcpStatus::non_finite_input:
      return "non_finite_input";
  }
  return "unknown";
}

// returns the solution of LCP(M, q) by Lemke's method (see lcp_solver.hpp)
LcpResult solve_lcp(const MatrixXd& M, const VectorXd& q, const LcpOptions& options) {
  const Index p = q.size();
  if (M.rows() != p || M.cols() != p) {
    throw std::invalid_argument("impactgen::solve_lcp: M must be square with q.size() rows");
  }
  LcpResult r;
  r.z = VectorXd::Zero(p);
  r.w = q;
  if (!M.allFinite() || !q.allFinite()) {
    r.status = LcpStatus::non_finite_input;
    return r;
  }
  if (p == 0 || (q.array() >= 0).all()) {
    r.status = LcpStatus::solved;
    return r;
  }
  const double pp1 = static_cast<double>(p + 1);
  const int max_iterations =
      options.max_iterations > 0 ? options.max_iterations : 50 * static_cast<int>(p + 1);
  const double pivot_tol =
      options.pivot_tolerance > 0 ? options.pivot_tolerance : 16.0 * pp1 * kEps;
  const double residual_tol =
      options.residual_tolerance > 0 ? options.residual_tolerance : 256.0 * pp1 * kEps;

  // Scaling: unit diagonal and max |qs| = 1.
  VectorXd s(p);
  for (Index i = 0; i < p; ++i) s(i) = M(i, i) > 0 ? 1.0 / std::sqrt(M(i, i)) : 1.0;
  const MatrixXd ms = s.asDiagonal() * M * s.asDiagonal();
  VectorXd qs = s.cwiseProduct(q);
  const double sigma = qs.cwiseAbs().maxCoeff();
  qs /= sigma;
  if (!ms.allFinite() || !qs.allFinite()) {  // overflow in the scaling
    r.status = LcpStatus::inaccurate;
    r.residual = std::numeric_limits<double>::infinity();
    return r;
  }

  Lemke lemke(ms, qs);
  LcpStatus status = LcpStatus::solved;
  {
    const Index z0 = lemke.z0();
    VectorXd col = lemke.entering_column(z0);
    const Index r0 = lemke.choose_row(col, pivot_tol, true);
    Index leaving = lemke.basic(r0);
    lemke.pivot(r0, z0, col);
    r.iterations = 1;
    Index entering = lemke.complement(leaving);
    while (true) {
      if (r.iterations >= max_iterations) {
        status = LcpStatus::iteration_limit;
        break;
      }
      col = lemke.entering_column(entering);
      const Index row = lemke.choose_row(col, pivot_tol, false);
      if (row < 0) {
        status = LcpStatus::ray_termination;
        break;
      }
      leaving = lemke.basic(row);
      lemke.pivot(row, entering, col);
      ++r.iterations;
      if (leaving == z0 || lemke.z0_at_zero()) break;
      entering = lemke.complement(leaving);
    }
  }

  VectorXd zs = lemke.z();
  double residual = natural_residual(ms, qs, zs);
  if (status == LcpStatus::solved) {
    zs = zs.cwiseMax(0.0);
    residual = natural_residual(ms, qs, zs);
    if (options.polish) {
      const VectorXd start = zs;
      for (bool tight : {false, true}) {
        const VectorXd refined = polish_solution(ms, qs, start, tight).cwiseMax(0.0);
        const double refined_residual = natural_residual(ms, qs, refined);
        if (refined.allFinite() && refined_residual <= residual) {
          zs = refined;
          residual = refined_residual;
          r.polished = true;
        }
      }
    }
    if (!(residual <= residual_tol)) status = LcpStatus::inaccurate;
  }
  r.status = status;
  r.residual = residual;
  r.z = sigma * s.cwiseProduct(zs);
  r.w = M * r.z + q;
  if (!r.z.allFinite() || !r.w.allFinite()) {
    r.status = status == LcpStatus::solved ? LcpStatus::inaccurate : status;
  }
  return r;
}

}  // namespace impactgen
