// @file generic_impact.hpp: the generic numeric one-contact impact (Eigen, any size and scalar).
//
// Kirgetov's absolutely elastic impact on a system with n coordinates, masses m (M = diag(m)),
// k bilateral constraints with Jacobian G (k x n) and one closing contact with gradient b:
//
//   M (v - v0) + G^T lambda + mu b = 0,   G (v - v0) = 0,   b.v + off = -(b.v0 + off)
//
// (paper (1.3)-(1.12); off = dphi/dt for a moving contact, 0 otherwise). In closed form
// v = v0 + mu R with R = -P b, P = M^-1 - M^-1 G^T a^-1 G M^-1, a = G M^-1 G^T,
// mu = 2 gamma0 / sum_i m_i R_i^2, gamma0 = b.v0 + off, lambda = -mu a^-1 (G M^-1 b).
//
// Three independent routines:
//   generic_impact    backward stable: Householder QR of J^T = M^-1/2 G^T (error ~ cond(J) u)
//   two_phase_impact  the paper's Section 2 reading (inelastic phase + release), dense KKT + LU
//   kkt_impact        the whole impact as one dense KKT solve (LU), a baseline for benchmarks
//
// Status, in order of precedence (all three routines):
//   non_finite_input  a NaN or Inf in G, b, masses, v0, gamma_offset (or restitution)
//   degenerate        a mass <= 0
//   not_approaching   gamma0 = b.v0 + off >= 0: no impact, velocities_after = v0, mu = lambda = 0
//   degenerate        G rank deficient at working precision (redundant constraints, also k > n),
//                     or b (nearly) in the span of the bilateral normals (unstrikeable contact),
//                     or an intermediate overflowed (inputs beyond ~1e150 in double)
//   ok
// For any status other than ok, velocities_after holds v0 and the multipliers and mu are zero;
// they are not an impact. For finite input no output is NaN. Mismatched dynamic sizes throw
// std::invalid_argument.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "impactgen/impact_types.hpp"

namespace impactgen {

// ---------------------------------------------------------------------------------------------
// Degeneracy thresholds (u = unit roundoff = eps/2, eps = numeric_limits<Scalar>::epsilon()).

// QR path, redundant constraints: with column pivoting |R_00| >= ... >= |R_k-1,k-1|, and
// |R_k-1,k-1| / |R_00| estimates 1/cond(J). Householder QR is backward stable with a backward
// error ~ max(n, k) eps |J|, so a ratio at or below 8 max(n, k) eps means J is indistinguishable
// from a rank-deficient matrix at working precision (cond(J) >~ 5e14 / max(n, k) in double).
// Exactly or rounding-level dependent rows (a row a multiple or a combination of others, formed
// in floating point) give ratios up to ~0.7 max(n, k) eps in tests with n <= 12: the factor 8
// leaves a margin of about 10 over that.
template <typename Scalar>
Scalar rank_threshold(Eigen::Index n, Eigen::Index k) {
  return Scalar(8) * Scalar(std::max<Eigen::Index>({n, k, 1})) *
         std::numeric_limits<Scalar>::epsilon();
}

// QR path, unstrikeable contact: tangent_ratio = sum m R^2 / (b^T M^-1 b) = sin^2 of the angle
// between M^-1/2 b and range(J^T). Its computed value carries an absolute error ~ eps (a few
// unit roundoffs), so a ratio at or below n eps cannot be told apart from 0: the contact normal
// lies in the span of the bilateral normals at working precision (angle <~ sqrt(n eps), ~4e-8
// rad in double; the released impulse would be fixed only to ~ sqrt(eps) relative).
template <typename Scalar>
Scalar tangent_threshold(Eigen::Index n, Eigen::Index /*k*/) {
  return Scalar(std::max<Eigen::Index>(n, 1)) * std::numeric_limits<Scalar>::epsilon();
}

// KKT paths: the KKT matrix is first equilibrated symmetrically (M^-1/2 on the velocity block,
// unit J rows and unit M^-1/2 b), so its entries are O(1) and its eigenvalues are O(1) for a
// sound problem; its smallest singular value behaves like sigma_min([J^T c])^2 (the KKT form
// squares the conditioning). It is declared singular (degenerate) when the smallest FullPivLU
// pivot is at or below 16 (n + k + 1) eps times the largest. Exactly dependent rows, or b in
// the span of G, give ratios up to ~1.3 (n + k + 1) eps in tests with n <= 12 (a margin of
// ~10). Sound problems are flagged once cond([J^T c]) >~ 1e6..1e7 in double, much earlier than
// the QR path: the price of the KKT form, which is a reference and a baseline, not the
// recommended routine. (PartialPivLU was measured too: its pivots reveal rank less reliably,
// its rcond() returns ~0.1 on exactly singular KKT matrices, and its blocked kernel costs
// seconds of compile time per fixed size.)
template <typename Scalar>
Scalar kkt_threshold(Eigen::Index n, Eigen::Index k) {
  return Scalar(16) * Scalar(n + k + 1) * std::numeric_limits<Scalar>::epsilon();
}

// ---------------------------------------------------------------------------------------------
// Results.

// Result of generic_impact / kkt_impact.
template <typename Scalar, int N = Eigen::Dynamic, int K = Eigen::Dynamic>
struct GenericImpact {
  ImpactStatus status = ImpactStatus::degenerate;
  Eigen::Matrix<Scalar, N, 1> velocities_after;  // v = v0 + mu R (paper (1.3))
  Eigen::Matrix<Scalar, K, 1> multipliers;       // lambda (paper (1.12) sign)
  Scalar mu = Scalar(0);                         // impulse multiplier (paper (1.4)), < 0 if ok
  Scalar normal_velocity_before = Scalar(0);     // gamma0 = b.v0 + off
  Scalar normal_velocity_after = Scalar(0);      // b.v + off as computed (= -gamma0 if ok)
  // estimate of cond(J), J = G M^-1/2: |R_00| / |R_k-1,k-1| of the pivoted QR of J^T (a lower
  // estimate, within a small factor); 1 if k = 0, +inf if k > n or a pivot is 0. kkt_impact does
  // not factor J and leaves 0 ("not estimated"); 0 also when the status precedes the geometry
  // (non_finite_input, non-positive mass).
  Scalar cond_j = Scalar(0);
  // |P b|_M^2 / (b^T M^-1 b) = sin^2 of the angle between b and span(G) in the M^-1 metric;
  // 1 if k = 0 (and b != 0), 0 if not evaluated.
  Scalar tangent_ratio = Scalar(0);
};

// Result of two_phase_impact.
template <typename Scalar, int N = Eigen::Dynamic, int K = Eigen::Dynamic>
struct TwoPhaseImpact {
  ImpactStatus status = ImpactStatus::degenerate;
  Eigen::Matrix<Scalar, N, 1> velocities_inelastic;  // u: end of phase 1, b.u + off = 0
  Eigen::Matrix<Scalar, N, 1> velocities_after;      // v = v0 + (1 + e) (u - v0)
  Eigen::Matrix<Scalar, K, 1> phase1_multipliers;    // lambda of phase 1: M(u-v0)+G^T l+nu b=0
  Scalar phase1_mu = Scalar(0);                      // nu of phase 1 (= mu / 2 when e = 1)
  Eigen::Matrix<Scalar, K, 1> multipliers;           // whole impact: (1 + e) phase1_multipliers
  Scalar mu = Scalar(0);                             // whole impact: (1 + e) phase1_mu
  Scalar restitution = Scalar(1);                    // e
  Scalar normal_velocity_before = Scalar(0);         // gamma0 = b.v0 + off
  Scalar normal_velocity_inelastic = Scalar(0);      // b.u + off as computed (= 0 if ok)
  Scalar normal_velocity_after = Scalar(0);          // b.v + off as computed (= -e gamma0)
};

// ---------------------------------------------------------------------------------------------
// Implementation details shared by the three routines.
namespace detail {

template <typename Scalar, int N, int K>
void check_sizes(const Eigen::Matrix<Scalar, K, N>& G, const Eigen::Matrix<Scalar, N, 1>& b,
                 const Eigen::Matrix<Scalar, N, 1>& masses, const Eigen::Matrix<Scalar, N, 1>& v0) {
  const Eigen::Index n = b.size();
  if (G.cols() != n || masses.size() != n || v0.size() != n) {
    throw std::invalid_argument(
        "impactgen: G must have n = b.size() columns and masses, v0 must have n entries");
  }
}

template <typename Scalar, int N, int K>
bool inputs_finite(const Eigen::Matrix<Scalar, K, N>& G, const Eigen::Matrix<Scalar, N, 1>& b,
                   const Eigen::Matrix<Scalar, N, 1>& masses, const Eigen::Matrix<Scalar, N, 1>& v0,
                   Scalar gamma_offset) {
  return G.allFinite() && b.allFinite() && masses.allFinite() && v0.allFinite() &&
         std::isfinite(gamma_offset);
}

// a GenericImpact that is not an impact: v = v0, zero multipliers
template <typename Scalar, int N, int K>
GenericImpact<Scalar, N, K> unchanged(ImpactStatus status, const Eigen::Matrix<Scalar, N, 1>& v0,
                                      Eigen::Index k, Scalar gamma0) {
  GenericImpact<Scalar, N, K> r;
  r.status = status;
  r.velocities_after = v0;
  r.multipliers.setZero(k);
  r.mu = Scalar(0);
  r.normal_velocity_before = gamma0;
  r.normal_velocity_after = gamma0;
  return r;
}

template <typename Scalar, int N, int K>
TwoPhaseImpact<Scalar, N, K> unchanged_two_phase(ImpactStatus status,
                                                 const Eigen::Matrix<Scalar, N, 1>& v0,
                                                 Eigen::Index k, Scalar gamma0, Scalar e) {
  TwoPhaseImpact<Scalar, N, K> r;
  r.status = status;
  r.velocities_inelastic = v0;
  r.velocities_after = v0;
  r.phase1_multipliers.setZero(k);
  r.multipliers.setZero(k);
  r.restitution = e;
  r.normal_velocity_before = gamma0;
  r.normal_velocity_inelastic = gamma0;
  r.normal_velocity_after = gamma0;
  return r;
}

// y <- Q^T y (transpose) or Q y, Q = H_0 ... H_k-1 the Householder reflectors of a QR. One
// reflector at a time: HouseholderSequence's products also instantiate a blocked (GEMM) path
// that costs seconds of compile time per fixed size and nothing at run time for one vector.
template <typename QR, typename Vec>
void apply_householder(const QR& qr, Vec& y, bool transpose) {
  using Scalar = typename Vec::Scalar;
  const Eigen::Index n = y.size(), k = qr.hCoeffs().size();
  Scalar workspace;
  for (Eigen::Index j = 0; j < k; ++j) {
    const Eigen::Index i = transpose ? j : k - 1 - j;  // Q^T = H_k-1 ... H_0 (real H_i = H_i^T)
    y.tail(n - i).applyHouseholderOnTheLeft(qr.matrixQR().col(i).tail(n - i - 1), qr.hCoeffs()(i),
                                            &workspace);
  }
}

// size of the KKT system [[M, G^T, b], [G, 0, 0], [b^T, 0, 0]]
template <int N, int K>
inline constexpr int kKktSize = (N == Eigen::Dynamic || K == Eigen::Dynamic) ? Eigen::Dynamic
                                                                             : N + K + 1;

// The equilibrated KKT matrix D [[M, G^T, b], [G, 0, 0], [b^T, 0, 0]] D with
// D = diag(M^-1/2, 1/|J_a|, 1/|M^-1/2 b|), and D itself. Returns false if a row of J or
// M^-1/2 b is exactly zero (the matrix would be singular).
template <typename Scalar, int N, int K>
bool equilibrated_kkt(const Eigen::Matrix<Scalar, K, N>& G, const Eigen::Matrix<Scalar, N, 1>& b,
                      const Eigen::Matrix<Scalar, N, 1>& masses,
                      Eigen::Matrix<Scalar, kKktSize<N, K>, kKktSize<N, K>>& kkt,
                      Eigen::Matrix<Scalar, kKktSize<N, K>, 1>& d) {
  const Eigen::Index n = b.size(), k = G.rows(), s = n + k + 1;
  const Eigen::Matrix<Scalar, N, 1> inv_sqrt_m = masses.cwiseSqrt().cwiseInverse();
  Eigen::Matrix<Scalar, K, N> J = G * inv_sqrt_m.asDiagonal();
  Eigen::Matrix<Scalar, K, 1> row_scale(k);
  for (Eigen::Index a = 0; a < k; ++a) {
    const Scalar norm = J.row(a).stableNorm();
    if (!(norm > Scalar(0))) return false;
    J.row(a) /= norm;
    row_scale(a) = Scalar(1) / norm;
  }
  Eigen::Matrix<Scalar, N, 1> c = b.cwiseProduct(inv_sqrt_m);
  const Scalar c_norm = c.stableNorm();
  if (!(c_norm > Scalar(0))) return false;
  c /= c_norm;
  // comma initializers keep the blocks fixed-size when N and K are (runtime-sized blocks of
  // fixed-size objects make GCC 12 emit false -Warray-bounds warnings from vectorized copies)
  d.resize(s);
  d << inv_sqrt_m, row_scale, Scalar(1) / c_norm;
  kkt.resize(s, s);
  kkt << Eigen::Matrix<Scalar, N, N>::Identity(n, n), J.transpose(), c,                  //
      J, Eigen::Matrix<Scalar, K, K>::Zero(k, k), Eigen::Matrix<Scalar, K, 1>::Zero(k),  //
      c.transpose(), Eigen::Matrix<Scalar, 1, K>::Zero(1, k), Scalar(0);
  return true;
}

// the first n entries of x, fixed-size when N is
template <int N, typename Vec>
auto head(const Vec& x, Eigen::Index n) {
  if constexpr (N == Eigen::Dynamic) {
    return x.head(n);
  } else {
    return x.template head<N>();
  }
}

// the k entries of x after the first n, fixed-size when K is
template <int K, typename Vec>
auto segment(const Vec& x, Eigen::Index n, Eigen::Index k) {
  if constexpr (K == Eigen::Dynamic) {
    return x.segment(n, k);
  } else {
    return x.template segment<K>(n);
  }
}

// Solves [[M, G^T, b], [G, 0, 0], [b^T, 0, 0]] x = (0, 0, r_b) through FullPivLU of the
// equilibrated matrix D K D (y = D^-1 x). Returns false if k > n or the matrix is singular at
// working precision (see kkt_threshold). Shared by two_phase_impact and kkt_impact so that a
// fixed size instantiates one factorization.
template <typename Scalar, int N, int K>
bool solve_kkt(const Eigen::Matrix<Scalar, K, N>& G, const Eigen::Matrix<Scalar, N, 1>& b,
               const Eigen::Matrix<Scalar, N, 1>& masses, Scalar r_b,
               Eigen::Matrix<Scalar, kKktSize<N, K>, 1>& x,
               Eigen::Matrix<Scalar, kKktSize<N, K>, 1>& y) {
  constexpr int S = kKktSize<N, K>;
  const Eigen::Index n = b.size(), k = G.rows();
  if (k > n) return false;
  Eigen::Matrix<Scalar, S, S> kkt;
  Eigen::Matrix<Scalar, S, 1> d;
  if (!equilibrated_kkt(G, b, masses, kkt, d)) return false;
  Eigen::FullPivLU<Eigen::Matrix<Scalar, S, S>> lu(kkt);
  lu.setThreshold(kkt_threshold<Scalar>(n, k));
  if (!lu.isInvertible()) return false;
  Eigen::Matrix<Scalar, S, 1> rhs;
  rhs.setZero(n + k + 1);
  rhs(n + k) = r_b * d(n + k);
  y = lu.solve(rhs);
  x = d.cwiseProduct(y);
  return true;
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// The routines.

// returns the one-contact impact, backward stable: Householder QR with column pivoting of
// J^T = M^-1/2 G^T (never cofactors or normal equations). With Q = [Q1 Q2], c = M^-1/2 b,
// y = Q^T c: sum m R^2 = |y2|^2, R = -M^-1/2 Q2 y2, lambda = -mu Pi R1^-1 y1.
template <typename Scalar, int N, int K>
GenericImpact<Scalar, N, K> generic_impact(const Eigen::Matrix<Scalar, K, N>& G,
                                           const Eigen::Matrix<Scalar, N, 1>& b,
                                           const Eigen::Matrix<Scalar, N, 1>& masses,
                                           const Eigen::Matrix<Scalar, N, 1>& v0,
                                           std::type_identity_t<Scalar> gamma_offset = Scalar(0)) {
  using Vec = Eigen::Matrix<Scalar, N, 1>;
  detail::check_sizes(G, b, masses, v0);
  const Eigen::Index n = b.size(), k = G.rows();
  const Scalar inf = std::numeric_limits<Scalar>::infinity();
  if (!detail::inputs_finite(G, b, masses, v0, gamma_offset)) {
    return detail::unchanged<Scalar, N, K>(ImpactStatus::non_finite_input, v0, k,
                                           b.dot(v0) + gamma_offset);
  }
  const Scalar gamma0 = b.dot(v0) + gamma_offset;
  if (!(masses.array() > Scalar(0)).all()) {
    return detail::unchanged<Scalar, N, K>(ImpactStatus::degenerate, v0, k, gamma0);
  }

  // Geometry. c is scaled by its largest entry so that squares neither overflow nor underflow;
  // everything below is homogeneous in c.
  const Vec inv_sqrt_m = masses.cwiseSqrt().cwiseInverse();
  const Vec c = b.cwiseProduct(inv_sqrt_m);
  const Scalar c_max = n > 0 ? c.cwiseAbs().maxCoeff() : Scalar(0);
  bool degenerate = !(c_max > Scalar(0));
  const Vec cs = degenerate ? Vec(c) : Vec(c / c_max);
  // tangent part of cs: cs - Q1 Q1^T cs (assigned below: clang-tidy 14 misses it)
  Vec ts = cs;                             // NOLINT(performance-unnecessary-copy-initialization)
  Eigen::Matrix<Scalar, K, 1> lambda_dir;  // a^-1 J c / c_max = Pi R1^-1 (Q^T cs)_1 (lambda/-mu)
  lambda_dir.setZero(k);
  Scalar cond_j = Scalar(1);
  if constexpr (K != 0) {
    if (k > n) {  // more constraints than coordinates: redundant
      degenerate = true;
      cond_j = inf;
      ts.setZero();
    } else if (k > 0) {
      // J^T scaled by one factor 1 / max |J_ai| (cond, range and the least-squares solution
      // up to that factor are unchanged) so that column norms cannot overflow.
      Eigen::Matrix<Scalar, N, K> jt = inv_sqrt_m.asDiagonal() * G.transpose();
      const Scalar j_max = jt.cwiseAbs().maxCoeff();
      if (j_max > Scalar(0)) jt /= j_max;
      const Eigen::ColPivHouseholderQR<Eigen::Matrix<Scalar, N, K>> qr(jt);
      const Scalar r_first = std::abs(qr.matrixR()(0, 0));
      const Scalar r_last = std::abs(qr.matrixR()(k - 1, k - 1));
      cond_j = r_last > Scalar(0) ? r_first / r_last : inf;
      if (!(r_last > rank_threshold<Scalar>(n, k) * r_first)) degenerate = true;
      Vec y = cs;
      detail::apply_householder(qr, y, /*transpose=*/true);  // y = Q^T cs
      if (!degenerate) {
        const Eigen::Matrix<Scalar, K, 1> y1 = detail::head<K>(y, k);
        Eigen::Matrix<Scalar, K, 1> x;
        if constexpr (K == Eigen::Dynamic) {
          x = qr.matrixR().topLeftCorner(k, k).template triangularView<Eigen::Upper>().solve(y1);
        } else {
          x = qr.matrixR()
                  .template topLeftCorner<K, K>()
                  .template triangularView<Eigen::Upper>()
                  .solve(y1);
        }
        lambda_dir = qr.colsPermutation() * (x / j_max);
      }
      for (Eigen::Index i = 0; i < k; ++i) y(i) = Scalar(0);
      ts = y;
      detail::apply_householder(qr, ts, /*transpose=*/false);  // ts = Q y
    }
  }
  const Scalar cs_norm2 = cs.squaredNorm();
  const Scalar ts_norm2 = ts.squaredNorm();
  const Scalar tangent_ratio =
      cs_norm2 > Scalar(0) ? std::min(ts_norm2 / cs_norm2, Scalar(1)) : Scalar(0);
  if (!(tangent_ratio > tangent_threshold<Scalar>(n, k))) degenerate = true;

  auto finish = [&](GenericImpact<Scalar, N, K> r) {
    r.cond_j = cond_j;
    r.tangent_ratio = tangent_ratio;
    return r;
  };
  if (gamma0 >= Scalar(0)) {
    return finish(detail::unchanged<Scalar, N, K>(ImpactStatus::not_approaching, v0, k, gamma0));
  }
  if (degenerate) {
    return finish(detail::unchanged<Scalar, N, K>(ImpactStatus::degenerate, v0, k, gamma0));
  }

  // mu = 2 gamma0 / |t|^2 with t = c_max ts; v - v0 = mu R = -mu M^-1/2 t.
  const Scalar scaled = (Scalar(2) * gamma0 / c_max) / ts_norm2;  // = mu c_max
  GenericImpact<Scalar, N, K> r;
  r.status = ImpactStatus::ok;
  r.velocities_after = v0 - scaled * inv_sqrt_m.cwiseProduct(ts);
  r.multipliers = -scaled * lambda_dir;
  r.mu = scaled / c_max;
  r.normal_velocity_before = gamma0;
  r.normal_velocity_after = b.dot(r.velocities_after) + gamma_offset;
  if (!(r.velocities_after.allFinite() && r.multipliers.allFinite() && std::isfinite(r.mu) &&
        std::isfinite(r.normal_velocity_after))) {
    return finish(detail::unchanged<Scalar, N, K>(ImpactStatus::degenerate, v0, k, gamma0));
  }
  return finish(r);
}

// returns the Section 2 two-phase impact through the dense equilibrated KKT system (FullPivLU):
// phase 1 (inelastic) u = argmin |u - v0|_M s.t. G (u - v0) = 0, b.u + off = 0, i.e.
// M (u - v0) + G^T l + nu b = 0; release v = v0 + (1 + e)(u - v0). restitution e in [0, 1]
// (e = 1: the paper's absolutely elastic impact); outside [0, 1] throws std::invalid_argument.
template <typename Scalar, int N, int K>
TwoPhaseImpact<Scalar, N, K> two_phase_impact(
    const Eigen::Matrix<Scalar, K, N>& G, const Eigen::Matrix<Scalar, N, 1>& b,
    const Eigen::Matrix<Scalar, N, 1>& masses, const Eigen::Matrix<Scalar, N, 1>& v0,
    std::type_identity_t<Scalar> restitution = Scalar(1),
    std::type_identity_t<Scalar> gamma_offset = Scalar(0)) {
  constexpr int S = detail::kKktSize<N, K>;
  detail::check_sizes(G, b, masses, v0);
  const Eigen::Index n = b.size(), k = G.rows();
  const Scalar e = restitution;
  if (!detail::inputs_finite(G, b, masses, v0, gamma_offset) || !std::isfinite(e)) {
    return detail::unchanged_two_phase<Scalar, N, K>(ImpactStatus::non_finite_input, v0, k,
                                                     b.dot(v0) + gamma_offset, e);
  }
  if (e < Scalar(0) || e > Scalar(1)) {
    throw std::invalid_argument("impactgen: restitution must lie in [0, 1]");
  }
  const Scalar gamma0 = b.dot(v0) + gamma_offset;
  if (!(masses.array() > Scalar(0)).all()) {
    return detail::unchanged_two_phase<Scalar, N, K>(ImpactStatus::degenerate, v0, k, gamma0, e);
  }
  if (gamma0 >= Scalar(0)) {
    return detail::unchanged_two_phase<Scalar, N, K>(ImpactStatus::not_approaching, v0, k, gamma0,
                                                     e);
  }
  Eigen::Matrix<Scalar, S, 1> x, y;  // x = (u - v0, l, nu)
  if (!detail::solve_kkt(G, b, masses, Scalar(-gamma0), x, y)) {
    return detail::unchanged_two_phase<Scalar, N, K>(ImpactStatus::degenerate, v0, k, gamma0, e);
  }

  TwoPhaseImpact<Scalar, N, K> r;
  r.status = ImpactStatus::ok;
  r.restitution = e;
  r.velocities_inelastic = v0 + detail::head<N>(x, n);
  r.velocities_after = v0 + (Scalar(1) + e) * detail::head<N>(x, n);
  r.phase1_multipliers = detail::segment<K>(x, n, k);
  r.phase1_mu = x(n + k);
  r.multipliers = (Scalar(1) + e) * r.phase1_multipliers;
  r.mu = (Scalar(1) + e) * r.phase1_mu;
  r.normal_velocity_before = gamma0;
  r.normal_velocity_inelastic = b.dot(r.velocities_inelastic) + gamma_offset;
  r.normal_velocity_after = b.dot(r.velocities_after) + gamma_offset;
  if (!(x.allFinite() && r.velocities_after.allFinite() && std::isfinite(r.mu) &&
        std::isfinite(r.normal_velocity_after))) {
    return detail::unchanged_two_phase<Scalar, N, K>(ImpactStatus::degenerate, v0, k, gamma0, e);
  }
  return r;
}

// returns the impact as one dense KKT solve, [[M, G^T, b], [G, 0, 0], [b^T, 0, 0]]
// (v - v0, lambda, mu) = (0, 0, -2 gamma0), by FullPivLU of the symmetrically equilibrated
// matrix (no use of the structure): a baseline for benchmarks, error ~ cond(J)^2 u at worst.
// Degenerate when the LU is rank deficient (see kkt_threshold). cond_j is left 0 (not
// estimated); tangent_ratio is recovered from the solution, |v - v0|_M^2 / (mu^2 b^T M^-1 b).
template <typename Scalar, int N, int K>
GenericImpact<Scalar, N, K> kkt_impact(const Eigen::Matrix<Scalar, K, N>& G,
                                       const Eigen::Matrix<Scalar, N, 1>& b,
                                       const Eigen::Matrix<Scalar, N, 1>& masses,
                                       const Eigen::Matrix<Scalar, N, 1>& v0,
                                       std::type_identity_t<Scalar> gamma_offset = Scalar(0)) {
  constexpr int S = detail::kKktSize<N, K>;
  detail::check_sizes(G, b, masses, v0);
  const Eigen::Index n = b.size(), k = G.rows();
  if (!detail::inputs_finite(G, b, masses, v0, gamma_offset)) {
    return detail::unchanged<Scalar, N, K>(ImpactStatus::non_finite_input, v0, k,
                                           b.dot(v0) + gamma_offset);
  }
  const Scalar gamma0 = b.dot(v0) + gamma_offset;
  if (!(masses.array() > Scalar(0)).all()) {
    return detail::unchanged<Scalar, N, K>(ImpactStatus::degenerate, v0, k, gamma0);
  }
  if (gamma0 >= Scalar(0)) {
    return detail::unchanged<Scalar, N, K>(ImpactStatus::not_approaching, v0, k, gamma0);
  }
  Eigen::Matrix<Scalar, S, 1> x, y;  // x = (v - v0, lambda, mu), y = D^-1 x
  if (!detail::solve_kkt(G, b, masses, Scalar(-2 * gamma0), x, y)) {
    return detail::unchanged<Scalar, N, K>(ImpactStatus::degenerate, v0, k, gamma0);
  }

  GenericImpact<Scalar, N, K> r;
  r.status = ImpactStatus::ok;
  r.velocities_after = v0 + detail::head<N>(x, n);
  r.multipliers = detail::segment<K>(x, n, k);
  r.mu = x(n + k);
  r.normal_velocity_before = gamma0;
  r.normal_velocity_after = b.dot(r.velocities_after) + gamma_offset;
  r.cond_j = Scalar(0);
  // |v - v0|_M^2 / (mu^2 |c|^2) = |y_v|^2 / y_mu^2 (y_v = M^1/2 (v - v0), y_mu = mu |c|)
  r.tangent_ratio = detail::head<N>(y, n).squaredNorm() / (y(n + k) * y(n + k));
  if (!(x.allFinite() && r.velocities_after.allFinite() && std::isfinite(r.normal_velocity_after) &&
        std::isfinite(r.tangent_ratio))) {
    return detail::unchanged<Scalar, N, K>(ImpactStatus::degenerate, v0, k, gamma0);
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// Explicit instantiations of the dynamic-size versions live in generic_impact.cpp.

#define IMPACTGEN_GENERIC_IMPACT_INSTANTIATION(EXTERN, T)                                     \
  EXTERN template struct GenericImpact<T, Eigen::Dynamic, Eigen::Dynamic>;                    \
  EXTERN template struct TwoPhaseImpact<T, Eigen::Dynamic, Eigen::Dynamic>;                   \
  EXTERN template GenericImpact<T, Eigen::Dynamic, Eigen::Dynamic> generic_impact(            \
      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&,                                \
      const Eigen::Matrix<T, Eigen::Dynamic, 1>&, const Eigen::Matrix<T, Eigen::Dynamic, 1>&, \
      const Eigen::Matrix<T, Eigen::Dynamic, 1>&, T);                                         \
  EXTERN template TwoPhaseImpact<T, Eigen::Dynamic, Eigen::Dynamic> two_phase_impact(         \
      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&,                                \
      const Eigen::Matrix<T, Eigen::Dynamic, 1>&, const Eigen::Matrix<T, Eigen::Dynamic, 1>&, \
      const Eigen::Matrix<T, Eigen::Dynamic, 1>&, T, T);                                      \
  EXTERN template GenericImpact<T, Eigen::Dynamic, Eigen::Dynamic> kkt_impact(                \
      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&,                                \
      const Eigen::Matrix<T, Eigen::Dynamic, 1>&, const Eigen::Matrix<T, Eigen::Dynamic, 1>&, \
      const Eigen::Matrix<T, Eigen::Dynamic, 1>&, T);

IMPACTGEN_GENERIC_IMPACT_INSTANTIATION(extern, float)
IMPACTGEN_GENERIC_IMPACT_INSTANTIATION(extern, double)
IMPACTGEN_GENERIC_IMPACT_INSTANTIATION(extern, long double)

}  // namespace impactgen
