// @file double_margin.hpp: whether a mass or a moment of inertia survives its evaluation in
// double: sqrt(2) - 1.4142135623730950488... (50 digits) is positive, but every double
// evaluation of it rounds to 0.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace impactgen {

// Why the positive constant `e` (with `at` substituted) is not a positive normal double with
// margin, or "" when it is. The rule: with x its value and B the first-order bound of the
// rounding error of evaluating it in double (each literal, parameter and operation rounded
// once, u = 2^-53; Higham's running error analysis), 2 B <= x, so that every evaluation order
// gives a double within a factor 2 of x; and 2^-1022 <= x / 2, 2 x <= DBL_MAX, so that those
// doubles are normal. Values that cannot be evaluated pass (other checks refuse them).
std::string double_margin_violation(const GiNaC::ex& e, const GiNaC::exmap& at);

}  // namespace impactgen
