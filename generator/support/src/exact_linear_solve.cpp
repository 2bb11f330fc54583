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

}  // namespace impactgen
