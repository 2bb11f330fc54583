// @file decimal_literal.cpp: exact, bounded reading of decimal literals (see the header).
#include "impactgen/model/decimal_literal.hpp"

#include <cln/integer.h>

#include "impactgen/support/input_limits.hpp"

namespace impactgen {
namespace {

// true for an ASCII decimal digit
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// the message for a literal with more digits than the limit
std::string too_many_digits(std::size_t count) {
  return "it has " + std::to_string(count) + " digits, more than the limit of " +
         std::to_string(limits::kMaxLiteralDigits) +
         " (kMaxLiteralDigits, see Limits in docs/model-format.md); round it";
}

// the exact value digits * 10^scale, refused when beyond limits::kMaxExactNumberBits
std::optional<GiNaC::numeric> scaled(const std::string& digits, long scale, std::string& error) {
  const GiNaC::numeric mantissa(cln::cl_I(digits.c_str()));
  // |scale| <= kMaxLiteralExponent + kMaxLiteralDigits: 10^scale is cheap to compute
  const GiNaC::numeric value =
      scale == 0 ? mantissa : mantissa * GiNaC::numeric(10).power(GiNaC::numeric(scale));
  if (!within_exact_size(value)) {
    error = exact_size_message("its value");
    return std::nullopt;
  }
  return value;
}

}  // namespace

std::optional<GiNaC::numeric> read_decimal_literal(std::string_view text, std::string& error) {
  error.clear();
  std::string digits;
  long fraction_digits = 0;
  bool seen_point = false;
  std::size_t i = 0;
  for (; i < text.size() && text[i] != 'e' && text[i] != 'E'; ++i) {
    const char c = text[i];
    if (c == '.') {
      if (seen_point) return std::nullopt;
      seen_point = true;
    } else if (is_digit(c)) {
      if (digits.size() < limits::kMaxLiteralDigits + 1) digits += c;
      if (seen_point) ++fraction_digits;
    } else {
      return std::nullopt;
    }
  }
  if (digits.empty()) return std::nullopt;
  long exponent = 0;
  bool exponent_too_large = false;
  if (i < text.size()) {  // exponent part: [eE][+-]?digits
    ++i;
    bool negative = false;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
    if (i == text.size()) return std::nullopt;
    for (; i < text.size(); ++i) {
      if (!is_digit(text[i])) return std::nullopt;
      if (!exponent_too_large) exponent = exponent * 10 + (text[i] - '0');
      if (exponent > limits::kMaxLiteralExponent) exponent_too_large = true;
    }
    if (negative) exponent = -exponent;
  }
  std::size_t count = 0;  // every digit written, before and after the point
  for (std::size_t k = 0; k < text.size() && text[k] != 'e' && text[k] != 'E'; ++k)
    count += is_digit(text[k]);
  if (count > limits::kMaxLiteralDigits) {
    error = too_many_digits(count);
    return std::nullopt;
  }
  if (exponent_too_large) {
    error = "its exponent is beyond the limit of +-" + std::to_string(limits::kMaxLiteralExponent) +
            " (kMaxLiteralExponent, see Limits in docs/model-format.md); write the value in "
            "other units";
    return std::nullopt;
  }
  return scaled(digits, exponent - fraction_digits, error);
}

std::optional<GiNaC::numeric> read_integer_literal(std::string_view text, std::string& error) {
  error.clear();
  if (text.empty()) return std::nullopt;
  for (char c : text)
    if (!is_digit(c)) return std::nullopt;
  if (text.size() > limits::kMaxLiteralDigits) {
    error = too_many_digits(text.size());
    return std::nullopt;
  }
  return scaled(std::string(text), 0, error);
}

bool within_exact_size(const GiNaC::numeric& value) {
  if (!value.is_rational()) return true;
  return value.numer().int_length() <= limits::kMaxExactNumberBits &&
         value.denom().int_length() <= limits::kMaxExactNumberBits;
}

std::string exact_size_message(const std::string& what) {
  return what + " is too large to compute exactly (a numerator or denominator of more than " +
         std::to_string(limits::kMaxExactNumberBits) +
         " bits, about 1233 decimal digits: kMaxExactNumberBits, see Limits in "
         "docs/model-format.md); write the model in other units";
}

}  // namespace impactgen
