// @file reference_bound.cpp: the 50-digit reference and the running error bounds of
// reference_bound.hpp, rule by rule.
#include "reference_bound.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "impactgen/support/digits_guard.hpp"

namespace printer_oracle {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

// thrown inside an evaluation when the point is not admissible
struct NotAdmissible {};

constexpr double kHuge = 1e12;  // larger values are refused (the bounds would be meaningless)
// smaller non-zero values too: their products could leave the normal range of double, where a
// rounding is no longer relative (and their 50-digit value may be a cancelled zero)
constexpr double kTiny = 1e-100;
constexpr long kExactInteger = 1L << 24;  // scalar_literal's exact integers

// |v| in double
double magnitude(const numeric& v) { return std::abs(v.to_double()); }

// a real, finite, not huge value, or NotAdmissible
numeric admissible(const numeric& v) {
  if (!v.is_real()) throw NotAdmissible{};
  const double d = v.to_double();
  static const numeric tiny(kTiny);
  if (!std::isfinite(d) || std::abs(d) > kHuge || (!v.is_zero() && GiNaC::abs(v) < tiny))
    throw NotAdmissible{};
  return v;
}

// the value of a number at the working precision
numeric floating(const numeric& v) { return GiNaC::ex_to<numeric>(ex(v).evalf()); }

// the bound of a literal as scalar_literal prints it (reference_bound.hpp)
BoundedValue literal(const numeric& c) {
  BoundedValue out{floating(c), {}};
  const bool exact_integer = c.is_integer() && GiNaC::abs(c) <= kExactInteger;
  const bool small_ratio = GiNaC::abs(c.numer()) <= kExactInteger && c.denom() <= kExactInteger;
  for (std::size_t p = 0; p < kPrecisions; ++p) {
    const double u = kUnitRoundoff[p];
    out.error[p] = exact_integer ? 0
                   : small_ratio ? u * magnitude(c)
                                 : (u + kUnitRoundoff[1] + 1e-35) * magnitude(c);
  }
  return out;
}

// a deterministic order of operands (GiNaC's term order follows addresses): the bounds' double
// sums then do not depend on it
void sort_operands(std::vector<BoundedValue>& xs) {
  std::sort(xs.begin(), xs.end(), [](const BoundedValue& a, const BoundedValue& b) {
    if (a.error != b.error) return a.error < b.error;
    return a.value < b.value;
  });
}

// a sum of k terms in any order
BoundedValue sum(std::vector<BoundedValue> terms) {
  sort_operands(terms);
  BoundedValue out{0, {}};
  std::array<double, kPrecisions> magnitudes{};
  for (const BoundedValue& t : terms) {
    out.value = out.value + t.value;
    for (std::size_t p = 0; p < kPrecisions; ++p) {
      out.error[p] += t.error[p];
      magnitudes[p] += magnitude(t.value) + t.error[p];
    }
  }
  const double roundings = static_cast<double>(terms.size()) - 1;
  for (std::size_t p = 0; p < kPrecisions; ++p)
    out.error[p] += roundings * kUnitRoundoff[p] * magnitudes[p];
  out.value = admissible(out.value);
  return out;
}

// a product of n factors in any order (no cancellation in the bound: every term is positive)
BoundedValue product(std::vector<BoundedValue> factors) {
  sort_operands(factors);
  BoundedValue out{1, {}};
  for (const BoundedValue& f : factors) out.value = out.value * f.value;
  out.value = admissible(out.value);
  const double roundings = static_cast<double>(factors.size()) - 1;
  for (std::size_t p = 0; p < kPrecisions; ++p) {
    double upper = 1, propagated = 0;
    for (std::size_t i = 0; i < factors.size(); ++i) {
      double others = factors[i].error[p];
      for (std::size_t j = 0; j < factors.size(); ++j)
        if (j != i) others *= magnitude(factors[j].value) + factors[j].error[p];
      propagated += others;
      upper *= magnitude(factors[i].value) + factors[i].error[p];
    }
    out.error[p] = propagated + roundings * kUnitRoundoff[p] * upper;
  }
  return out;
}

// 1 / d, d at least half its magnitude away from 0 within its bound
BoundedValue reciprocal(const BoundedValue& d) {
  const double m = magnitude(d.value);
  BoundedValue out{0, {}};
  if (m == 0) throw NotAdmissible{};
  out.value = admissible(numeric(1) / d.value);
  for (std::size_t p = 0; p < kPrecisions; ++p) {
    if (m - d.error[p] < 0.5 * m) throw NotAdmissible{};  // near a pole
    const double propagated = d.error[p] / (m * (m - d.error[p]));
    out.error[p] = propagated + kUnitRoundoff[p] * (1 / m + propagated);
  }
  return out;
}

// b^n for a positive integer n: n copies of b multiplied
BoundedValue integer_power(const BoundedValue& b, long n) {
  return product(std::vector<BoundedValue>(static_cast<std::size_t>(n), b));
}

// sqrt(b), correctly rounded
BoundedValue square_root(const BoundedValue& b) {
  const double m = b.value.to_double();
  if (!b.value.is_real() || m <= 0) throw NotAdmissible{};
  BoundedValue out{admissible(GiNaC::sqrt(b.value)), {}};
  for (std::size_t p = 0; p < kPrecisions; ++p) {
    if (m - b.error[p] < 0.5 * m) throw NotAdmissible{};
    const double propagated = b.error[p] / (std::sqrt(m - b.error[p]) + std::sqrt(m));
    out.error[p] = propagated + kUnitRoundoff[p] * (std::sqrt(m) + propagated);
  }
  return out;
}

// a libm result: the propagated error plus c ulp of the result
void add_libm(BoundedValue& out, std::size_t p, double propagated) {
  out.error[p] =
      propagated + kLibmUlps * 2 * kUnitRoundoff[p] * (magnitude(out.value) + propagated);
}

// pow(b, y) for b > 0: |b^y - b^y*| <= |b^y| expm1(|y| rho + e_y (|log b| + rho))
BoundedValue libm_pow(const BoundedValue& b, const BoundedValue& y) {
  const double m = b.value.to_double();
  if (!b.value.is_real() || m <= 0) throw NotAdmissible{};
  BoundedValue out{admissible(GiNaC::ex_to<numeric>(GiNaC::pow(b.value, y.value).evalf())), {}};
  for (std::size_t p = 0; p < kPrecisions; ++p) {
    if (m - b.error[p] < 0.5 * m) throw NotAdmissible{};
    const double rho = b.error[p] / (m - b.error[p]);
    const double delta = magnitude(y.value) * rho + y.error[p] * (std::abs(std::log(m)) + rho);
    if (delta > 1) throw NotAdmissible{};
    add_libm(out, p, magnitude(out.value) * std::expm1(delta));
  }
  return out;
}

}  // namespace

std::optional<BoundedValue> ReferenceEvaluator::evaluate(const ex& e) {
  const impactgen::DigitsGuard digits(kReferenceDigits);
  try {
    return node(e);
  } catch (const NotAdmissible&) {
    return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;  // a pole GiNaC met
  }
}

BoundedValue ReferenceEvaluator::node(const ex& e) {
  auto found = memo_.find(e);
  if (found != memo_.end()) return found->second;
  BoundedValue value = uncached(e);
  for (double error : value.error)
    if (!std::isfinite(error)) throw NotAdmissible{};
  memo_.emplace(e, value);
  return value;
}

BoundedValue ReferenceEvaluator::uncached(const ex& e) {
  if (GiNaC::is_a<numeric>(e)) return literal(GiNaC::ex_to<numeric>(e));
  if (e.is_equal(GiNaC::Pi)) {
    BoundedValue out{GiNaC::ex_to<numeric>(GiNaC::Pi.evalf()), {}};
    for (std::size_t p = 0; p < kPrecisions; ++p)
      out.error[p] = (kUnitRoundoff[p] + kUnitRoundoff[1] + 1e-35) * magnitude(out.value);
    return out;
  }
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    auto input = point_.find(e);
    if (input != point_.end()) return {floating(GiNaC::ex_to<numeric>(input->second)), {}};
    auto definition = definitions_.find(e);
    if (definition != definitions_.end()) return node(definition->second);
    throw NotAdmissible{};  // a symbol without a value: not an expression of the oracle
  }
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    std::vector<BoundedValue> operands;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      // a coefficient -1 is a negation, exact
      if (GiNaC::is_a<GiNaC::mul>(e) && GiNaC::is_a<numeric>(e.op(i)) &&
          GiNaC::abs(GiNaC::ex_to<numeric>(e.op(i))) == 1) {
        operands.push_back({floating(GiNaC::ex_to<numeric>(e.op(i))), {}});
        continue;
      }
      operands.push_back(node(e.op(i)));
    }
    if (GiNaC::is_a<GiNaC::add>(e)) return sum(std::move(operands));
    // the exact factor -1 rounds nothing: it is not counted among the product's roundings
    numeric sign = 1;
    std::vector<BoundedValue> factors;
    for (BoundedValue& f : operands) {
      const bool unit =
          std::all_of(f.error.begin(), f.error.end(), [](double x) { return x == 0; }) &&
          GiNaC::abs(f.value) == 1;
      if (unit)
        sign = sign * f.value;
      else
        factors.push_back(std::move(f));
    }
    BoundedValue out = factors.empty() ? BoundedValue{1, {}} : product(std::move(factors));
    out.value = out.value * sign;
    return out;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) return power(e);
  if (GiNaC::is_a<GiNaC::function>(e)) return function(e);
  throw NotAdmissible{};
}

BoundedValue ReferenceEvaluator::power(const ex& e) {
  const BoundedValue base = node(e.op(0));
  const ex exponent = e.op(1);
  if (!GiNaC::is_a<numeric>(exponent) || !GiNaC::ex_to<numeric>(exponent).is_rational())
    return libm_pow(base, node(exponent));  // pow(b, y)
  const numeric r = GiNaC::ex_to<numeric>(exponent);
  const numeric a = GiNaC::abs(r);
  BoundedValue positive;
  if (a.is_integer()) {
    positive = integer_power(base, a.to_long());
  } else if ((a * 2).is_integer()) {
    const long whole = (a - numeric(1, 2)).to_long();
    // if/else, not ?: with a braced list in one branch: GCC 12's ASan reports a
    // stack-use-after-scope on the list's temporaries there
    if (whole == 0) {
      positive = square_root(base);
    } else {
      const BoundedValue integer_part = integer_power(base, whole);
      const BoundedValue root = square_root(base);
      positive = product({integer_part, root});
    }
  } else {
    positive = libm_pow(base, literal(a));  // pow(b, (Scalar(p) / Scalar(q)))
  }
  return r.is_negative() ? reciprocal(positive) : positive;
}

BoundedValue ReferenceEvaluator::function(const ex& e) {
  const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
  if (name == "atan2") {
    const BoundedValue y = node(e.op(0)), x = node(e.op(1));
    const double r = std::hypot(x.value.to_double(), y.value.to_double());
    if (!(r > 0)) throw NotAdmissible{};
    BoundedValue out{admissible(GiNaC::atan(y.value, x.value)), {}};
    for (std::size_t p = 0; p < kPrecisions; ++p) {
      const double box = x.error[p] + y.error[p];
      if (r - box < 0.5 * r) throw NotAdmissible{};
      // the branch cut along the negative x axis: y's computed sign must be its exact sign
      if (x.value.to_double() - x.error[p] <= 0 && magnitude(y.value) <= y.error[p])
        throw NotAdmissible{};
      add_libm(out, p, box / (r - box));
    }
    return out;
  }
  const BoundedValue x = node(e.op(0));
  const double m = x.value.to_double();
  std::function<double(double)> lipschitz;  // of f on [x - e, x + e], given e
  if (name == "sin" || name == "cos" || name == "atan" || name == "tanh" || name == "abs") {
    lipschitz = [](double) { return 1.0; };
  } else if (name == "tan") {
    lipschitz = [&](double err) {
      const double c = std::abs(std::cos(m));
      if (c - err < 0.5 * c) throw NotAdmissible{};
      return 1 / ((c - err) * (c - err));
    };
  } else if (name == "asin" || name == "acos") {
    lipschitz = [&](double err) {
      const double gap = 1 - std::abs(m);
      if (gap - err < 0.5 * gap) throw NotAdmissible{};
      const double edge = std::abs(m) + err;
      return 1 / std::sqrt(1 - edge * edge);
    };
  } else if (name == "sinh" || name == "cosh") {
    lipschitz = [&](double err) { return std::cosh(std::abs(m) + err); };
  } else if (name == "exp") {
    lipschitz = [&](double err) { return err > 0 ? std::exp(m) * std::expm1(err) / err : 0.0; };
  } else if (name == "log") {
    lipschitz = [&](double err) {
      if (m <= 0 || m - err < 0.5 * m) throw NotAdmissible{};
      return 1 / (m - err);
    };
  } else {
    throw NotAdmissible{};  // a function the oracle does not know: never written
  }
  const ex value =
      GiNaC::function(GiNaC::ex_to<GiNaC::function>(e).get_serial(), GiNaC::exvector{x.value})
          .evalf();
  if (!GiNaC::is_a<numeric>(value)) throw NotAdmissible{};
  BoundedValue out{admissible(GiNaC::ex_to<numeric>(value)), {}};
  for (std::size_t p = 0; p < kPrecisions; ++p) {
    const double propagated = lipschitz(x.error[p]) * x.error[p];
    if (name == "abs")
      out.error[p] = propagated;  // exact
    else
      add_libm(out, p, propagated);
  }
  return out;
}

}  // namespace printer_oracle
