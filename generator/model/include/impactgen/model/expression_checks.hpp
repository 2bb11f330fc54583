// @file expression_checks.hpp: the checks of a parsed user expression that need more than its
// text: real derivatives (conjugate(f) = f), whether code can be generated for it and for its
// derivatives (supported functions, size), and whether it is real and defined anywhere.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace impactgen {

// d e / d s for a real expression: GiNaC writes the derivative of abs(f) with conjugate(f),
// which it cannot drop unless f is known real; every value the model uses is real (the checker
// refuses the rest), so conjugate(g) is replaced by g.
GiNaC::ex real_derivative(const GiNaC::ex& e, const GiNaC::symbol& s);

// Why code cannot be generated for `e`, "" when it can: more than limits::kMaxExpressionNodes
// nodes, a function the code generator has no spelling for, an unevaluated derivative, a power
// of zero (0^x: GiNaC would throw differentiating it).
std::string code_generation_obstacle(const GiNaC::ex& e);

// Where an expression is sampled: the variables it may depend on (coordinates, velocities,
// the time) and the parameters' default values.
struct SampleSpace {
  std::vector<GiNaC::ex> variables;  // symbols (realsymbols: kept as ex, not sliced)
  GiNaC::exmap defaults;
  // how the messages name those values: "with the frozen value of 'd' (--freeze)" when a value
  // comes from --freeze
  std::string values_phrase = "with the default parameters";
};

// "" when `e` is defined and real at the default parameters for at least one of a fixed set of
// sampled values of the variables (random rationals of magnitudes 10^-6 to 10^6, all at one
// scale in every other sample, drawn the same way on every run); else why not: "has a pole with
// the default parameters: log(d - 2) is log(0) at d = 2" (found without GiNaC throwing,
// pole_free_subs.hpp), "cannot be evaluated at any of the N sampled
// configurations ..." (bounded_evalf.hpp) or "is not a real number at any of the N sampled
// configurations (...)".
std::string real_somewhere(const GiNaC::ex& e, const SampleSpace& space);

}  // namespace impactgen
