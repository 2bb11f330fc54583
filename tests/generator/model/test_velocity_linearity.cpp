// @file test_velocity_linearity.cpp: the structural linearity test of velocity constraints
// (issue 20, finding 4): nonsmooth expressions whose second derivatives vanish where defined
// are not linear; polynomials that cancel to affine ones are.
#include <gtest/gtest.h>

#include "impactgen/model/velocity_linearity.hpp"

namespace {

using GiNaC::ex;

class VelocityLinearity : public ::testing::Test {
 protected:
  GiNaC::realsymbol q{"q"}, vx{"vx"}, vy{"vy"};
  std::vector<ex> rates{vx, vy};
  // true when e is affine in the rates
  bool affine(const ex& e) const { return impactgen::is_affine_in(e, rates); }
};

TEST_F(VelocityLinearity, AffineExpressionsAreAccepted) {
  EXPECT_TRUE(affine(vx));
  EXPECT_TRUE(affine(-GiNaC::sin(q) * vx + GiNaC::cos(q) * vy + q));
  EXPECT_TRUE(affine((q * q + 1) * vx / (q - 3)));
  EXPECT_TRUE(affine(GiNaC::pow(vx + 1, 2) - vx * vx));  // cancels to 2 vx + 1
  const ex s = GiNaC::sin(q);
  EXPECT_TRUE(affine(GiNaC::pow(s * vx + vy, 2) - GiNaC::pow(s, 2) * vx * vx - 2 * s * vx * vy -
                     vy * vy + vx));  // cancels to vx
  EXPECT_FALSE(affine(GiNaC::pow(s * vx + vy, 2) - GiNaC::pow(s * vx, 2) - vy * vy + vx));
}

TEST_F(VelocityLinearity, NonlinearOrNonsmoothExpressionsAreRefused) {
  EXPECT_FALSE(affine(GiNaC::abs(vx) - vy));
  EXPECT_FALSE(affine(GiNaC::sqrt(vx * vx)));
  EXPECT_FALSE(affine(GiNaC::sqrt(vx * vx + 0)));
  EXPECT_FALSE(affine(vx * GiNaC::abs(vy) / vy));
  EXPECT_FALSE(affine(vx * vy));
  EXPECT_FALSE(affine(vx * vx));
  EXPECT_FALSE(affine(1 / vx));
  EXPECT_FALSE(affine(GiNaC::sin(vx)));
  EXPECT_FALSE(affine(GiNaC::pow(vx, q)));
  EXPECT_FALSE(affine(GiNaC::pow(vx + vy + q, 12)));  // beyond the degree bound: refused
}

}  // namespace
