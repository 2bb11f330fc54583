// @file velocity_linearity.cpp: the structural test of a velocity constraint's linearity.
#include "impactgen/model/velocity_linearity.hpp"

#include <algorithm>
#include <optional>

namespace impactgen {
namespace {

using GiNaC::ex;

// a polynomial in the rates of higher degree, or larger, is not expanded (and is refused): far
// above what a velocity constraint needs, small enough that the expansion stays cheap
constexpr long kMaxDegree = 4;
constexpr std::size_t kMaxExpandedNodes = 500;

// true when `e` contains one of the rates
bool has_rate(const ex& e, const std::vector<ex>& rates) {
  return std::any_of(rates.begin(), rates.end(), [&](const ex& v) { return e.has(v); });
}

// the total degree of `e` as a polynomial in the rates, its coefficients free of them; nullopt
// when it is not such a polynomial (a rate under a function, a quotient, a fractional or
// symbolic power) or its degree exceeds kMaxDegree
std::optional<long> rate_degree(const ex& e, const std::vector<ex>& rates) {
  if (!has_rate(e, rates)) return 0;
  if (GiNaC::is_a<GiNaC::symbol>(e)) return 1;  // a rate itself
  if (GiNaC::is_a<GiNaC::add>(e)) {
    long degree = 0;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const auto term = rate_degree(e.op(i), rates);
      if (!term) return std::nullopt;
      degree = std::max(degree, *term);
    }
    return degree;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    long degree = 0;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const auto factor = rate_degree(e.op(i), rates);
      if (!factor || (degree += *factor) > kMaxDegree) return std::nullopt;
    }
    return degree;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const ex exponent = e.op(1);
    if (!exponent.info(GiNaC::info_flags::nonnegint)) return std::nullopt;
    const GiNaC::numeric n = GiNaC::ex_to<GiNaC::numeric>(exponent);
    if (n > kMaxDegree) return std::nullopt;
    const auto base = rate_degree(e.op(0), rates);
    if (!base || *base * n.to_long() > kMaxDegree) return std::nullopt;
    return *base * n.to_long();
  }
  return std::nullopt;  // a function of a rate, or any other node holding one
}

// Replaces every sum and function free of the rates by a symbol of its own, the same one for
// equal subexpressions (symbols, numbers, and products and powers of them stay, so that sin(q)^2
// and sin(q)*sin(q) agree): what is zero as a polynomial in the rates and these independent
// symbols is zero for any values of them, and the expansion never enters a sum free of the
// rates ((q1 + ... + q9)^16 stays one power).
class RateFreeAtoms : public GiNaC::map_function {
 public:
  explicit RateFreeAtoms(const std::vector<ex>& rates) : rates_(rates) {}
  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e)) return e;
    if (has_rate(e, rates_) || GiNaC::is_a<GiNaC::mul>(e) || GiNaC::is_a<GiNaC::power>(e))
      return e.map(*this);
    auto it = atoms_.find(e);
    if (it == atoms_.end()) it = atoms_.emplace(e, GiNaC::symbol()).first;
    return it->second;
  }

 private:
  const std::vector<ex>& rates_;
  GiNaC::exmap atoms_;
};

// the number of nodes of `e`, counted up to `cap` + 1
std::size_t nodes_up_to(const ex& e, std::size_t cap) {
  std::size_t nodes = 0;
  for (auto it = e.preorder_begin(); it != e.preorder_end() && nodes <= cap; ++it) ++nodes;
  return nodes;
}

}  // namespace

bool is_affine_in(const ex& e, const std::vector<ex>& rates) {
  const auto degree = rate_degree(e, rates);
  if (!degree) return false;
  if (*degree <= 1) return true;
  // a polynomial in the rates of degree 2 or more may still cancel to an affine one,
  // (dot(x) + 1)^2 - dot(x)^2: its second derivatives are polynomials in the rates and the atoms,
  // zero exactly when they expand to 0
  RateFreeAtoms atoms(rates);
  const ex polynomial = atoms(e);
  if (nodes_up_to(polynomial, kMaxExpandedNodes) > kMaxExpandedNodes) return false;
  for (const ex& v : rates) {
    const ex first = polynomial.diff(GiNaC::ex_to<GiNaC::symbol>(v));
    for (const ex& w : rates)
      if (!first.diff(GiNaC::ex_to<GiNaC::symbol>(w)).expand().is_zero()) return false;
  }
  return true;
}

}  // namespace impactgen
