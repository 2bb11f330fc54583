// @file test_expansion_bound.cpp: the bounds of expansion_bound.hpp are upper bounds: over
// random products and powers of sums of sines and cosines (what a mass matrix is made of),
// expand() and the sin^2 reduction never give more nodes than bounded, and the bounds saturate
// at their cap.
#include <gtest/gtest.h>

#include <cstddef>
#include <random>

#include "impactgen/model/expansion_bound.hpp"

namespace impactgen_test {
namespace {

using GiNaC::ex;

// nodes of e (every subexpression, counted once per use)
std::size_t nodes_of(const ex& e) {
  std::size_t count = 0;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) ++count;
  return count;
}

// a random sum of products of sin, cos, symbols and small integers in the angles a, b, c
ex random_expression(std::mt19937& rng, int depth) {
  static const GiNaC::symbol a("a"), b("b"), c("c");
  const ex atoms[] = {a, b, c, GiNaC::sin(a), GiNaC::cos(b), GiNaC::sin(c), 2, -3};
  std::uniform_int_distribution<int> pick(0, 7), shape(0, 3);
  if (depth == 0) return atoms[pick(rng)];
  switch (shape(rng)) {
    case 0:
      return random_expression(rng, depth - 1) + random_expression(rng, depth - 1);
    case 1:
      return random_expression(rng, depth - 1) * random_expression(rng, depth - 1);
    case 2:
      return GiNaC::pow(random_expression(rng, depth - 1), 1 + pick(rng) % 3);
    default:
      return random_expression(rng, depth - 1) + atoms[pick(rng)];
  }
}

TEST(ExpansionBound, BoundsTheNodesOfExpandAndOfTheReduction) {
  std::mt19937 rng(20);
  const GiNaC::wildcard w(0);
  const ex rule = GiNaC::pow(GiNaC::sin(w), 2) == 1 - GiNaC::pow(GiNaC::cos(w), 2);
  const std::size_t cap = 100000000;
  for (int i = 0; i < 300; ++i) {
    const ex e = random_expression(rng, 1 + i % 5);
    SCOPED_TRACE(e);
    const ex expanded = e.expand();
    EXPECT_LE(nodes_of(expanded), impactgen::expanded_nodes_bound(e, cap));
    const ex reduced = expanded.subs(rule, GiNaC::subs_options::algebraic).expand();
    EXPECT_LE(nodes_of(reduced), impactgen::reduced_nodes_bound(expanded, cap));
  }
}

TEST(ExpansionBound, SaturatesAtTheCap) {
  const GiNaC::symbol x("x"), y("y");
  const ex huge = GiNaC::pow(x + y + 1, 100) * GiNaC::pow(x - y, 100);
  EXPECT_EQ(impactgen::expanded_nodes_bound(huge, 1000), 1000U);
  EXPECT_EQ(impactgen::reduced_nodes_bound(GiNaC::pow(GiNaC::sin(x), 400), 10), 10U);
}

}  // namespace
}  // namespace impactgen_test
