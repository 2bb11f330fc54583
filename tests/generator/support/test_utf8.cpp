// @file test_utf8.cpp: the UTF-8 validator the model reader runs before toml11.
#include <gtest/gtest.h>

#include <string>

#include "impactgen/support/utf8.hpp"

namespace {

constexpr auto npos = std::string_view::npos;

TEST(Utf8, WellFormedTextHasNoInvalidByte) {
  EXPECT_EQ(impactgen::first_invalid_utf8(""), npos);
  EXPECT_EQ(impactgen::first_invalid_utf8("name = \"x\"\n"), npos);
  // 2-, 3- and 4-byte sequences at the edges of their ranges: U+0080, U+07FF, U+0800, U+D7FF,
  // U+E000, U+FFFF, U+10000, U+10FFFF
  EXPECT_EQ(
      impactgen::first_invalid_utf8("\xC2\x80\xDF\xBF\xE0\xA0\x80\xED\x9F\xBF"
                                    "\xEE\x80\x80\xEF\xBF\xBF\xF0\x90\x80\x80\xF4\x8F\xBF\xBF"),
      npos);
}

TEST(Utf8, ReportsTheOffsetOfTheFirstIllFormedSequence) {
  EXPECT_EQ(impactgen::first_invalid_utf8("a = '\xAB'"), 5u);                // lone continuation
  EXPECT_EQ(impactgen::first_invalid_utf8("ab\xC0\xAF"), 2u);                // overlong '/'
  EXPECT_EQ(impactgen::first_invalid_utf8("\xE0\x9F\xBF"), 0u);              // overlong 3-byte
  EXPECT_EQ(impactgen::first_invalid_utf8("x\xED\xA0\x80"), 1u);             // surrogate U+D800
  EXPECT_EQ(impactgen::first_invalid_utf8("\xF4\x90\x80\x80"), 0u);          // beyond U+10FFFF
  EXPECT_EQ(impactgen::first_invalid_utf8("\xF5\x80\x80\x80"), 0u);          // no such lead byte
  EXPECT_EQ(impactgen::first_invalid_utf8("ok\xE2\x82"), 2u);                // truncated at the end
  EXPECT_EQ(impactgen::first_invalid_utf8(std::string("a\0b\xFF", 4)), 3u);  // NUL is valid
}

}  // namespace
