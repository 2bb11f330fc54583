// @file expression_dag.cpp: DAG construction, canonical ordering, CSE and C++ printing.
#include "impactgen/codegen/expression_dag.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "impactgen/support/decimal_text.hpp"
#include "impactgen/support/hashing.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

// functions the printer knows, with their C++ spelling
const std::map<std::string, std::string>& function_spellings() {
  static const std::map<std::string, std::string> names = {
      {"sin", "sin"},     {"cos", "cos"},          {"tan", "tan"},   {"asin", "asin"},
      {"acos", "acos"},   {"atan", "atan"},        {"sinh", "sinh"}, {"cosh", "cosh"},
      {"tanh", "tanh"},   {"exp", "exp"},          {"log", "log"},   {"abs", "abs"},
      {"atan2", "atan2"}, {"copysign", "copysign"}};
  return names;
}

class DagBuilder {
 public:
  DagBuilder(const InputNames& inputs, const GiNaC::exmap& definitions, const GiNaC::exset& grouped)
      : inputs_(inputs), definitions_(definitions), grouped_(grouped) {}

  std::vector<Node> nodes;
  std::map<NodeId, std::string> definition_names;  // a node -> the name of a definition of it

  // node for a GiNaC expression (memoised per expression)
  NodeId convert(const ex& e) {
    auto memo = memo_.find(e);
    if (memo != memo_.end()) return memo->second;
    const NodeId id = convert_uncached(e);
    memo_.emplace(e, id);
    return id;
  }

  // total order on nodes that depends only on structure
  bool less(NodeId a, NodeId b) const {
    if (a == b) return false;
    const Node& x = nodes[a];
    const Node& y = nodes[b];
    if (x.hash != y.hash) return x.hash < y.hash;
    if (x.kind != y.kind) return x.kind < y.kind;
    if (x.text != y.text) return x.text < y.text;
    if (x.children.size() != y.children.size()) return x.children.size() < y.children.size();
    for (std::size_t i = 0; i < x.children.size(); ++i) {
      if (x.children[i] != y.children[i]) return less(x.children[i], y.children[i]);
    }
    return false;
  }

 private:
  NodeId convert_uncached(const ex& e) {
    if (GiNaC::is_a<numeric>(e)) {
      const numeric& value = GiNaC::ex_to<numeric>(e);
      if (!value.is_rational())
        throw std::runtime_error("internal: non-rational number in a formula");
      return make(NodeKind::number, rational_text(value), value, {});
    }
    if (GiNaC::is_a<GiNaC::constant>(e)) {
      if (e.is_equal(GiNaC::Pi)) return make(NodeKind::number, "pi", 0, {});
      throw std::runtime_error("internal: unsupported constant in a formula");
    }
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      auto input = inputs_.find(e);
      if (input != inputs_.end()) return make(NodeKind::input, input->second, 0, {});
      auto def = definitions_.find(e);
      if (def != definitions_.end()) {
        const NodeId value = convert(def->second);
        const NodeId node = !grouped_.count(e) || nodes[value].kind == NodeKind::number ||
                                    nodes[value].kind == NodeKind::input ||
                                    nodes[value].kind == NodeKind::group
                                ? value
                                : make(NodeKind::group, "", 0, {value});
        // the definition's name (the paper's: inv_m_*, a_*, R_*, ...) for a temporary of this
        // node; of several, the least, so that the choice does not depend on GiNaC's order
        const std::string name = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
        auto [slot, inserted] = definition_names.emplace(node, name);
        if (!inserted && name < slot->second) slot->second = name;
        return node;
      }
      throw std::runtime_error("internal: symbol '" + GiNaC::ex_to<GiNaC::symbol>(e).get_name() +
                               "' is neither an input nor defined");
    }
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
      const NodeKind kind = GiNaC::is_a<GiNaC::add>(e) ? NodeKind::add : NodeKind::mul;
      std::vector<NodeId> children;
      for (std::size_t i = 0; i < e.nops(); ++i) children.push_back(convert(e.op(i)));
      return make_commutative(kind, children);
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
      const NodeId base = convert(e.op(0));
      const ex exponent = e.op(1);
      if (GiNaC::is_a<numeric>(exponent) && GiNaC::ex_to<numeric>(exponent).is_rational())
        return make_power(base, GiNaC::ex_to<numeric>(exponent));
      return make(NodeKind::function, "pow", 0, {base, convert(exponent)});
    }
    if (GiNaC::is_a<GiNaC::function>(e)) {
      const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
      if (!function_spellings().count(name))
        throw std::runtime_error("cannot generate code for the function '" + name + "'");
      std::vector<NodeId> args;
      for (std::size_t i = 0; i < e.nops(); ++i) args.push_back(convert(e.op(i)));
      return make_function(name, std::move(args));
    }
    std::ostringstream s;
    s << e;
    throw std::runtime_error("cannot generate code for '" + s.str() + "'");
  }

  // true for a rational number node (not pi)
  bool is_rational_number(NodeId id) const {
    return nodes[id].kind == NodeKind::number && nodes[id].text != "pi";
  }

  // a sign wrapper is the product -1 * X that make_sum uses for a negated canonical sum
  std::optional<NodeId> sign_wrapped(NodeId id) const {
    const Node& n = nodes[id];
    if (n.kind != NodeKind::mul || n.children.size() != 2) return std::nullopt;
    for (std::size_t i = 0; i < 2; ++i)
      if (is_rational_number(n.children[i]) && nodes[n.children[i]].value == -1)
        return n.children[1 - i];
    return std::nullopt;
  }

  // x^p; (-X)^n for integer n is rewritten to X^n or -(X^n) so the sign of a sum under an even
  // power (GiNaC picks (x-y)^2 or (y-x)^2 by hash order) cannot change the output
  NodeId make_power(NodeId base, const numeric& exponent) {
    if (auto inner = sign_wrapped(base); inner && exponent.is_integer()) {
      const NodeId p = make_power(*inner, exponent);
      return exponent.is_even() ? p : make_commutative(NodeKind::mul, {make_number(-1), p});
    }
    if (exponent == 1) return base;
    // a number to an integer power is folded (a definition that is 0, squared, printed
    // Scalar(0) * Scalar(0)); 0 to a negative power stays, to be printed as the pole it is
    if (is_rational_number(base) && exponent.is_integer() &&
        !(nodes[base].value.is_zero() && exponent.is_negative()))
      return make_number(GiNaC::pow(nodes[base].value, exponent));
    return make(NodeKind::power, rational_text(exponent), exponent, {base});
  }

  // f(args); the parity of odd and even functions removes a leading minus sign of the argument
  // (GiNaC extracts it or not depending on term order)
  NodeId make_function(const std::string& name, std::vector<NodeId> args) {
    static const std::set<std::string> even = {"cos", "cosh", "abs"};
    static const std::set<std::string> odd = {"sin", "tan", "sinh", "tanh", "asin", "atan"};
    if (args.size() == 1 && (even.count(name) || odd.count(name))) {
      if (auto inner = sign_wrapped(args[0])) {
        const NodeId f = make_function(name, {*inner});
        return even.count(name) ? f : make_commutative(NodeKind::mul, {make_number(-1), f});
      }
    }
    return make(NodeKind::function, name, 0, std::move(args));
  }

  // -t for a term of a sum
  NodeId negate(NodeId id) {
    if (is_rational_number(id)) return make_number(-nodes[id].value);
    return make_commutative(NodeKind::mul, {make_number(-1), id});
  }

  // sums and products: constants folded, sign wrappers lifted into the product's coefficient,
  // children sorted; a sum is stored as the canonical one of S and -S (see make_power)
  NodeId make_commutative(NodeKind kind, const std::vector<NodeId>& children) {
    std::vector<NodeId> flat;
    numeric constant = kind == NodeKind::add ? 0 : 1;
    for (NodeId c : children) {
      if (is_rational_number(c)) {
        constant = kind == NodeKind::add ? constant + nodes[c].value : constant * nodes[c].value;
      } else if (auto inner = kind == NodeKind::mul ? sign_wrapped(c) : std::nullopt) {
        constant = -constant;
        flat.push_back(*inner);
      } else if (kind == NodeKind::mul && nodes[c].kind == NodeKind::mul) {
        // products are flat multisets: whether GiNaC nested a factor (a definition, or a sign
        // taken out of a sum) must not change the structure, hence the hashes and the order
        for (NodeId g : nodes[c].children) {
          if (is_rational_number(g))
            constant *= nodes[g].value;
          else
            flat.push_back(g);
        }
      } else {
        flat.push_back(c);
      }
    }
    if (kind == NodeKind::mul && constant.is_zero()) return make_number(0);
    if (kind == NodeKind::mul) {
      bool changed = false;
      flat = merged_powers(flat, constant, changed);
      // a merged power that became a product ((x y)^(1/2) (x y)^(1/2)) is flattened again
      if (changed) {
        flat.push_back(make_number(constant));
        return make_commutative(kind, flat);
      }
    } else {
      // equal terms: x + x -> 2 x (definitions inlined side by side produce them)
      std::sort(flat.begin(), flat.end());
      std::vector<NodeId> merged;
      for (std::size_t i = 0; i < flat.size();) {
        std::size_t j = i;
        while (j < flat.size() && flat[j] == flat[i]) ++j;
        const long count = static_cast<long>(j - i);
        merged.push_back(
            count == 1 ? flat[i] : make_commutative(NodeKind::mul, {make_number(count), flat[i]}));
        i = j;
      }
      flat = std::move(merged);
    }
    if ((kind == NodeKind::add && !constant.is_zero()) ||
        (kind == NodeKind::mul && constant != 1) || flat.empty())
      flat.push_back(make_number(constant));
    if (flat.size() == 1) return flat[0];
    std::sort(flat.begin(), flat.end(), [this](NodeId a, NodeId b) { return less(a, b); });
    if (kind == NodeKind::mul) return make(kind, "", 0, std::move(flat));
    // the sum and its negation: keep the smaller in the structural order
    const NodeId sum = make(kind, "", 0, flat);
    std::vector<NodeId> negated;
    negated.reserve(flat.size());
    for (NodeId c : flat) negated.push_back(negate(c));
    std::sort(negated.begin(), negated.end(), [this](NodeId a, NodeId b) { return less(a, b); });
    const NodeId negated_sum = make(kind, "", 0, std::move(negated));
    // prefer fewer negative terms (reads naturally), then the structural order
    const std::size_t minus_sum = negative_terms(sum), minus_negated = negative_terms(negated_sum);
    if (minus_sum < minus_negated || (minus_sum == minus_negated && !less(negated_sum, sum)))
      return sum;
    return make(NodeKind::mul, "", 0, sorted({make_number(-1), negated_sum}));
  }

  // The factors of a product with the powers of each base merged, x x -> x^2, x^a x^b ->
  // x^(a+b), also where GiNaC wrote the base once as S and once as -S, as its hash-seeded term
  // order picks ((y - x)^(-1/2) (x - y)^(-1) one run, (y - x)^(-3/2) another): S^k = (-1)^k (-S)^k
  // for an integer k, so they merge in the orientation of the non-integer powers, the sign going
  // to `constant`. `regrouped` is set when a merged power is itself a product.
  std::vector<NodeId> merged_powers(const std::vector<NodeId>& factors, numeric& constant,
                                    bool& regrouped) {
    // the powers of one base S: exponents summed per orientation, S (index 0) and -S (index 1)
    struct BaseGroup {
      std::array<std::optional<NodeId>, 2> base;
      std::array<numeric, 2> exponent{0, 0};
      std::array<bool, 2> fractional{false, false};
    };
    std::map<NodeId, BaseGroup> groups;
    std::vector<NodeId> keys;
    for (NodeId c : factors) {
      const bool is_power = nodes[c].kind == NodeKind::power;
      const NodeId base = is_power ? nodes[c].children[0] : c;
      const numeric exponent = is_power ? nodes[c].value : numeric(1);
      const std::optional<NodeId> inner = sign_wrapped(base);
      const NodeId key = inner ? *inner : base;
      const std::size_t side = inner ? 1 : 0;
      auto [slot, inserted] = groups.try_emplace(key);
      if (inserted) keys.push_back(key);
      slot->second.base[side] = base;
      slot->second.exponent[side] += exponent;
      slot->second.fractional[side] = slot->second.fractional[side] || !exponent.is_integer();
    }
    std::vector<NodeId> merged;
    for (NodeId key : keys) {
      BaseGroup& g = groups.at(key);
      if (g.base[0] && g.base[1] && !(g.fractional[0] && g.fractional[1])) {
        // the integer side joins the other: (+-S)^k = (-1)^k (-+S)^k
        const std::size_t from = g.fractional[1] ? 0 : 1, to = 1 - from;
        if (!g.exponent[from].is_even()) constant = -constant;
        g.exponent[to] += g.exponent[from];
        g.base[from].reset();
      }
      for (std::size_t side = 0; side < 2; ++side) {
        if (!g.base[side] || g.exponent[side].is_zero()) continue;
        const NodeId p = make_power(*g.base[side], g.exponent[side]);
        if (auto inner = sign_wrapped(p)) {
          constant = -constant;
          merged.push_back(*inner);
        } else {
          regrouped = regrouped || nodes[p].kind == NodeKind::mul;
          merged.push_back(p);
        }
      }
    }
    return merged;
  }

  // number of terms of a sum with a negative coefficient
  std::size_t negative_terms(NodeId sum) const {
    std::size_t count = 0;
    for (NodeId t : nodes[sum].children) {
      if (is_rational_number(t)) {
        count += nodes[t].value.is_negative();
      } else if (nodes[t].kind == NodeKind::mul) {
        for (NodeId g : nodes[t].children)
          if (is_rational_number(g)) count += nodes[g].value.is_negative();
      }
    }
    return count;
  }

  // children in canonical order
  std::vector<NodeId> sorted(std::vector<NodeId> ids) const {
    std::sort(ids.begin(), ids.end(), [this](NodeId a, NodeId b) { return less(a, b); });
    return ids;
  }

  NodeId make_number(const numeric& value) {
    return make(NodeKind::number, rational_text(value), value, {});
  }

  // hash-consed node creation
  NodeId make(NodeKind kind, std::string text, const numeric& value, std::vector<NodeId> children) {
    auto key = std::make_tuple(kind, text, children);
    auto found = unique_.find(key);
    if (found != unique_.end()) return found->second;
    Node node{kind, text, value, std::move(children), 0};
    std::uint64_t h = kFnv1aOffsetBasis;
    const int k = static_cast<int>(kind);
    h = fnv1a_append(h, &k, sizeof k);
    h = fnv1a_append(h, text.data(), text.size());
    for (NodeId c : node.children) h = fnv1a_append(h, &nodes[c].hash, sizeof(std::uint64_t));
    node.hash = h;
    nodes.push_back(std::move(node));
    unique_.emplace(std::move(key), nodes.size() - 1);
    return nodes.size() - 1;
  }

  const InputNames& inputs_;
  const GiNaC::exmap& definitions_;
  const GiNaC::exset& grouped_;
  std::map<ex, NodeId, GiNaC::ex_is_less> memo_;
  std::map<std::tuple<NodeKind, std::string, std::vector<NodeId>>, NodeId> unique_;
};

// precedence levels for parenthesisation
enum Precedence { kSum = 1, kProduct = 2, kUnary = 3, kAtom = 4 };

class Printer {
 public:
  Printer(const std::vector<Node>& nodes, const std::vector<std::string>& temp_names)
      : nodes_(nodes), temp_names_(temp_names) {}

  std::size_t ops = 0;

  // prints node id, using the temporaries' names where they exist unless `define` is set
  std::string print(NodeId id, bool define = false) {
    int precedence;
    return print(id, define, precedence);
  }

 private:
  std::string print(NodeId id, bool define, int& precedence) {
    if (!define && !temp_names_[id].empty()) {
      precedence = kAtom;
      return temp_names_[id];
    }
    const Node& node = nodes_[id];
    switch (node.kind) {
      case NodeKind::number:
        precedence = kAtom;
        if (node.text == "pi") return "Scalar(3.141592653589793238462643383279502884L)";
        return scalar_literal(node.value);
      case NodeKind::input:
        precedence = kAtom;
        return node.text;
      case NodeKind::add:
        return print_sum(node, precedence, false);
      case NodeKind::mul: {
        // -(a - b) is printed as b - a
        if (node.children.size() == 2) {
          for (std::size_t i = 0; i < 2; ++i) {
            const Node& c = nodes_[node.children[i]];
            const Node& other = nodes_[node.children[1 - i]];
            if (c.kind == NodeKind::number && c.text != "pi" && c.value == -1 &&
                other.kind == NodeKind::add && temp_names_[node.children[1 - i]].empty())
              return print_sum(other, precedence, true);
          }
        }
        return print_product(node, precedence);
      }
      case NodeKind::power:
        return print_power(node, precedence);
      case NodeKind::group:
        return print(node.children[0], false, precedence);
      case NodeKind::function: {
        precedence = kAtom;
        ++ops;
        std::string out = node.text == "pow" ? "pow(" : function_spellings().at(node.text) + "(";
        for (std::size_t i = 0; i < node.children.size(); ++i)
          out += (i ? ", " : "") + print(node.children[i]);
        return out + ")";
      }
    }
    return "";
  }

  // a child wrapped in parentheses when its precedence is below `needed`
  std::string wrap(NodeId id, int needed) {
    int p;
    std::string s = print(id, false, p);
    // a negated factor is parenthesised: "a * (-b)", never "--b" when the product is negated
    return p < needed || (p == kUnary && needed >= kProduct) ? "(" + s + ")" : s;
  }

  // true for a negative number or a product with a negative coefficient (printed as "- x")
  bool is_negative_term(NodeId id) const {
    if (!temp_names_[id].empty()) return false;
    const Node& n = nodes_[id];
    if (n.kind == NodeKind::number) return n.text != "pi" && n.value.is_negative();
    if (n.kind != NodeKind::mul) return false;
    for (NodeId c : n.children)
      if (nodes_[c].kind == NodeKind::number && nodes_[c].text != "pi")
        return nodes_[c].value.is_negative();
    return false;
  }

  // a sum, or its negation with every term's sign flipped
  std::string print_sum(const Node& node, int& precedence, bool negated) {
    precedence = kSum;
    std::string out;
    for (std::size_t i = 0; i < node.children.size(); ++i) {
      const NodeId c = node.children[i];
      const bool written_negative = is_negative_term(c);
      const bool negative = written_negative != negated;
      std::string term = written_negative ? print_negated(c) : wrap(c, kSum);
      if (i == 0) {
        out = negative ? "-" + term : term;
        if (negative) ++ops;
      } else {
        out += (negative ? " - " : " + ") + term;
        ++ops;
      }
    }
    return out;
  }

  // prints -x for a negative term x (a negative number or a product with negative coefficient)
  std::string print_negated(NodeId id) {
    const Node& n = nodes_[id];
    if (n.kind == NodeKind::number) return scalar_literal(-n.value);
    int p;
    return product_text(n, /*negate=*/true, p);
  }

  std::string print_product(const Node& node, int& precedence) {
    return product_text(node, false, precedence);
  }

  // numerator / denominator form of a product; negative powers go to the denominator
  std::string product_text(const Node& node, bool negate, int& precedence) {
    numeric coefficient = 1;
    std::vector<std::string> numerator, denominator;
    for (NodeId c : node.children) {
      const Node& child = nodes_[c];
      if (child.kind == NodeKind::number && child.text != "pi" && temp_names_[c].empty()) {
        coefficient *= child.value;
      } else if (child.kind == NodeKind::power && temp_names_[c].empty() &&
                 child.value.is_negative()) {
        // every factor of every negative power goes under one pair of parentheses: a / (b * b),
        // never a / b * b, which C++ reads as (a / b) * b
        for (std::string& f : power_factors(child.children[0], -child.value))
          denominator.push_back(std::move(f));
      } else {
        numerator.push_back(wrap(c, kProduct));
      }
    }
    if (negate) coefficient = -coefficient;
    const bool negative = coefficient.is_negative();
    // a rational coefficient is one constant factor, (Scalar(p) / Scalar(q)): the compiler folds
    // that division of exact integers into the correctly rounded constant, where a trailing
    // `/ Scalar(q)` would divide at run time
    const numeric magnitude = GiNaC::abs(coefficient);
    if (magnitude != 1 || numerator.empty())
      numerator.insert(numerator.begin(), scalar_literal(magnitude));
    std::string out = joined_product(numerator);
    if (!denominator.empty()) {
      ++ops;
      const std::string den = joined_product(denominator);
      out += " / " + (denominator.size() > 1 ? "(" + den + ")" : den);
    }
    precedence = kProduct;
    if (negative && !negate) {
      ++ops;
      precedence = kUnary;
      return "-" + out;
    }
    return out;
  }

  std::string print_power(const Node& node, int& precedence) {
    const numeric& exponent = node.value;
    if (exponent.is_negative()) {
      precedence = kProduct;
      ++ops;
      const std::vector<std::string> factors = power_factors(node.children[0], -exponent);
      const std::string den = joined_product(factors);
      return "Scalar(1) / " + (factors.size() > 1 ? "(" + den + ")" : den);
    }
    const std::vector<std::string> factors = power_factors(node.children[0], exponent);
    precedence = factors.size() == 1 ? kAtom : kProduct;
    return joined_product(factors);
  }

  // the factors joined by " * ", each multiplication counted
  std::string joined_product(const std::vector<std::string>& factors) {
    std::string out;
    for (std::size_t i = 0; i < factors.size(); ++i) {
      if (i) {
        out += " * ";
        ++ops;
      }
      out += factors[i];
    }
    return out;
  }

  // the factors of base^exponent for a positive rational exponent: integer parts as repeated
  // factors, a half as sqrt, any other exponent as one pow
  std::vector<std::string> power_factors(NodeId base, const numeric& exponent) {
    std::vector<std::string> factors;
    if ((exponent * 2).is_integer()) {
      const long whole = (exponent.is_integer() ? exponent : (exponent - numeric(1, 2))).to_long();
      const std::string b = wrap(base, kAtom);
      for (long i = 0; i < whole; ++i) factors.push_back(b);
      if (!exponent.is_integer()) {
        factors.push_back("sqrt(" + print(base) + ")");
        ++ops;
      }
    } else {
      factors.push_back("pow(" + print(base) + ", " + scalar_literal(exponent) + ")");
      ++ops;
    }
    return factors;
  }

  const std::vector<Node>& nodes_;
  const std::vector<std::string>& temp_names_;
};

}  // namespace

std::string scalar_literal(const numeric& value) {
  constexpr long kExact = 1L << 24;  // integers below 2^24 are exact in float, double, long double
  const numeric num = value.numer(), den = value.denom();
  if (GiNaC::abs(num) <= kExact && den <= kExact) {
    if (den == 1) return "Scalar(" + rational_text(num) + ")";
    return "(Scalar(" + rational_text(num) + ") / Scalar(" + rational_text(den) + "))";
  }
  // rounded once to 36 significant digits (enough for binary128), then by the compiler
  return "Scalar(" + decimal_literal(value, 36) + "L)";
}

CompiledRoutine compile_routine(const std::vector<std::vector<NamedOutput>>& phases,
                                const InputNames& inputs, const GiNaC::exmap& definitions,
                                const GiNaC::exset& grouped) {
  DagBuilder dag(inputs, definitions, grouped);
  std::vector<std::vector<NodeId>> roots(phases.size());
  for (std::size_t p = 0; p < phases.size(); ++p)
    for (const NamedOutput& out : phases[p]) roots[p].push_back(dag.convert(out.value));
  const std::vector<Node>& nodes = dag.nodes;

  // references per node: one per distinct parent edge, plus outputs; repeated bases count twice
  std::vector<std::size_t> refs(nodes.size(), 0);
  std::vector<bool> visited(nodes.size(), false);
  std::function<void(NodeId)> count = [&](NodeId id) {
    if (visited[id]) return;
    visited[id] = true;
    const Node& n = nodes[id];
    for (NodeId c : n.children) {
      ++refs[c];
      count(c);
    }
    if (n.kind == NodeKind::power && (GiNaC::abs(n.value) >= 2 || !n.value.is_integer()))
      refs[n.children[0]] += 1;
  };
  for (const auto& phase : roots)
    for (NodeId r : phase) {
      ++refs[r];
      count(r);
    }
  auto is_atom = [&](NodeId id) {
    return nodes[id].kind == NodeKind::number || nodes[id].kind == NodeKind::input;
  };
  // numbers, inputs and their negations are cheaper to repeat than to name
  auto is_leaf = [&](NodeId id) {
    const Node& n = nodes[id];
    if (is_atom(id)) return true;
    if (n.kind != NodeKind::mul || n.children.size() != 2) return false;
    const Node& a = nodes[n.children[0]];
    const Node& b = nodes[n.children[1]];
    return (a.kind == NodeKind::number && a.value == -1 && is_atom(n.children[1])) ||
           (b.kind == NodeKind::number && b.value == -1 && is_atom(n.children[0]));
  };

  // temporaries in emission order (post-order from the outputs, phase by phase)
  std::vector<std::string> temp_names(nodes.size());
  std::vector<bool> emitted(nodes.size(), false);
  CompiledRoutine routine;
  routine.phases.resize(phases.size());
  Printer printer(nodes, temp_names);
  std::size_t temp_counter = 0, unnamed_counter = 0;
  // locals take the names of the definitions they compute where they can: not the name of an
  // output, an input or a function of the body, and each once
  std::set<std::string> taken = {"q", "v", "v0", "t", "params", "out"};
  for (const auto& [name, spelling] : function_spellings()) taken.insert(spelling);
  taken.insert({"pow", "sqrt"});
  for (const auto& phase : phases)
    for (const NamedOutput& out : phase) taken.insert(out.name);
  auto local_name = [&](NodeId id) {
    ++temp_counter;
    auto named = dag.definition_names.find(id);
    if (named != dag.definition_names.end() && taken.insert(named->second).second)
      return named->second;
    return "_tmp" + std::to_string(unnamed_counter++);
  };
  std::function<void(NodeId, std::vector<Statement>&)> emit = [&](NodeId id,
                                                                  std::vector<Statement>& out) {
    if (emitted[id]) return;
    emitted[id] = true;
    for (NodeId c : nodes[id].children) emit(c, out);
    if (refs[id] >= 2 && !is_leaf(id)) {
      std::string name = local_name(id);
      const std::string rhs = printer.print(id, /*define=*/true);
      temp_names[id] = name;
      out.push_back({name, rhs});
    }
  };
  for (std::size_t p = 0; p < phases.size(); ++p) {
    for (std::size_t i = 0; i < phases[p].size(); ++i) {
      emit(roots[p][i], routine.phases[p]);
      routine.phases[p].push_back({phases[p][i].name, printer.print(roots[p][i])});
    }
  }
  routine.op_count = printer.ops;
  routine.temp_count = temp_counter;
  return routine;
}

}  // namespace impactgen
