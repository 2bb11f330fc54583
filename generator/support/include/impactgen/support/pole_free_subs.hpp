// @file pole_free_subs.hpp: values substituted into an expression without letting GiNaC evaluate
// a pole. GiNaC throws from inside its evaluation (power::eval's "division by zero", log_eval's
// "log(0)"), with a message that names neither the expression nor the value, and leaks the
// nodes it was building; this substitution checks every rebuilt node first.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace impactgen {

// What substitute_pole_free found.
struct PoleFreeSubs {
  std::optional<GiNaC::ex> value;  // the substituted expression; nullopt at a pole
  GiNaC::ex pole;                  // at a pole: the subexpression (before substitution) there
  std::string why;                 // at a pole: "a division by zero", "log(0)", ...

  // at a pole: "log(d - 2) is log(0) at d = 2" (the values of the symbols of `pole` that `values`
  // gives); "" otherwise
  std::string describe(const GiNaC::exmap& values) const;
};

// Why GiNaC's evaluation of base^exponent would throw (power::eval: a zero base, an exponent of
// real part <= 0 other than 0), "" when it would not; exact or floating-point zeros alike.
std::string power_pole(const GiNaC::ex& base, const GiNaC::ex& exponent);

// Why GiNaC's evaluation of the function `name` (GiNaC's name) at `args` would throw, "" when
// it would not: log(0), tan and tanh at their poles, atan(+-I), atanh(+-1), atan2(0, 0).
std::string function_pole(const std::string& name, const std::vector<GiNaC::ex>& args);

// power_pole or function_pole of `node` (a power or a function) rebuilt with the operands `ops`
std::string evaluation_pole(const GiNaC::ex& node, const std::vector<GiNaC::ex>& ops);

// e.subs(values), rebuilt bottom-up; before a node is rebuilt with its substituted operands it is
// checked for the poles GiNaC's evaluation would throw on (evaluation_pole): at the first,
// nothing more is built and the pole is returned instead.
PoleFreeSubs substitute_pole_free(const GiNaC::ex& e, const GiNaC::exmap& values);

}  // namespace impactgen
