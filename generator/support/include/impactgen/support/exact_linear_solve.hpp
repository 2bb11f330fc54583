// @file exact_linear_solve.hpp: a small dense linear solver over GiNaC::numeric (exact rationals
// or CLN floats), shared by the rank check's Gauss-Newton steps, the mass-matrix check and the
// reference impact.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

namespace impactgen {

using NumericVector = std::vector<GiNaC::numeric>;
using NumericMatrix = std::vector<NumericVector>;

// x with a x = b, by Gaussian elimination with partial pivoting (exact on rationals, at the
// working precision on floats); nullopt when a pivot's absolute value is <= pivot_floor (0: only
// an exact zero pivot is singular, which is the only sound test on rationals). a is square,
// b as long as a.
std::optional<NumericVector> solve_linear_system(NumericMatrix a, NumericVector b,
                                                 const GiNaC::numeric& pivot_floor = 0);

// The first k whose pivot d_k of the LDL^T factorization (no pivoting) of the symmetric m is not
// positive or is <= absolute_floor + relative_floor * m_kk; m.size() when there is none (m is
// then positive definite to that tolerance). Exact zeros stay exact (rationals: floors 0 give
// the exact answer).
std::size_t first_small_ldlt_pivot(NumericMatrix m, const GiNaC::numeric& absolute_floor,
                                   const GiNaC::numeric& relative_floor);

// The columns k of a symmetric positive semidefinite matrix, evaluated at a low and a high
// precision (`low`, `high`), that are combinations of the columns before them: the LDL^T pivot
// d_k (no pivoting, such columns skipped) is not positive or is <= relative_floor * m_kk at
// either precision (cancellation in the elimination), or it shrinks with the precision,
// d_k(high) <= noise_ratio * d_k(low) (rounding noise of entries that are 0 but not simplified
// to 0, as b cos(c)^2 + b sin(c)^2 - b). m.size() minus their number is the rank.
std::vector<std::size_t> dependent_ldlt_columns(NumericMatrix low, NumericMatrix high,
                                                const GiNaC::numeric& relative_floor,
                                                const GiNaC::numeric& noise_ratio);

// largest |a_ij| * 10^-(digits - 8): a pivot floor for floats of `digits` digits that leaves
// 8 digits of margin for the rounding of the elimination
GiNaC::numeric relative_pivot_floor(const NumericMatrix& a, int digits);

}  // namespace impactgen
