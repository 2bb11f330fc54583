// @file bounded_evalf.hpp: numeric evaluation of a constant expression that refuses the
// arguments CLN would spend time or memory proportional to their size on (exp of 10^400000,
// the sine of 10^(10^6)), so that sampling user expressions ends within seconds.
#pragma once

#include <ginac/ginac.h>

#include <optional>

namespace impactgen {

// The value of `e` (numbers, pi, +, *, ^ and the built-in functions only) at GiNaC::Digits,
// or nullopt when it is undefined (a pole, a symbol left) or when an argument of exp, sinh,
// cosh, sin, cos or tan, or the logarithm of a power, exceeds limits::kMaxEvaluationArgument in
// magnitude. An exact rational exponent stays exact, so an integer power of a negative real is
// real. Never throws.
std::optional<GiNaC::numeric> bounded_evalf(const GiNaC::ex& e);

// bounded_evalf of `e` with `point` substituted without GiNaC evaluating a pole
// (pole_free_subs.hpp): nullopt at a pole too. Never throws.
std::optional<GiNaC::numeric> bounded_value_at(const GiNaC::ex& e, const GiNaC::exmap& point);

}  // namespace impactgen
