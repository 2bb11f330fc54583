// @file exact_linear_solve.cpp: Gaussian elimination with partial pivoting over GiNaC::numeric.
#include "impactgen/support/exact_linear_solve.hpp"

#include <algorithm>
#include <utility>

namespace impactgen {

using GiNaC::numeric;

// One elimination loop for both callers, so the rank check and the reference cannot drift
// apart; the only policy they differ in (when a pivot is too small) is the caller's floor.
std::optional<NumericVector> solve_linear_system(NumericMatrix a, NumericVector b,
                                                 const numeric& pivot_floor) {
  const std::size_t n = b.size();
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    for (std::size_t i = col + 1; i < n; ++i)
      if (GiNaC::abs(a[i][col]) > GiNaC::abs(a[pivot][col])) pivot = i;
    if (a[pivot][col].is_zero() || GiNaC::abs(a[pivot][col]) <= pivot_floor) return std::nullopt;
    std::swap(a[pivot], a[col]);
    std::swap(b[pivot], b[col]);
    for (std::size_t i = col + 1; i < n; ++i) {
      // an exact zero stays exact (subtracting 0.0 * row would turn a rational into a float)
      if (a[i][col].is_zero()) continue;
      const numeric factor = a[i][col] / a[col][col];
      for (std::size_t j = col; j < n; ++j) a[i][j] -= factor * a[col][j];
      b[i] -= factor * b[col];
    }
  }
  NumericVector x(n, 0);
  for (std::size_t i = n; i-- > 0;) {
    numeric sum = b[i];
    for (std::size_t j = i + 1; j < n; ++j) sum -= a[i][j] * x[j];
    x[i] = sum / a[i][i];
  }
  return x;
}

// Scaled by the largest entry so the test does not depend on the units of the system.
numeric relative_pivot_floor(const NumericMatrix& a, int digits) {
  numeric largest = 0;
  for (const NumericVector& row : a)
    for (const numeric& v : row) largest = std::max(largest, GiNaC::abs(v));
  return largest * GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -(digits - 8)));
}

std::size_t first_small_ldlt_pivot(NumericMatrix m, const GiNaC::numeric& absolute_floor,
                                   const GiNaC::numeric& relative_floor) {
  const std::size_t n = m.size();  // m is overwritten by the Schur complements
  for (std::size_t k = 0; k < n; ++k) {
    const GiNaC::numeric scale = m[k][k];
    for (std::size_t j = 0; j < k; ++j)
      if (!m[k][j].is_zero()) m[k][k] -= m[k][j] * m[k][j] / m[j][j];
    if (!m[k][k].is_positive() || m[k][k] <= absolute_floor + relative_floor * scale) return k;
    for (std::size_t i = k + 1; i < n; ++i)
      for (std::size_t j = 0; j < k; ++j)
        if (!m[i][j].is_zero() && !m[k][j].is_zero()) m[i][k] -= m[i][j] * m[k][j] / m[j][j];
  }
  return n;
}

std::vector<std::size_t> dependent_ldlt_columns(NumericMatrix low, NumericMatrix high,
                                                const GiNaC::numeric& relative_floor,
                                                const GiNaC::numeric& noise_ratio) {
  const std::size_t n = low.size();  // both are overwritten by their Schur complements
  std::vector<bool> dependent(n, false);
  std::vector<std::size_t> out;
  // pivot k of m, the columns marked dependent skipped; true when it is not small
  const auto pivot = [&](NumericMatrix& m, std::size_t k) {
    const GiNaC::numeric scale = m[k][k];
    for (std::size_t j = 0; j < k; ++j)
      if (!dependent[j] && !m[k][j].is_zero()) m[k][k] -= m[k][j] * m[k][j] / m[j][j];
    return m[k][k].is_positive() && m[k][k] > relative_floor * scale;
  };
  // column k of m's Schur complement below the pivot
  const auto eliminate = [&](NumericMatrix& m, std::size_t k) {
    for (std::size_t i = k + 1; i < n; ++i)
      for (std::size_t j = 0; j < k; ++j)
        if (!dependent[j] && !m[i][j].is_zero() && !m[k][j].is_zero())
          m[i][k] -= m[i][j] * m[k][j] / m[j][j];
  };
  for (std::size_t k = 0; k < n; ++k) {
    const bool low_large = pivot(low, k), high_large = pivot(high, k);
    if (!low_large || !high_large || high[k][k] <= noise_ratio * low[k][k]) {
      dependent[k] = true;  // its Schur column is negligible too (|s_ik|^2 <= s_ii s_kk)
      out.push_back(k);
      continue;
    }
    eliminate(low, k);
    eliminate(high, k);
  }
  return out;
}

}  // namespace impactgen
