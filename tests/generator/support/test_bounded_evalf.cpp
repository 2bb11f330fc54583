// @file test_bounded_evalf.cpp: bounded evaluation keeps exact rational exponents exact, so an
// integer power of a negative non-rational number is real (issue 20, finding 2: every user of
// bounded_evalf, eval, the checker's sampling, exact_sign and the mass-matrix check, saw a tiny
// imaginary part there); a half power of a negative number stays non-real.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "impactgen/support/bounded_evalf.hpp"
#include "impactgen/support/digits_guard.hpp"
#include "impactgen/support/exact_sign.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;

TEST(BoundedEvalf, IntegerPowersOfNegativeRealsAreReal) {
  const impactgen::DigitsGuard digits(40);
  const ex c = GiNaC::cos(ex(2));  // -0.416...
  for (const ex& e : {GiNaC::pow(c, 2), GiNaC::pow(c, 3), GiNaC::pow(c, -2),
                      GiNaC::pow(-GiNaC::Pi, 4), GiNaC::pow(c - GiNaC::sin(ex(1)), 2)}) {
    SCOPED_TRACE(e);
    const auto value = impactgen::bounded_evalf(e);
    ASSERT_TRUE(value.has_value());
    EXPECT_TRUE(value->is_real()) << *value;
  }
  // the double value: cos within 1 ulp, the square rounded once: 3 u relative, < 2 eps
  const double c2 = std::cos(2.0) * std::cos(2.0);
  const auto squared = impactgen::bounded_evalf(GiNaC::pow(c, 2));
  EXPECT_LT(GiNaC::abs(*squared - numeric(c2)),
            numeric(2 * std::numeric_limits<double>::epsilon() * c2));
}

TEST(BoundedEvalf, HalfPowersOfNegativeRealsAreNotReal) {
  const impactgen::DigitsGuard digits(40);
  const auto value = impactgen::bounded_evalf(GiNaC::pow(GiNaC::cos(ex(2)), numeric(3, 2)));
  ASSERT_TRUE(value.has_value());
  EXPECT_FALSE(value->is_real());
}

// exact_sign reads the same evaluation: cos(2)^2 - 1/10 > 0 is decided, real
TEST(BoundedEvalf, SignOfASquaredNegativeNumberIsDecided) {
  const impactgen::SignDecision sign =
      impactgen::decide_sign(GiNaC::pow(GiNaC::cos(ex(2)), 2) - numeric(1, 10), {});
  EXPECT_TRUE(sign.real);
  EXPECT_TRUE(sign.decided);
  EXPECT_EQ(sign.sign, 1);
}

}  // namespace
