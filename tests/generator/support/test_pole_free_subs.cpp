// @file test_pole_free_subs.cpp: substitution that finds the pole GiNaC would throw on (issue 20,
// finding 15), and the escape of control characters in messages (finding 16).
#include <gtest/gtest.h>

#include <string>

#include "impactgen/support/bounded_evalf.hpp"
#include "impactgen/support/pole_free_subs.hpp"
#include "impactgen/support/text_escape.hpp"

namespace {

using GiNaC::ex;

// the description of the pole of e at d = value, "" when there is none
std::string pole_at(const ex& e, const GiNaC::realsymbol& d, const GiNaC::numeric& value) {
  const GiNaC::exmap at{{d, value}};
  const impactgen::PoleFreeSubs out = impactgen::substitute_pole_free(e, at);
  EXPECT_EQ(out.value.has_value(), out.why.empty());
  return out.describe(at);
}

TEST(PoleFreeSubs, FindsThePolesGiNaCThrowsOn) {
  const GiNaC::realsymbol x("x"), d("d");
  EXPECT_EQ(pole_at(x / (d - 2), d, 2), "1/(-2+d) is a division by zero at d = 2");
  EXPECT_EQ(pole_at(x + x * GiNaC::log(d - 2), d, 2), "log(-2+d) is log(0) at d = 2");
  const GiNaC::exmap half_pi{{d, GiNaC::Pi / 2}};
  EXPECT_EQ(impactgen::substitute_pole_free(x + GiNaC::tan(d), half_pi).describe(half_pi),
            "tan(d) is tan at a pole at d = 1/2*Pi");
  EXPECT_EQ(pole_at(x + GiNaC::atan2(d - 1, d - 1), d, 1),
            "atan2(-1+d,-1+d) is atan2(0, 0) at d = 1");
  EXPECT_EQ(pole_at(x * GiNaC::pow(d, GiNaC::numeric(-3, 2)), d, 0),
            "1/(d^(3/2)) is a division by zero at d = 0");
}

TEST(PoleFreeSubs, SubstitutesLikeSubsElsewhere) {
  const GiNaC::realsymbol x("x"), d("d");
  const ex e = x / (d - 2) + x * GiNaC::log(d - 2) + GiNaC::tan(d) + GiNaC::atan2(x, d);
  const GiNaC::exmap at{{d, 3}};
  const impactgen::PoleFreeSubs out = impactgen::substitute_pole_free(e, at);
  ASSERT_TRUE(out.value);
  EXPECT_TRUE((*out.value - e.subs(at)).is_zero());
  EXPECT_TRUE(out.why.empty());
  EXPECT_EQ(out.describe(at), "");
  // only the poles of the values: 1/x stays a symbol's power
  EXPECT_TRUE(impactgen::substitute_pole_free(1 / x, at).value);
}

TEST(PoleFreeSubs, BoundedValueAtIsUndefinedAtAPole) {
  const GiNaC::realsymbol x("x");
  EXPECT_FALSE(impactgen::bounded_value_at(1 / x, {{x, 0}}));
  EXPECT_FALSE(impactgen::bounded_value_at(GiNaC::log(x), {{x, 0}}));
  // a floating-point zero: 1 * 1.0 - 1 is 0.0
  EXPECT_FALSE(impactgen::bounded_value_at(GiNaC::log(x * GiNaC::numeric(1.0) - 1), {{x, 1}}));
  const auto value = impactgen::bounded_value_at(1 / x, {{x, 4}});
  ASSERT_TRUE(value);
  EXPECT_EQ(*value, GiNaC::numeric(1, 4));
}

TEST(MessageSafe, ControlCharactersBecomeHexEscapes) {
  using impactgen::message_safe;
  EXPECT_EQ(message_safe("plain 'key' \xC3\xA9"), "plain 'key' \xC3\xA9");
  EXPECT_EQ(message_safe(std::string("a\x1b[31m") + '\0' + "b\nf.toml:1:1: error: x\x7f"),
            "a\\x1b[31m\\x00b\\x0af.toml:1:1: error: x\\x7f");
}

}  // namespace
