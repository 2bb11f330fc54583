// @file decimal_literal.hpp: the one bounded reader of decimal number literals, shared by the
// expression parser (model files) and the state reader (eval). It reads digits, an optional
// fraction and an optional exponent exactly into a rational and refuses, with a message that
// names the limit, literals beyond the limits of input_limits.hpp, before computing anything.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <string_view>

namespace impactgen {

// Reads `text`, all of it, as digits [ '.' digits ] [ ('e' | 'E') ['+' | '-'] digits ] (no
// sign; at least one digit before the exponent). Returns the exact value; nullopt with `error`
// empty when the text is not such a literal, nullopt with `error` set when it is one beyond the
// limits (digits, exponent, exact size): the reason, e.g. "it has 1200 digits, more than the
// limit of 1000 (...)". Takes time linear in the text.
std::optional<GiNaC::numeric> read_decimal_literal(std::string_view text, std::string& error);

// Reads `text`, all of it, as a run of decimal digits (an integer, no sign), with the same
// limits and contract as read_decimal_literal.
std::optional<GiNaC::numeric> read_integer_literal(std::string_view text, std::string& error);

// True when the numerator and the denominator of a rational `value` have at most
// limits::kMaxExactNumberBits bits (true for non-rational numbers: they are not exact).
bool within_exact_size(const GiNaC::numeric& value);

// The message for an exact number beyond limits::kMaxExactNumberBits: "`what` is too large to
// compute exactly (...)".
std::string exact_size_message(const std::string& what);

}  // namespace impactgen
