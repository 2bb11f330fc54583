// @file small_lcp.hpp: the two-phase impact law for a small, fixed set of P contacts, as used by
// generated code. C++17, no heap, no exceptions; running time bounded by 2^P active sets of a
// P x P elimination each (fixed at compile time, independent of the data).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "impactgen/impact_types.hpp"

namespace impactgen {

// Result of the two-phase law on a set of P contacts (theory.md section 3).
template <typename Scalar, std::size_t N, std::size_t P>
struct MultiImpactResult {
  std::array<Scalar, N> velocities_after{};      // v+
  std::array<Scalar, N> velocities_inelastic{};  // u, end of phase 1
  std::array<Scalar, P> lambda_phase1{};         // inelastic impulses (>= 0)
  std::array<Scalar, P> lambda_phase2{};         // Mayer correction impulses (>= 0)
  std::array<Scalar, P> lambda_total{};          // (1 + e) lambda_phase1 + lambda_phase2
  std::array<bool, P> carried_impulse{};         // lambda_total > 0
  std::array<Scalar, P> normal_velocity_before{};
  std::array<Scalar, P> normal_velocity_after{};
  Scalar kinetic_energy_before{};
  Scalar kinetic_energy_after{};
  Scalar inverse_conditioning_squared{1};  // 1 / conditioning^2 (as in ImpactResult)

  // the projection's error amplification estimate (as in ImpactResult)
  Scalar conditioning() const noexcept {
    using std::sqrt;
    return Scalar(1) / sqrt(inverse_conditioning_squared);
  }
};

namespace detail {

// number of set bits (portable: no compiler builtins in generated-code headers)
constexpr std::size_t popcount(unsigned mask) noexcept {
  std::size_t count = 0;
  for (; mask != 0; mask &= mask - 1) ++count;
  return count;
}

// solves A x = r for the rows/columns in `mask` (Gaussian elimination, partial pivoting);
// false when a pivot is below `tiny` (the subset is singular: a smaller one will do)
template <typename Scalar, std::size_t P>
bool solve_subset(const Scalar (&D)[P][P], const Scalar (&r)[P], unsigned mask, Scalar tiny,
                  Scalar (&x)[P]) noexcept {
  using std::abs;
  std::size_t index[P];
  std::size_t m = 0;
  for (std::size_t i = 0; i < P; ++i)
    if (mask & (1u << i)) index[m++] = i;
  Scalar A[P][P + 1];
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < m; ++j) A[i][j] = D[index[i]][index[j]];
    A[i][m] = r[index[i]];
  }
  for (std::size_t col = 0; col < m; ++col) {
    std::size_t pivot = col;
    for (std::size_t i = col + 1; i < m; ++i)
      if (abs(A[i][col]) > abs(A[pivot][col])) pivot = i;
    if (!(abs(A[pivot][col]) > tiny)) return false;
    if (pivot != col)
      for (std::size_t j = col; j <= m; ++j) {
        const Scalar t = A[col][j];
        A[col][j] = A[pivot][j];
        A[pivot][j] = t;
      }
    for (std::size_t i = col + 1; i < m; ++i) {
      const Scalar f = A[i][col] / A[col][col];
      for (std::size_t j = col; j <= m; ++j) A[i][j] -= f * A[col][j];
    }
  }
  for (std::size_t i = P; i-- > 0;) x[i] = Scalar(0);
  for (std::size_t i = m; i-- > 0;) {
    Scalar s = A[i][m];
    for (std::size_t j = i + 1; j < m; ++j) s -= A[i][j] * x[index[j]];
    x[index[i]] = s / A[i][i];
  }
  return true;
}

}  // namespace detail

// LCP: z >= 0, w = D z + q >= 0, z.w = 0, for symmetric positive semidefinite D, by
// enumeration of active sets (smallest first). Tolerances: 64 P epsilon times the scale of the
// data. Returns false when no active set passes (infeasible or hopelessly ill-conditioned).
template <typename Scalar, std::size_t P>
bool solve_small_lcp(const Scalar (&D)[P][P], const Scalar (&q)[P], Scalar (&z)[P],
                     Scalar (&w)[P]) noexcept {
  using std::abs;
  static_assert(P >= 1 && P <= 16, "small LCPs only: use the generic runtime path beyond 16");
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  Scalar d_scale = Scalar(0), q_scale = Scalar(0);
  for (std::size_t i = 0; i < P; ++i) {
    q_scale = abs(q[i]) > q_scale ? abs(q[i]) : q_scale;
    for (std::size_t j = 0; j < P; ++j) d_scale = abs(D[i][j]) > d_scale ? abs(D[i][j]) : d_scale;
  }
  const Scalar tiny = Scalar(64 * P) * eps * d_scale;
  Scalar minus_q[P];
  for (std::size_t i = 0; i < P; ++i) minus_q[i] = -q[i];
  // active sets by increasing size; within a size, in mask order (deterministic)
  for (std::size_t size = 0; size <= P; ++size) {
    for (unsigned mask = 0; mask < (1u << P); ++mask) {
      if (detail::popcount(mask) != size) continue;
      Scalar x[P];
      if (!detail::solve_subset(D, minus_q, mask, tiny, x)) continue;
      Scalar z_scale = Scalar(0);
      for (std::size_t i = 0; i < P; ++i) z_scale = abs(x[i]) > z_scale ? abs(x[i]) : z_scale;
      const Scalar tol = Scalar(64 * P) * eps * (d_scale * z_scale + q_scale);
      bool ok = true;
      Scalar wx[P];
      for (std::size_t i = 0; i < P && ok; ++i) {
        Scalar s = q[i];
        for (std::size_t j = 0; j < P; ++j) s += D[i][j] * x[j];
        wx[i] = s;
        ok = (mask & (1u << i)) ? x[i] >= -tol : s >= -tol;
      }
      if (!ok) continue;
      for (std::size_t i = 0; i < P; ++i) {
        const bool active = mask & (1u << i);
        z[i] = active && x[i] > Scalar(0) ? x[i] : Scalar(0);
        w[i] = active ? Scalar(0) : (wx[i] > Scalar(0) ? wx[i] : Scalar(0));
      }
      return true;
    }
  }
  return false;
}

// The two-phase law from the generated quantities: R[j] = -P b_j (per contact), the Delassus
// matrix D = B P B^T, q1 = B u_free + b0 and the restitutions e. Writes *out only on ok, when
// every output is finite (one probe over all of them: a sum of x * 0, NaN unless every x is
// finite; an overflow, energies included, is degenerate); `inverse_conditioning_squared` (the
// generated projection's estimate) is passed through.
namespace detail {
// the law with the kinetic energy 2T(x) given as `twice_energy` (masses or a mass matrix)
template <typename Scalar, std::size_t N, std::size_t P, typename TwiceEnergy>
ImpactStatus two_phase_law_in(const Scalar (&u_free)[N], const Scalar (&R)[P][N],
                              const Scalar (&D)[P][P], const Scalar (&q1)[P],
                              const Scalar (&restitution)[P], TwiceEnergy twice_energy,
                              const Scalar (&gamma0)[P], const Scalar* v0,
                              MultiImpactResult<Scalar, N, P>* out,
                              Scalar inverse_conditioning_squared) noexcept {
  Scalar lambda1[P], g1[P], lambda2[P], g2[P], q2[P];
  if (!solve_small_lcp(D, q1, lambda1, g1)) return ImpactStatus::degenerate;
  for (std::size_t j = 0; j < P; ++j) {
    Scalar s = g1[j];
    for (std::size_t l = 0; l < P; ++l) s += D[j][l] * restitution[l] * lambda1[l];
    q2[j] = s;
  }
  if (!solve_small_lcp(D, q2, lambda2, g2)) return ImpactStatus::degenerate;
  Scalar u[N], v[N], total[P];
  Scalar probe = inverse_conditioning_squared * Scalar(0);
  for (std::size_t j = 0; j < P; ++j) {
    total[j] = (Scalar(1) + restitution[j]) * lambda1[j] + lambda2[j];
    probe += total[j] * Scalar(0) + lambda1[j] * Scalar(0) + lambda2[j] * Scalar(0) +
             gamma0[j] * Scalar(0) + g2[j] * Scalar(0);
  }
  for (std::size_t i = 0; i < N; ++i) {
    Scalar ui = u_free[i], vi = u_free[i];
    for (std::size_t j = 0; j < P; ++j) {
      ui -= lambda1[j] * R[j][i];
      vi -= total[j] * R[j][i];
    }
    u[i] = ui;
    v[i] = vi;
  }
  const Scalar energy0 = twice_energy(v0) / Scalar(2), energy = twice_energy(v) / Scalar(2);
  for (std::size_t i = 0; i < N; ++i) probe += u[i] * Scalar(0) + v[i] * Scalar(0);
  probe += energy0 * Scalar(0) + energy * Scalar(0);
  if (!(probe == Scalar(0))) return ImpactStatus::degenerate;
  for (std::size_t i = 0; i < N; ++i) {
    out->velocities_after[i] = v[i];
    out->velocities_inelastic[i] = u[i];
  }
  for (std::size_t j = 0; j < P; ++j) {
    out->lambda_phase1[j] = lambda1[j];
    out->lambda_phase2[j] = lambda2[j];
    out->lambda_total[j] = total[j];
    out->carried_impulse[j] = total[j] > Scalar(0);
    out->normal_velocity_before[j] = gamma0[j];
    out->normal_velocity_after[j] = g2[j];
  }
  out->kinetic_energy_before = energy0;
  out->kinetic_energy_after = energy;
  out->inverse_conditioning_squared = inverse_conditioning_squared;
  return ImpactStatus::ok;
}

}  // namespace detail

// the law for a model with point masses (format v1): T = 1/2 sum m_i v_i^2
template <typename Scalar, std::size_t N, std::size_t P>
ImpactStatus two_phase_law(const Scalar (&u_free)[N], const Scalar (&R)[P][N],
                           const Scalar (&D)[P][P], const Scalar (&q1)[P],
                           const Scalar (&restitution)[P], const Scalar (&masses)[N],
                           const Scalar (&gamma0)[P], const Scalar* v0,
                           MultiImpactResult<Scalar, N, P>* out,
                           Scalar inverse_conditioning_squared = Scalar(1)) noexcept {
  const auto twice_energy = [&](const Scalar* x) {
    Scalar sum = Scalar(0);
    for (std::size_t i = 0; i < N; ++i) sum += masses[i] * x[i] * x[i];
    return sum;
  };
  return detail::two_phase_law_in(u_free, R, D, q1, restitution, twice_energy, gamma0, v0, out,
                                  inverse_conditioning_squared);
}

// the law for a model with a mass matrix (format v2): T = 1/2 v^T M v, M symmetric
template <typename Scalar, std::size_t N, std::size_t P>
ImpactStatus two_phase_law(const Scalar (&u_free)[N], const Scalar (&R)[P][N],
                           const Scalar (&D)[P][P], const Scalar (&q1)[P],
                           const Scalar (&restitution)[P], const Scalar (&mass_matrix)[N][N],
                           const Scalar (&gamma0)[P], const Scalar* v0,
                           MultiImpactResult<Scalar, N, P>* out,
                           Scalar inverse_conditioning_squared = Scalar(1)) noexcept {
  const auto twice_energy = [&](const Scalar* x) {
    Scalar sum = Scalar(0);
    for (std::size_t i = 0; i < N; ++i) {
      Scalar row = Scalar(0);
      for (std::size_t j = 0; j < N; ++j) row += mass_matrix[i][j] * x[j];
      sum += x[i] * row;
    }
    return sum;
  };
  return detail::two_phase_law_in(u_free, R, D, q1, restitution, twice_energy, gamma0, v0, out,
                                  inverse_conditioning_squared);
}

}  // namespace impactgen
