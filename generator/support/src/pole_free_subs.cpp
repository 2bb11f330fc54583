// @file pole_free_subs.cpp: substitution that stops before GiNaC would evaluate a pole.
#include "impactgen/support/pole_free_subs.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

namespace impactgen {
namespace {

using GiNaC::ex;

// true when `x` is a multiple of `unit` by an odd multiple of 1/2 (tan's poles for unit Pi, as
// tan_eval finds them: 60 x / unit an integer congruent to 30 modulo 60)
bool is_odd_half_multiple(const ex& x, const ex& unit) {
  const ex ratio = 60 * x / unit;
  if (!ratio.info(GiNaC::info_flags::integer)) return false;
  return GiNaC::mod(GiNaC::ex_to<GiNaC::numeric>(ratio), 60) == 30;
}

}  // namespace

std::string power_pole(const ex& base, const ex& exponent) {
  if (!base.is_zero() || !GiNaC::is_a<GiNaC::numeric>(exponent) || exponent.is_zero()) return {};
  const GiNaC::numeric re = GiNaC::real(GiNaC::ex_to<GiNaC::numeric>(exponent));
  if (re.is_negative()) return "a division by zero";
  if (re.is_zero()) return "0 to an imaginary power";
  return {};
}

std::string function_pole(const std::string& name, const std::vector<ex>& args) {
  const auto zero = [&](std::size_t i) { return args.size() > i && args[i].is_zero(); };
  const auto equal = [&](const ex& x) { return args.size() == 1 && args[0].is_equal(x); };
  if (name == "log" && zero(0)) return "log(0)";
  if (name == "tan" && args.size() == 1 && is_odd_half_multiple(args[0], GiNaC::Pi))
    return "tan at a pole";
  if (name == "tanh" && args.size() == 1 && is_odd_half_multiple(args[0], GiNaC::Pi * GiNaC::I))
    return "tanh at a pole";
  if (name == "atan" && (equal(GiNaC::I) || equal(-GiNaC::I))) return "atan at a pole";
  if (name == "atanh" && (equal(1) || equal(-1))) return "atanh at a pole";
  if (name == "atan2" && zero(0) && zero(1)) return "atan2(0, 0)";
  return {};
}

std::string evaluation_pole(const ex& node, const std::vector<ex>& ops) {
  if (GiNaC::is_a<GiNaC::power>(node)) return power_pole(ops.at(0), ops.at(1));
  if (GiNaC::is_a<GiNaC::function>(node))
    return function_pole(GiNaC::ex_to<GiNaC::function>(node).get_name(), ops);
  return {};
}

namespace {

// Hands out given operands in order: a node's map() asks for its operands in the order of op(i)
// (basic::map, container::map and expairseq::map alike), so this rebuilds it with them.
class GivenOperands : public GiNaC::map_function {
 public:
  explicit GivenOperands(const std::vector<ex>& ops) : ops_(ops) {}
  ex operator()(const ex&) override { return ops_.at(next_++); }

 private:
  const std::vector<ex>& ops_;
  std::size_t next_ = 0;
};

// the substitution, bottom-up; `out` receives the first pole
class Substitution {
 public:
  Substitution(const GiNaC::exmap& values, PoleFreeSubs& out) : values_(values), out_(out) {}

  // e with the values substituted, or e itself once a pole was found
  ex operator()(const ex& e) {
    if (!out_.why.empty()) return e;
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      const auto it = values_.find(e);
      return it == values_.end() ? e : it->second;
    }
    if (e.nops() == 0) return e;
    std::vector<ex> ops;
    bool changed = false;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      ops.push_back((*this)(e.op(i)));
      if (!out_.why.empty()) return e;
      changed = changed || !ops.back().is_equal(e.op(i));
    }
    if (!changed) return e;
    const std::string why = evaluation_pole(e, ops);
    if (!why.empty()) {
      out_.pole = e;
      out_.why = why;
      return e;
    }
    GivenOperands given(ops);
    return e.map(given);
  }

 private:
  const GiNaC::exmap& values_;
  PoleFreeSubs& out_;
};

// an expression printed for a message
std::string shown(const ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

}  // namespace

std::string PoleFreeSubs::describe(const GiNaC::exmap& values) const {
  if (why.empty()) return {};
  std::vector<std::string> at;  // sorted: GiNaC's order of the symbols may vary between runs
  for (const auto& [symbol, value] : values)
    if (pole.has(symbol)) at.push_back(shown(symbol) + " = " + shown(value));
  std::sort(at.begin(), at.end());
  const bool reciprocal = GiNaC::is_a<GiNaC::power>(pole) &&
                          GiNaC::is_a<GiNaC::numeric>(pole.op(1)) &&
                          GiNaC::ex_to<GiNaC::numeric>(pole.op(1)).is_negative();
  // 1/(d - 2) rather than GiNaC's (-2+d)^(-1)
  std::string text =
      (reciprocal ? "1/(" + shown(GiNaC::pow(pole.op(0), -pole.op(1))) + ")" : shown(pole)) +
      " is " + why;
  for (std::size_t i = 0; i < at.size(); ++i) text += (i == 0 ? " at " : ", ") + at[i];
  return text;
}

PoleFreeSubs substitute_pole_free(const ex& e, const GiNaC::exmap& values) {
  PoleFreeSubs out;
  Substitution substitute(values, out);
  const ex result = substitute(e);
  if (out.why.empty()) out.value = result;
  return out;
}

}  // namespace impactgen
