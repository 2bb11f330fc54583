// @file header_text_passes.hpp: the passes over the finished header text: each routine's
// `using std::f;` block narrowed to the functions it calls, and lines wrapped at 100 columns.
#pragma once

#include <string>

namespace impactgen {

// The block of `using std::f;` lines every generated routine starts with (before
// only_used_functions narrows it).
inline constexpr const char* kMathUsings =
    "  using std::abs; using std::acos; using std::asin; using std::atan; using std::atan2;\n"
    "  using std::cos; using std::cosh; using std::exp; using std::log; using std::pow;\n"
    "  using std::sin; using std::sinh; using std::sqrt; using std::tan; using std::tanh;\n"
    "  using std::copysign;\n";

// Replaces each routine's `block` of `using std::f;` lines by one line naming only the
// functions its body calls.
std::string only_used_functions(const std::string& text, const std::string& block);

// Breaks every line longer than 100 columns, deterministically. Code breaks at the last space
// before the limit that follows a comma or precedes + - && || (else * / =), continuing 4
// columns deeper; a comment breaks at its last space, continuing as a comment. Lines of the
// preprocessor or with string literals stay whole.
std::string wrap_long_lines(const std::string& text);

}  // namespace impactgen
