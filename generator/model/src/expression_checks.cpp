// @file expression_checks.cpp: real derivatives, code-generation obstacles and real sampling.
#include "impactgen/model/expression_checks.hpp"

#include <cstdio>
#include <random>
#include <set>
#include <sstream>

#include "impactgen/support/bounded_evalf.hpp"
#include "impactgen/support/digits_guard.hpp"
#include "impactgen/support/input_limits.hpp"
#include "impactgen/support/pole_free_subs.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

constexpr int kSamples = 32;        // sampled configurations
constexpr long kSampleDigits = 20;  // working precision of a sample

// Replaces conjugate(g) by g everywhere in an expression.
struct DropConjugates : GiNaC::map_function {
  ex operator()(const ex& e) override {
    if (is_ex_the_function(e, GiNaC::conjugate_function)) return e.op(0).map(*this);
    return e.map(*this);
  }
};

// the GiNaC functions the code generator can spell (expression_dag.cpp)
const std::set<std::string>& generated_functions() {
  static const std::set<std::string> names = {"sin",  "cos",  "tan",   "asin",    "acos",
                                              "atan", "sinh", "cosh",  "tanh",    "exp",
                                              "log",  "abs",  "atan2", "copysign"};
  return names;
}

// an expression printed for a message
std::string shown(const ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

// a complex number for a message, to 6 significant digits
std::string shown_complex(const numeric& z) {
  char buffer[80];
  std::snprintf(buffer, sizeof buffer, "%.6g %c %.6g*I", GiNaC::real(z).to_double(),
                GiNaC::imag(z).is_negative() ? '-' : '+', GiNaC::abs(GiNaC::imag(z)).to_double());
  return buffer;
}

// the value at one sampled point; false when undefined there
bool sample_value(const ex& e, const GiNaC::exmap& point, numeric& out) {
  const auto value = bounded_value_at(e, point);
  if (!value) return false;
  out = *value;
  return true;
}

}  // namespace

ex real_derivative(const ex& e, const GiNaC::symbol& s) {
  DropConjugates drop;
  return drop(e.diff(s));
}

std::string code_generation_obstacle(const ex& e) {
  std::size_t nodes = 0;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (++nodes > limits::kMaxExpressionNodes)
      return "has more than " + std::to_string(limits::kMaxExpressionNodes) +
             " nodes (kMaxExpressionNodes, see Limits in docs/model-format.md); simplify it or "
             "split it";
    if (GiNaC::is_a<GiNaC::power>(*it) && it->op(0).is_zero())  // before diff throws on it
      return "raises 0 to a power that is not a number (0^f), which has no derivative: write "
             "it without the power of zero";
    if (GiNaC::is_a<GiNaC::fderivative>(*it))
      return "has no closed form (the derivative of a function in it)";
    if (GiNaC::is_a<GiNaC::function>(*it)) {
      const std::string name = GiNaC::ex_to<GiNaC::function>(*it).get_name();
      if (!generated_functions().count(name))
        return "needs the function '" + name + "', which the code generator cannot write";
    }
  }
  return {};
}

std::string real_somewhere(const ex& e, const SampleSpace& space) {
  const PoleFreeSubs substituted = substitute_pole_free(e, space.defaults);
  if (!substituted.value)
    return "has a pole " + space.values_phrase + ": " + substituted.describe(space.defaults);
  const ex at_defaults = *substituted.value;
  const DigitsGuard digits(kSampleDigits);
  std::mt19937 rng(20261216);  // fixed seed: the same samples on every run
  std::uniform_int_distribution<int> numerator(1, 160), scale(-3, 3), sign(0, 1);
  numeric first_value;
  bool any_defined = false;
  std::string first_point;
  for (int sample = 0; sample < kSamples; ++sample) {
    GiNaC::exmap point;
    std::string where;
    // every other sample puts all variables at one scale (sqrt(1 - x^2 - y^2 - z^2) needs all
    // small at once), the others draw a scale per variable
    const int common = scale(rng);
    for (const ex& v : space.variables) {
      const int power = sample % 2 == 0 ? common : scale(rng);
      const numeric x =
          numeric(sign(rng) ? numerator(rng) : -numerator(rng), 64) * numeric(10).power(power);
      point[v] = x;
      if (at_defaults.has(v)) where += (where.empty() ? "" : ", ") + shown(v) + " = " + shown(x);
    }
    numeric value;
    if (!sample_value(at_defaults, point, value)) continue;
    if (value.is_real()) return {};
    if (!any_defined) first_value = value, first_point = where;
    any_defined = true;
  }
  if (!any_defined)
    return "cannot be evaluated at any of " + std::to_string(kSamples) +
           " sampled configurations " + space.values_phrase +
           ": it is undefined there, or an "
           "argument of exp, sinh, cosh, sin, cos or tan (or the logarithm of a power) exceeds " +
           std::to_string(limits::kMaxEvaluationArgument) +
           " (kMaxEvaluationArgument, see Limits in docs/model-format.md)";
  return "is not a real number at any of " + std::to_string(kSamples) + " sampled configurations " +
         space.values_phrase + " (at " +
         (first_point.empty() ? std::string("the defaults") : first_point) + " it is " +
         shown_complex(first_value) + "); the generated routines would return NaN";
}

}  // namespace impactgen
