// @file test_impact_checks.cpp: tests of the residual checks on hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "fixture.hpp"
#include "impactgen/impact_checks.hpp"

namespace impactgen {
namespace {

using impactgen_test::vec;

template <typename S>
using VecX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <typename S>
using MatX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

template <typename S>
class ChecksTest : public ::testing::Test {
 protected:
  // a few units of roundoff for the hand cases below (all O(1) numbers)
  static S tol() { return S(8) * std::numeric_limits<S>::epsilon(); }
};
using Scalars = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(ChecksTest, Scalars);

TYPED_TEST(ChecksTest, KineticEnergy) {
  using S = TypeParam;
  // 1/2 (2 * 1 + 3 * 4) = 7
  EXPECT_EQ(kinetic_energy<S>(vec<S>({2, 3}), vec<S>({1, 2})), S(7));
  EXPECT_EQ(kinetic_energy<S>(VecX<S>(0), VecX<S>(0)), S(0));
}

TYPED_TEST(ChecksTest, EnergyResidual) {
  using S = TypeParam;
  const VecX<S> m = vec<S>({2, 3});
  // T0 = 7, T(2, 1) = 1/2 (8 + 3) = 11/2: |11/2 - 7| / 7 = 3/14
  EXPECT_NEAR(energy_residual<S>(m, vec<S>({1, 2}), vec<S>({2, 1})), S(3) / 14, this->tol());
  EXPECT_EQ(energy_residual<S>(m, vec<S>({1, 2}), vec<S>({-1, 2})), S(0));
  EXPECT_EQ(energy_residual<S>(m, vec<S>({0, 0}), vec<S>({0, 0})), S(0));
  EXPECT_EQ(energy_residual<S>(m, vec<S>({0, 0}), vec<S>({1, 0})),
            std::numeric_limits<S>::infinity());
}

TYPED_TEST(ChecksTest, NormalReversalResidual) {
  using S = TypeParam;
  const VecX<S> b = vec<S>({0, 1}), v0 = vec<S>({3, -4});
  EXPECT_EQ(normal_reversal_residual<S>(b, v0, vec<S>({3, 4})), S(0));
  // v = (3, 3): |3 - 4| / (1 * (5 + 3 sqrt 2))
  EXPECT_NEAR(normal_reversal_residual<S>(b, v0, vec<S>({3, 3})),
              S(1) / (S(5) + S(3) * std::sqrt(S(2))), this->tol());
  // rising floor, off = -1: (6 - 1) + (-4 - 1) = 0
  EXPECT_EQ(normal_reversal_residual<S>(b, v0, vec<S>({3, 6}), S(-1)), S(0));
  // v = (3, 4) there: |(4 - 1) + (-5)| / (5 + 5 + 2) = 2/12
  EXPECT_NEAR(normal_reversal_residual<S>(b, v0, vec<S>({3, 4}), S(-1)), S(1) / 6, this->tol());
}

TYPED_TEST(ChecksTest, BilateralVelocityResidual) {
  using S = TypeParam;
  MatX<S> G(2, 2);
  G << 3, -4, 0, 1;
  const VecX<S> v0 = vec<S>({4, 3});
  // row 0: G_0 (v - v0) = 3 (-8) - 4 (-6) = 0; row 1: |-6| / (1 * 5)
  EXPECT_NEAR(bilateral_velocity_residual<S>(G, v0, vec<S>({-4, -3})), S(6) / 5, this->tol());
  EXPECT_EQ(bilateral_velocity_residual<S>(G.topRows(1), v0, vec<S>({-4, -3})), S(0));
  // v = (-4, -2): |3 (-8) - 4 (-5)| / (5 * 5) = 4/25
  EXPECT_NEAR(bilateral_velocity_residual<S>(G.topRows(1), v0, vec<S>({-4, -2})), S(4) / 25,
              this->tol());
  EXPECT_EQ(bilateral_velocity_residual<S>(MatX<S>(0, 2), v0, vec<S>({7, 7})), S(0));
}

TYPED_TEST(ChecksTest, BilateralVelocityResidualInKineticMetric) {
  using S = TypeParam;
  MatX<S> G(1, 2);
  G << 3, -4;
  const VecX<S> m = vec<S>({1, 4}), v0 = vec<S>({4, 3});
  // G (v - v0) = 3 (-8) - 4 (-5) = -4; |G|_{M^-1} = sqrt(9 + 16/4) = sqrt 13;
  // |v0|_M = sqrt(16 + 36) = 2 sqrt 13 > |v|_M = sqrt(16 + 16): 4 / 26
  EXPECT_NEAR(bilateral_velocity_residual<S>(G, m, v0, vec<S>({-4, -2})), S(2) / 13, this->tol());
  EXPECT_EQ(bilateral_velocity_residual<S>(G, m, v0, vec<S>({-4, -3})), S(0));
  // unlike the Euclidean version it does not change when a coordinate changes units: y -> 10 y
  // scales G's column by 1/10, v's entry by 10 and the mass by 1/100
  MatX<S> G10(1, 2);
  G10 << 3, S(-4) / 10;
  const VecX<S> m10 = vec<S>({1, S(4) / 100}), v010 = vec<S>({4, 30});
  EXPECT_NEAR(bilateral_velocity_residual<S>(G10, m10, v010, vec<S>({-4, -20})), S(2) / 13,
              S(4) * this->tol());
}

TYPED_TEST(ChecksTest, KktResidual) {
  using S = TypeParam;
  const MatX<S> none(0, 2);
  const VecX<S> b = vec<S>({0, 1}), m = vec<S>({2, 2}), v0 = vec<S>({3, -4}), v = vec<S>({3, 4});
  // ball: M (v - v0) + mu b = (0, 16) - 16 (0, 1) = 0
  EXPECT_LE(kkt_residual<S>(none, b, m, v0, v, VecX<S>(0), S(-16)), this->tol());
  // mu = -15: r = (0, 1), |r|_{M^-1} = 1/sqrt 2; scale |v0|_M + |v|_M + 15 |b|_{M^-1}
  // = 5 sqrt 2 + 5 sqrt 2 + 15 / sqrt 2 = 35 / sqrt 2: residual 1/35
  EXPECT_NEAR(kkt_residual<S>(none, b, m, v0, v, VecX<S>(0), S(-15)), S(1) / 35, this->tol());
  // pendulum (hand values in test_generic_impact.cpp): 0 up to the rounding of 6/5, ...
  MatX<S> G(1, 2);
  G << S(6) / 5, S(-8) / 5;
  const VecX<S> bp = vec<S>({S(-12) / 13, S(5) / 13});
  const VecX<S> v0p = vec<S>({4, 3}), vp = vec<S>({-4, -3});
  EXPECT_LE(kkt_residual<S>(G, bp, m, v0p, vp, vec<S>({S(-560) / 33}), S(-1300) / 33), this->tol());
  // ... and visibly wrong with the sign of lambda flipped (the caller's convention error)
  EXPECT_GT(kkt_residual<S>(G, bp, m, v0p, vp, vec<S>({S(560) / 33}), S(-1300) / 33), S(0.1));
}

TYPED_TEST(ChecksTest, MinimumPropertyGap) {
  using S = TypeParam;
  const MatX<S> none(0, 2);
  const VecX<S> b = vec<S>({0, 1}), m = vec<S>({2, 2}), v0 = vec<S>({3, -4}), v = vec<S>({3, 4});
  S violation = -1;
  // ball: D(v) = 64; v* = (5, 4) is admissible, D(v*) = 4 + 64: gap 1/16
  EXPECT_NEAR(minimum_property_gap<S>(none, b, m, v0, v, vec<S>({5, 4}), S(0), &violation),
              S(1) / 16, this->tol());
  EXPECT_EQ(violation, S(0));
  // v* = (3, 3) is not admissible (b.v* = 3 != 4) and beats v: D = 49, gap -15/64
  EXPECT_NEAR(minimum_property_gap<S>(none, b, m, v0, v, vec<S>({3, 3}), S(0), &violation),
              S(-15) / 64, this->tol());
  EXPECT_NEAR(violation, S(1) / (S(5) + S(3) * std::sqrt(S(2))), this->tol());
  // sphere: G = (6, 0, 8), b = (1, 0, 2), v0 = (4, 1, -3), v = (-4, 1, 3), D(v) = 100;
  // w = (0, 5, 0) keeps G w = b.w = 0: gap 25/100
  MatX<S> G(1, 3);
  G << 6, 0, 8;
  const VecX<S> bs = vec<S>({1, 0, 2}), ms = vec<S>({2, 2, 2});
  const VecX<S> v0s = vec<S>({4, 1, -3}), vs = vec<S>({-4, 1, 3});
  EXPECT_NEAR(minimum_property_gap<S>(G, bs, ms, v0s, vs, vec<S>({-4, 6, 3}), S(0), &violation),
              S(1) / 4, this->tol());
  EXPECT_EQ(violation, S(0));
  // no jump at all: 0 against itself, +inf against anything else
  EXPECT_EQ(minimum_property_gap<S>(none, b, m, v0, v0, v0), S(0));
  EXPECT_EQ(minimum_property_gap<S>(none, b, m, v0, v0, v), std::numeric_limits<S>::infinity());
}

TEST(Checks, SizeMismatchThrows) {
  const VecX<double> two = vec<double>({1, 2}), three = vec<double>({1, 2, 3});
  const MatX<double> G = MatX<double>::Ones(1, 3);
  EXPECT_THROW(kinetic_energy(two, three), std::invalid_argument);
  EXPECT_THROW(normal_reversal_residual(two, two, three), std::invalid_argument);
  EXPECT_THROW(bilateral_velocity_residual(G, two, two), std::invalid_argument);
  EXPECT_THROW(bilateral_velocity_residual(G, two, three, three), std::invalid_argument);
  EXPECT_THROW(energy_residual(two, three, three), std::invalid_argument);
  EXPECT_THROW(kkt_residual(G, three, three, three, three, two, -1.0), std::invalid_argument);
  EXPECT_THROW(minimum_property_gap(G, three, three, three, three, two), std::invalid_argument);
}

}  // namespace
}  // namespace impactgen
