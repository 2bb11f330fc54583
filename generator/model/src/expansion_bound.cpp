// @file expansion_bound.cpp: the bounds on expanded sizes (see the header).
#include "impactgen/model/expansion_bound.hpp"

#include <algorithm>

namespace impactgen {
namespace {

// Counts that saturate at a cap, so that no product overflows.
class Saturating {
 public:
  explicit Saturating(std::size_t cap) : cap_(cap) {}
  std::size_t add(std::size_t a, std::size_t b) const { return std::min(cap_, a + b); }
  std::size_t multiply(std::size_t a, std::size_t b) const {
    if (a == 0 || b == 0) return 0;
    return a > cap_ / b ? cap_ : std::min(cap_, a * b);
  }
  std::size_t cap() const { return cap_; }

 private:
  std::size_t cap_;
};

// The size of an expansion: its terms and the nodes of all its terms together.
struct ExpandedSize {
  std::size_t terms = 1;
  std::size_t nodes = 1;
};

// The recursion of expanded_nodes_bound.
class NodeBound {
 public:
  explicit NodeBound(std::size_t cap) : count_(cap) {}

  // the size of e expanded; the largest inner expansion is kept in work_
  ExpandedSize size(const GiNaC::ex& e) {
    if (GiNaC::is_exactly_a<GiNaC::add>(e)) {
      ExpandedSize sum{0, 1};  // the sum's own node
      for (const GiNaC::ex& op : e) {
        const ExpandedSize s = size(op);
        sum = {count_.add(sum.terms, s.terms), count_.add(sum.nodes, s.nodes)};
      }
      return sum;
    }
    if (GiNaC::is_exactly_a<GiNaC::mul>(e)) {
      ExpandedSize product;  // the empty product: one term of one node
      for (const GiNaC::ex& op : e) product = times(product, size(op));
      return product;
    }
    if (GiNaC::is_exactly_a<GiNaC::power>(e)) return power_size(e.op(0), e.op(1));
    std::size_t nodes = 0;  // a number, a symbol, a function call with its arguments
    for (auto it = e.preorder_begin(); it != e.preorder_end() && nodes < count_.cap(); ++it)
      ++nodes;
    return {1, nodes};
  }

  std::size_t work() const { return work_; }

 private:
  // every term of a times every term of b, each with the factors of both; a factor of b equal
  // to one of a becomes a power, two nodes more (a * a is a^2)
  ExpandedSize times(const ExpandedSize& a, const ExpandedSize& b) const {
    return {count_.multiply(a.terms, b.terms),
            count_.add(count_.multiply(a.nodes, b.terms),
                       count_.multiply(count_.add(b.nodes, 2), a.terms))};
  }

  // (base)^k for a positive integer k multiplies the expanded base out k times (k - 1
  // products; an upper bound on the multinomial expansion); any other power keeps one node
  // over its expanded base
  ExpandedSize power_size(const GiNaC::ex& base, const GiNaC::ex& exponent) {
    const ExpandedSize b = size(base);
    const bool positive_integer = GiNaC::is_a<GiNaC::numeric>(exponent) &&
                                  GiNaC::ex_to<GiNaC::numeric>(exponent).is_pos_integer();
    if (!positive_integer || b.terms == 1) {
      work_ = count_.add(work_, b.nodes);
      return {1, count_.add(b.nodes, 2)};
    }
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(exponent);
    if (n > GiNaC::numeric(static_cast<long>(count_.cap()))) return {count_.cap(), count_.cap()};
    ExpandedSize out = b;
    for (long i = 1; i < n.to_long() && out.nodes < count_.cap(); ++i) out = times(out, b);
    return out;
  }

  Saturating count_;
  std::size_t work_ = 0;
};

// k + 1 for each factor sin(a)^(2k) or sin(a)^(2k+1) of a term (1 for any other factor)
std::size_t reduced_factor_terms(const GiNaC::ex& factor) {
  if (!GiNaC::is_exactly_a<GiNaC::power>(factor)) return 1;
  const GiNaC::ex& base = factor.op(0);
  const GiNaC::ex& exponent = factor.op(1);
  if (!GiNaC::is_a<GiNaC::function>(base) || !GiNaC::is_a<GiNaC::numeric>(exponent) ||
      !GiNaC::ex_to<GiNaC::numeric>(exponent).is_pos_integer())
    return 1;
  return static_cast<std::size_t>(GiNaC::ex_to<GiNaC::numeric>(exponent).to_long() / 2) + 1;
}

}  // namespace

std::size_t expanded_nodes_bound(const GiNaC::ex& e, std::size_t cap) {
  NodeBound bound(cap);
  const std::size_t nodes = bound.size(e).nodes;
  return std::min(cap, std::max(nodes, bound.work()));
}

std::size_t reduced_nodes_bound(const GiNaC::ex& e, std::size_t cap) {
  const Saturating count(cap);
  const auto term_nodes = [&](const GiNaC::ex& term) {
    std::size_t copies = reduced_factor_terms(term), nodes = 0;
    if (GiNaC::is_exactly_a<GiNaC::mul>(term))
      for (const GiNaC::ex& factor : term)
        copies = count.multiply(copies, reduced_factor_terms(factor));
    for (auto it = term.preorder_begin(); it != term.preorder_end() && nodes < cap; ++it) ++nodes;
    return count.multiply(copies, nodes + 2);  // 1 - cos(a)^2 for sin(a)^2: two nodes more
  };
  if (!GiNaC::is_exactly_a<GiNaC::add>(e)) return term_nodes(e);
  std::size_t sum = 0;
  for (const GiNaC::ex& term : e) sum = count.add(sum, term_nodes(term));
  return sum;
}

}  // namespace impactgen
