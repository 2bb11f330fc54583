// @file double_margin.cpp: the running error bound of a constant evaluated in double (see the
// header).
#include "impactgen/model/double_margin.hpp"

#include <cfloat>
#include <optional>
#include <sstream>

#include "impactgen/support/bounded_evalf.hpp"
#include "impactgen/support/digits_guard.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

constexpr int kDigits = 40;  // working precision of the values and bounds

// A value and the first-order bound of its rounding error in double.
struct Bounded {
  numeric value, error;
};

const numeric& unit_roundoff() {
  static const numeric u = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(2), -53));
  return u;
}

// |x|, or nullopt when x is not a real number
std::optional<numeric> magnitude(const std::optional<numeric>& x) {
  if (!x || !x->is_real()) return std::nullopt;
  return GiNaC::abs(*x);
}

// the value of e and its error bound, bottom-up; nullopt when a value is not a real number
std::optional<Bounded> bound(const ex& e) {
  const numeric& u = unit_roundoff();
  const std::optional<numeric> value = bounded_evalf(e);
  if (!value || !value->is_real()) return std::nullopt;
  if (GiNaC::is_a<numeric>(e)) {
    const numeric& x = GiNaC::ex_to<numeric>(e);
    const bool exact = x.is_integer() && GiNaC::abs(x) <= GiNaC::pow(numeric(2), 53);
    return Bounded{*value, exact ? numeric(0) : u * GiNaC::abs(*value)};
  }
  if (GiNaC::is_a<GiNaC::constant>(e)) return Bounded{*value, u * GiNaC::abs(*value)};
  std::vector<Bounded> parts;
  for (std::size_t i = 0; i < e.nops(); ++i) {
    const std::optional<Bounded> part = bound(e.op(i));
    if (!part) return std::nullopt;
    parts.push_back(*part);
  }
  const numeric n(static_cast<long>(parts.size()));
  if (GiNaC::is_a<GiNaC::add>(e)) {  // n - 1 roundings, each <= u sum |x_i|
    numeric error = 0, total = 0;
    for (const Bounded& p : parts) error += p.error, total += GiNaC::abs(p.value);
    return Bounded{*value, error + (n - 1) * u * total};
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {  // sum of |d/dx_i| err_i, n - 1 roundings
    numeric error = (n - 1) * u * GiNaC::abs(*value);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      numeric others = 1;
      for (std::size_t j = 0; j < parts.size(); ++j)
        if (j != i) others *= parts[j].value;
      error += GiNaC::abs(others) * parts[i].error;
    }
    return Bounded{*value, error};
  }
  // a power or a function f(a_1, ...): sum |df/da_i| err_i, and the rounding of f (a power
  // x^k multiplied out rounds |k| times)
  GiNaC::exvector symbols, values;
  ex generic;
  numeric roundings = 1;
  for (std::size_t i = 0; i < parts.size(); ++i) symbols.push_back(GiNaC::realsymbol());
  if (GiNaC::is_a<GiNaC::power>(e)) {
    generic = GiNaC::pow(symbols[0], symbols[1]);
    if (GiNaC::is_a<numeric>(e.op(1)) && GiNaC::ex_to<numeric>(e.op(1)).is_integer())
      roundings = GiNaC::abs(GiNaC::ex_to<numeric>(e.op(1)));
  } else if (GiNaC::is_a<GiNaC::function>(e)) {
    generic = GiNaC::function(GiNaC::ex_to<GiNaC::function>(e).get_serial(), symbols);
  } else {
    return std::nullopt;
  }
  GiNaC::exmap at;
  for (std::size_t i = 0; i < parts.size(); ++i) at[symbols[i]] = parts[i].value;
  numeric error = roundings * u * GiNaC::abs(*value);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].error.is_zero()) continue;
    const std::optional<numeric> slope =
        magnitude(bounded_evalf(generic.diff(GiNaC::ex_to<GiNaC::symbol>(symbols[i])).subs(at)));
    if (!slope) return std::nullopt;
    error += *slope * parts[i].error;
  }
  return Bounded{*value, error};
}

// x to 17 significant digits, for a message (fewer would be CLN's short or double floats,
// whose exponent range underflows)
std::string shown(const numeric& x) {
  const DigitsGuard digits(17);
  std::ostringstream out;
  out << GiNaC::ex(x).evalf();
  return out.str();
}

}  // namespace

std::string double_margin_violation(const ex& e, const GiNaC::exmap& at) {
  const DigitsGuard digits(kDigits);
  std::optional<Bounded> b;
  try {
    b = bound(e.subs(at));
  } catch (const std::exception&) {
    return {};  // undefined there: the sign checks report it
  }
  if (!b || !b->value.is_positive()) return {};
  const numeric smallest = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(2), -1022));
  const numeric largest(DBL_MAX);
  if (b->value < 2 * smallest || 2 * b->value > largest)
    return "its value " + shown(b->value) +
           " is not a normal double with a factor 2 of margin (2^-1021 to DBL_MAX / 2): "
           "rescale the model (other units)";
  if (2 * b->error > b->value)
    return "its value " + shown(b->value) + " is below twice the bound " + shown(b->error) +
           " of the rounding error of computing it in double (cancellation): a double "
           "evaluation may give 0 or a negative number; write it without cancellation (as "
           "2*sin(x/2)^2 for 1 - cos(x)) or as a number";
  return {};
}

}  // namespace impactgen
