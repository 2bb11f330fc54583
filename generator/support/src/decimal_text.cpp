// @file decimal_text.cpp: exact rationals as text (see the header).
#include "impactgen/support/decimal_text.hpp"

#include <cmath>
#include <sstream>

namespace impactgen {

using GiNaC::numeric;

std::string rational_text(const numeric& value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

std::string decimal_literal(const numeric& value, int digits) {
  if (value.is_zero()) return "0.0";
  const numeric magnitude = GiNaC::abs(value);
  // decimal exponent e with 10^e <= |value| < 10^(e+1): estimated from the bit lengths (off by
  // at most 1), then settled by exact comparisons, a step or two whatever the size
  const long bits = magnitude.numer().int_length() - magnitude.denom().int_length();
  long e = static_cast<long>(std::floor(static_cast<double>(bits) * 0.30102999566398120));
  auto ten_to = [](long k) { return GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), numeric(k))); };
  while (magnitude >= ten_to(e + 1)) ++e;
  while (magnitude < ten_to(e)) --e;
  // mantissa as an integer of `digits` digits, rounded half up (exact rational arithmetic)
  const numeric scaled = magnitude * ten_to(digits - 1 - e);
  numeric mantissa = GiNaC::iquo(scaled.numer() * 2 + scaled.denom(), scaled.denom() * 2);
  if (mantissa >= ten_to(digits)) {  // rounding carried into a new digit
    mantissa = GiNaC::iquo(mantissa, numeric(10));
    ++e;
  }
  std::string text = rational_text(mantissa);
  text = text.substr(0, 1) + "." + text.substr(1) + "e" + std::to_string(e);
  return value.is_negative() ? "-" + text : text;
}

}  // namespace impactgen
