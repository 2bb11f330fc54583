// @file exact_sign.hpp: the sign of a constant expression (a mass or a restitution bound at
// given parameter values), decided exactly for rationals and with increasing precision for the
// rest (pi - 314159/100000), up to limits::kMaxSignDigits digits.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace impactgen {

// What is known of the sign of a value.
struct SignDecision {
  int sign = 0;          // -1, 0 or +1; 0 also when undecided or not a real number
  bool decided = false;  // false: undefined there, or 0 to limits::kMaxSignDigits digits
  bool real = true;      // false: a non-real number (sqrt(-1)), sign 0, decided
  std::string shown;     // the value for a message ("-1.5e-21", "3/5", "undefined")
  std::string why;       // when not decided: why not
};

// The sign of `e` with `at` substituted (it must then be a constant). Rationals exactly; other
// values by evaluation at 30, 60, 120, ... digits until two precisions agree on 10 digits.
// Not a real number there: sign 0, decided. Undefined (a pole) or no agreement within
// limits::kMaxSignDigits digits: sign 0, not decided. Never throws.
SignDecision decide_sign(const GiNaC::ex& e, const GiNaC::exmap& at);

}  // namespace impactgen
