// @file expression_parser.hpp: tokenizer and recursive-descent parser turning the math strings of a
// model file into exact GiNaC expressions, with exact source positions in every error.
//
// Grammar (whitespace, tabs and newlines are ignored between tokens):
//   expr    := term (('+' | '-') term)*
//   term    := unary (('*' | '/') unary)*
//   unary   := ('-' | '+') unary | power
//   power   := primary ('^' unary)?          -- right-associative, -x^2 = -(x^2), 2^-1 allowed
//   primary := number | identifier | identifier '(' [expr (',' expr)*] ')' | '(' expr ')'
// Numbers (12, 0.1, .5, 1., 1e-3, 2.5E+2) become exact rationals, never floating point.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "impactgen/model/diagnostics.hpp"

namespace impactgen {

// What names an expression may use: every name maps to a GiNaC expression (usually a realsymbol).
using SymbolMap = std::map<std::string, GiNaC::ex, std::less<>>;

// The names an expression may refer to, plus an optional hook for extra functions.
struct ExpressionContext {
  // Names allowed in the expression; may be null (no names at all).
  const SymbolMap* symbols = nullptr;
  // Extra functions (e.g. `dot(x)`), tried after the built-in functions: given the name and the
  // argument expressions, returns the value, or nullopt when the name is not handled (reported as
  // "unsupported function"). An exception thrown here is reported as "cannot evaluate: <what()>"
  // at the function name. May be empty.
  std::function<std::optional<GiNaC::ex>(std::string_view name, const std::vector<GiNaC::ex>& args)>
      extra_function;
};

// Parses `text`, whose first character sits at `origin` in the model file (1-based line/column;
// columns count bytes, a '\n' in the text starts a new line at column 1). On failure records an
// error in `diags` (the first one found) and returns nullopt. Never throws.
std::optional<GiNaC::ex> parse_expression(std::string_view text, SourcePos origin,
                                          const ExpressionContext& context, Diagnostics& diags);

// Names of the built-in functions (sqrt, sin, ..., atan2, hypot, pow), in a fixed order.
const std::vector<std::string>& builtin_function_names();

// Names of the built-in constants (only `pi`).
const std::vector<std::string>& builtin_constant_names();

}  // namespace impactgen
