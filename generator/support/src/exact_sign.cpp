// @file exact_sign.cpp: signs of constants decided exactly or with enough precision.
#include "impactgen/support/exact_sign.hpp"

#include <sstream>

#include "impactgen/support/bounded_evalf.hpp"
#include "impactgen/support/digits_guard.hpp"
#include "impactgen/support/input_limits.hpp"
#include "impactgen/support/pole_free_subs.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

// a value for a message: as written when short, else to 17 significant digits
std::string shown(const ex& x) {
  std::ostringstream out;
  out << x;
  if (out.str().size() <= 40) return out.str();
  const DigitsGuard digits(17);
  std::ostringstream rounded;
  rounded << x.evalf();
  return rounded.str();
}

// `value` evaluated with `digits` significant digits, or false when it is not a number
bool evaluated(const ex& value, long digits, numeric& out) {
  const DigitsGuard guard(digits);
  const auto v = bounded_evalf(value);
  if (!v) return false;
  out = *v;
  return true;
}

}  // namespace

SignDecision decide_sign(const ex& e, const GiNaC::exmap& at) {
  SignDecision out;
  const PoleFreeSubs substituted = substitute_pole_free(e, at);
  if (!substituted.value)
    return {0, false, true, "undefined", "it has a pole: " + substituted.describe(at)};
  try {
    const ex value = *substituted.value;
    if (GiNaC::is_a<numeric>(value) && GiNaC::ex_to<numeric>(value).is_rational()) {
      const numeric& x = GiNaC::ex_to<numeric>(value);
      out = {x.is_zero() ? 0 : x.is_positive() ? 1 : -1, true, true, shown(x), {}};
      return out;
    }
    numeric previous;
    if (!evaluated(value, 30, previous)) {
      out.shown = "undefined";
      out.why = "it does not evaluate to a number";
      return out;
    }
    for (long digits = 60; digits <= 2 * limits::kMaxSignDigits; digits *= 2) {
      numeric current;
      if (!evaluated(value, std::min(digits, limits::kMaxSignDigits), current)) break;
      if (!current.is_real() && !GiNaC::imag(current).is_zero()) {
        out = {0, true, false, shown(value), {}};
        return out;
      }
      const numeric re = GiNaC::real(current), before = GiNaC::real(previous);
      const bool agree = !re.is_zero() && !before.is_zero() &&
                         re.is_positive() == before.is_positive() &&
                         GiNaC::abs(re - before) <= GiNaC::abs(re) * numeric(1, 10000000000LL);
      if (agree) {
        out = {re.is_positive() ? 1 : -1, true, true, shown(re), {}};
        return out;
      }
      previous = current;
      if (digits >= limits::kMaxSignDigits) break;
    }
    out.shown = "0 to " + std::to_string(limits::kMaxSignDigits) + " digits";
    out.why = "its sign is not decided at " + std::to_string(limits::kMaxSignDigits) +
              " significant digits (kMaxSignDigits, see Limits in docs/model-format.md): it is "
              "0 or closer to 0 than that; write it exactly";
  } catch (const std::exception& x) {
    out = {0, false, true, "undefined", std::string("it cannot be evaluated: ") + x.what()};
  }
  return out;
}

}  // namespace impactgen
