// @file bounded_evalf.cpp: bottom-up numeric evaluation with bounded arguments.
#include "impactgen/support/bounded_evalf.hpp"

#include <set>
#include <string>

#include "impactgen/support/input_limits.hpp"
#include "impactgen/support/pole_free_subs.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

// Thrown inside the evaluation when a value is undefined or an argument too large.
struct Unbounded {};

// the functions whose cost or result grows with the size of their argument
bool is_growing(const std::string& name) {
  static const std::set<std::string> names = {"exp", "sinh", "cosh", "sin", "cos", "tan"};
  return names.count(name) > 0;
}

// throws Unbounded when |x| exceeds the limit
void require_bounded(const numeric& x) {
  if (GiNaC::abs(x) > numeric(limits::kMaxEvaluationArgument)) throw Unbounded{};
}

// a numeric result of GiNaC's own evaluation, or Unbounded
numeric as_number(const ex& value) {
  if (!GiNaC::is_a<numeric>(value)) throw Unbounded{};
  return GiNaC::ex_to<numeric>(value);
}

// evaluates e bottom-up, checking the arguments of growing functions and powers
numeric evaluate(const ex& e) {
  if (GiNaC::is_a<numeric>(e)) return as_number(e.evalf());
  if (GiNaC::is_a<GiNaC::constant>(e)) return as_number(e.evalf());
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    const bool sum = GiNaC::is_a<GiNaC::add>(e);
    numeric out = sum ? 0 : 1;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const numeric x = evaluate(e.op(i));
      out = sum ? out + x : out * x;
    }
    return out;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    // an exact rational exponent stays exact: a negative base to the float 2.0 is complex in
    // CLN (exp(2 log(b)), a tiny imaginary part), to the integer 2 it is real
    const ex& written = e.op(1);
    const bool rational =
        GiNaC::is_a<numeric>(written) && GiNaC::ex_to<numeric>(written).is_rational();
    const numeric base = evaluate(e.op(0));
    const numeric exponent = rational ? GiNaC::ex_to<numeric>(written) : evaluate(written);
    if (!evaluation_pole(e, {base, exponent}).empty()) throw Unbounded{};  // before GiNaC throws
    if (base.is_zero()) return as_number(GiNaC::pow(base, exponent).evalf());
    // |log of the result| = |exponent * log(base)|
    require_bounded(exponent * GiNaC::log(GiNaC::abs(base)));
    return as_number(GiNaC::pow(base, exponent).evalf());
  }
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const auto& f = GiNaC::ex_to<GiNaC::function>(e);
    GiNaC::exvector args;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const numeric x = evaluate(e.op(i));
      if (is_growing(f.get_name())) require_bounded(x);
      args.push_back(x);
    }
    if (!evaluation_pole(e, args).empty()) throw Unbounded{};  // log(0.0): before GiNaC throws
    return as_number(GiNaC::function(f.get_serial(), args).evalf());
  }
  throw Unbounded{};  // a symbol or anything else not a constant
}

}  // namespace

std::optional<numeric> bounded_value_at(const ex& e, const GiNaC::exmap& point) {
  const PoleFreeSubs at_point = substitute_pole_free(e, point);
  if (!at_point.value) return std::nullopt;
  return bounded_evalf(*at_point.value);
}

std::optional<numeric> bounded_evalf(const ex& e) {
  try {
    return evaluate(e);
  } catch (const Unbounded&) {
    return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;  // a pole, an overflow
  }
}

}  // namespace impactgen
