// @file test_exact_linear_solve.cpp: the shared Gaussian elimination over GiNaC::numeric
// (rank check and reference impact) on exact, singular and inexact near-singular systems.
#include <gtest/gtest.h>

#include "impactgen/support/digits_guard.hpp"
#include "impactgen/support/exact_linear_solve.hpp"

namespace {

using GiNaC::numeric;
using impactgen::dependent_ldlt_columns;
using impactgen::first_small_ldlt_pivot;
using impactgen::NumericMatrix;
using impactgen::NumericVector;
using impactgen::relative_pivot_floor;
using impactgen::solve_linear_system;

// a x, exactly, to check a solution against its right-hand side
NumericVector times(const NumericMatrix& a, const NumericVector& x) {
  NumericVector out(a.size(), 0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j) out[i] += a[i][j] * x[j];
  return out;
}

TEST(ExactLinearSolve, RationalSystemSolvedExactly) {
  // a zero first pivot: only row exchanges reach the answer (1/3, -2, 5/7)
  const NumericMatrix a = {{0, 2, numeric(1, 2)}, {3, 1, -1}, {numeric(2, 5), 0, 7}};
  const NumericVector expected = {numeric(1, 3), -2, numeric(5, 7)};
  const NumericVector b = times(a, expected);
  const auto x = solve_linear_system(a, b);
  ASSERT_TRUE(x.has_value());
  ASSERT_EQ(x->size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE((*x)[i].is_rational()) << i;
    EXPECT_EQ((*x)[i], expected[i]) << i;
  }
}

TEST(ExactLinearSolve, FloatZeroBelowThePivotLeavesItsRowExact) {
  // a 0.0 under a float pivot: subtracting 0.0 times the pivot row would turn the rational 1/3
  // into a float; the row is skipped, so x_1 = (1/3) / (1/3) stays exact
  const numeric zero(0.0);
  ASSERT_TRUE(zero.is_zero());
  ASSERT_FALSE(zero.is_rational());
  const NumericMatrix a = {{numeric(2.0), numeric(1.0)}, {zero, numeric(1, 3)}};
  const auto x = solve_linear_system(a, {numeric(3.0), numeric(1, 3)});
  ASSERT_TRUE(x.has_value());
  EXPECT_TRUE((*x)[1].is_rational());
  EXPECT_EQ((*x)[1], 1);
  EXPECT_LT(GiNaC::abs((*x)[0] - 1), numeric(1, 1000000));
}

TEST(ExactLinearSolve, SingularRationalSystemRejected) {
  // third row = first + 2 * second: rank 2
  const NumericMatrix a = {{1, 2, 3}, {numeric(1, 2), 0, -1}, {2, 2, 1}};
  EXPECT_FALSE(solve_linear_system(a, {1, 2, 3}).has_value());
  // a consistent right-hand side does not make it solvable: there is no unique x
  EXPECT_FALSE(solve_linear_system(a, {1, numeric(1, 2), 2}).has_value());
}

TEST(ExactLinearSolve, NearSingularFloatsRejectedOnlyWithAFloor) {
  const impactgen::DigitsGuard digits(30);
  // second row = first row + 1e-25 in one entry, at 30 digits: singular to 22 digits
  const numeric eps = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -25).evalf());
  const numeric one = GiNaC::ex_to<numeric>(numeric(1).evalf());
  const NumericMatrix a = {{one, 2 * one}, {one, 2 * one + eps}};
  const NumericVector b = {3 * one, 3 * one + eps};
  const numeric floor = relative_pivot_floor(a, 30);
  EXPECT_GT(floor, eps);
  EXPECT_FALSE(solve_linear_system(a, b, floor).has_value());
  // without the floor the pivot eps is used, and the answer (1, 1) is still close
  const auto x = solve_linear_system(a, b);
  ASSERT_TRUE(x.has_value());
  EXPECT_LT(GiNaC::abs((*x)[0] - 1), numeric(1, 1000));
  EXPECT_LT(GiNaC::abs((*x)[1] - 1), numeric(1, 1000));
  // a well-conditioned float system passes the same floor
  const NumericMatrix well = {{one, 2 * one}, {3 * one, -one}};
  EXPECT_TRUE(
      solve_linear_system(well, {3 * one, 2 * one}, relative_pivot_floor(well, 30)).has_value());
}

// LDL^T pivots, exactly on rationals: the index of the first pivot that is not positive (or not
// above the floors), the size when the matrix is positive definite
TEST(ExactLinearSolve, FirstSmallLdltPivot) {
  // pivots 2, 3/2, 4/3 (the tridiagonal [2 -1; -1 2 -1; -1 2]): positive definite
  const NumericMatrix spd = {{2, -1, 0}, {-1, 2, -1}, {0, -1, 2}};
  EXPECT_EQ(first_small_ldlt_pivot(spd, 0, 0), 3u);
  // a relative floor above the last pivot's 4/3 / 2 = 2/3 catches it, one below does not
  EXPECT_EQ(first_small_ldlt_pivot(spd, 0, numeric(7, 10)), 2u);
  EXPECT_EQ(first_small_ldlt_pivot(spd, 0, numeric(6, 10)), 3u);
  // two coordinates moving the same thing: the second pivot is exactly 0
  EXPECT_EQ(first_small_ldlt_pivot({{1, 1}, {1, 1}}, 0, 0), 1u);
  // indefinite: the second pivot is 1 - 4 = -3
  EXPECT_EQ(first_small_ldlt_pivot({{1, 2}, {2, 1}}, 0, 0), 1u);
  // an absolute floor
  EXPECT_EQ(first_small_ldlt_pivot({{numeric(1, 100)}}, numeric(1, 10), 0), 0u);
  EXPECT_EQ(first_small_ldlt_pivot({}, 0, 0), 0u);
}

// The dependent columns of a positive semidefinite matrix, skipped so that those after them are
// still judged: exactly on rationals, and a pivot that shrinks with the precision is noise
TEST(ExactLinearSolve, DependentLdltColumns) {
  using Columns = std::vector<std::size_t>;
  // columns 1 and 3 repeat column 0 (M = J^T J, J = [1 1 0 1; 0 0 1 0]): rank 2
  const NumericMatrix rank_two = {{1, 1, 0, 1}, {1, 1, 0, 1}, {0, 0, 1, 0}, {1, 1, 0, 1}};
  EXPECT_EQ(dependent_ldlt_columns(rank_two, rank_two, 0, 0), (Columns{1, 3}));
  const NumericMatrix spd = {{2, -1, 0}, {-1, 2, -1}, {0, -1, 2}};
  EXPECT_EQ(dependent_ldlt_columns(spd, spd, 0, 0), Columns{});
  // a zero column is dependent, the one after it is not
  EXPECT_EQ(dependent_ldlt_columns({{0, 0}, {0, 3}}, {{0, 0}, {0, 3}}, 0, 0), Columns{0});
  // diag(1, s^2) with s the noise 10^-40 at one precision and 10^-80 at twice it: dependent,
  // while a genuine 10^-80 (the same at both precisions) is not
  const numeric noise_low = numeric(1, 10) * GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -79));
  const numeric noise_high = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -160));
  const numeric ratio = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -20));
  EXPECT_EQ(dependent_ldlt_columns({{1, 0}, {0, noise_low}}, {{1, 0}, {0, noise_high}}, 0, ratio),
            Columns{1});
  EXPECT_EQ(dependent_ldlt_columns({{1, 0}, {0, noise_low}}, {{1, 0}, {0, noise_low}}, 0, ratio),
            Columns{});
}

}  // namespace
