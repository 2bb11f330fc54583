// @file test_literal_and_sign.cpp: the decimal-literal reader at its limits (the last accepted
// and the first refused digit count, exponent and exact size) and the sign decisions of
// exact_sign.hpp (exact, by precision, undecidable, undefined, not real).
#include <gtest/gtest.h>

#include <string>

#include "impactgen/model/decimal_literal.hpp"
#include "impactgen/support/exact_sign.hpp"
#include "impactgen/support/input_limits.hpp"

namespace impactgen {
namespace {

TEST(DecimalLiteral, DigitsUpToTheLimitAreExact) {
  std::string error;
  const std::string most(limits::kMaxLiteralDigits, '9');
  const auto value = read_decimal_literal(most, error);
  ASSERT_TRUE(value.has_value()) << error;
  EXPECT_EQ(*value + 1, GiNaC::numeric(10).power(static_cast<long>(most.size())));
  EXPECT_FALSE(read_decimal_literal(most + "9", error).has_value());
  EXPECT_NE(error.find("kMaxLiteralDigits"), std::string::npos) << error;
}

TEST(DecimalLiteral, ExponentUpToTheLimitIsExact) {
  std::string error;
  const std::string e = std::to_string(limits::kMaxLiteralExponent);
  const auto large = read_decimal_literal("1e" + e, error);
  ASSERT_TRUE(large.has_value()) << error;
  EXPECT_EQ(*large, GiNaC::numeric(10).power(limits::kMaxLiteralExponent));
  const auto small = read_decimal_literal("2.5E-" + e, error);
  ASSERT_TRUE(small.has_value()) << error;
  EXPECT_EQ(*small * GiNaC::numeric(10).power(limits::kMaxLiteralExponent + 1), 25);
  for (const std::string& text : {"1e" + std::to_string(limits::kMaxLiteralExponent + 1),
                                  std::string("1e-99999999999999999999999999")}) {
    EXPECT_FALSE(read_decimal_literal(text, error).has_value()) << text;
    EXPECT_NE(error.find("kMaxLiteralExponent"), std::string::npos) << error;
  }
}

TEST(DecimalLiteral, ExactSizeBeyondTheLimitIsRefused) {
  // 1000 digits after the point and an exponent of -1000: a denominator of 10^2000
  std::string error;
  const std::string text = "0." + std::string(limits::kMaxLiteralDigits - 1, '1') + "e-" +
                           std::to_string(limits::kMaxLiteralExponent);
  EXPECT_FALSE(read_decimal_literal(text, error).has_value());
  EXPECT_NE(error.find("kMaxExactNumberBits"), std::string::npos) << error;
}

TEST(DecimalLiteral, MalformedTextIsNotALiteral) {
  std::string error;
  for (const char* text : {"", ".", "1..2", "1e", "1e+", "e5", "1x", "-1", " 1"}) {
    EXPECT_FALSE(read_decimal_literal(text, error).has_value()) << text;
    EXPECT_EQ(error, "") << text;
  }
}

TEST(ExactSign, RationalsAreExact) {
  const SignDecision tiny = decide_sign(GiNaC::numeric(67, 10) * GiNaC::pow(10, -27), {});
  EXPECT_EQ(tiny.sign, 1);
  EXPECT_TRUE(tiny.decided);
  EXPECT_EQ(decide_sign(GiNaC::numeric(0), {}).sign, 0);
  EXPECT_TRUE(decide_sign(GiNaC::numeric(0), {}).decided);
}

TEST(ExactSign, PrecisionDecidesCloseCalls) {
  // pi - 3.14159265358979323847 ~ -7.4e-21: below the 17 digits of a double
  const GiNaC::ex close = GiNaC::Pi - GiNaC::numeric("314159265358979323847/100000000000000000000");
  const SignDecision negative = decide_sign(close, {});
  EXPECT_EQ(negative.sign, -1);
  EXPECT_TRUE(negative.decided);
  // 1 - cos(1e-13) ~ 5e-27 (an ex argument: GiNaC::cos of a numeric would round at once)
  const GiNaC::ex positive = 1 - GiNaC::cos(GiNaC::ex(GiNaC::numeric(1, 10000000) / 1000000));
  EXPECT_EQ(decide_sign(positive, {}).sign, 1);
}

TEST(ExactSign, ZeroNotSimplifiedIsUndecided) {
  const GiNaC::ex zero =
      GiNaC::pow(GiNaC::sin(GiNaC::Pi / 7), 2) + GiNaC::pow(GiNaC::cos(GiNaC::Pi / 7), 2) - 1;
  const SignDecision sign = decide_sign(zero, {});
  EXPECT_FALSE(sign.decided);
  EXPECT_EQ(sign.sign, 0);
  EXPECT_NE(sign.why.find("kMaxSignDigits"), std::string::npos) << sign.why;
}

TEST(ExactSign, PolesAndNonRealValues) {
  const GiNaC::realsymbol d("d");
  const SignDecision pole = decide_sign(1 / (d - 2), {{d, 2}});
  EXPECT_FALSE(pole.decided);
  EXPECT_EQ(pole.shown, "undefined");
  const SignDecision imaginary = decide_sign(GiNaC::asin(d), {{d, 2}});
  EXPECT_TRUE(imaginary.decided);
  EXPECT_FALSE(imaginary.real);
  EXPECT_EQ(imaginary.sign, 0);
}

}  // namespace
}  // namespace impactgen
