// @file random_expression.cpp: the random expression texts of the printer oracle.
#include "random_expression.hpp"

#include <array>
#include <string_view>

namespace printer_oracle {

std::uint64_t SplitMix::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// an expression of at most `depth` levels; `top`: the whole expression, never a bare leaf
std::string random_subexpression(SplitMix& rng, int depth, bool top);

namespace {

// one of the given words, uniformly
template <std::size_t N>
std::string pick(SplitMix& rng, const std::array<std::string_view, N>& words) {
  return std::string(words[rng.below(N)]);
}

// a leaf: mostly the coordinates x and y (the gradients' variables), sometimes z, a parameter,
// a number in each notation the parser reads, or pi
std::string leaf(SplitMix& rng) {
  static constexpr std::array<std::string_view, 5> kParameters = {"k", "l", "m1", "m2", "c"};
  static constexpr std::array<std::string_view, 12> kNumbers = {
      "2", "3", "0.5", "1.25", ".75", "2.5e-1", "1e1", "7", "0.1", "10", "1.5", "3E-1"};
  switch (rng.below(10)) {
    case 0:
    case 1:
    case 2:
      return "x";
    case 3:
    case 4:
      return "y";
    case 5:
      return "z";
    case 6:
    case 7:
      return pick(rng, kParameters);
    case 8:
      return pick(rng, kNumbers);
    default:
      return rng.chance(1, 2) ? "pi" : pick(rng, kNumbers);
  }
}

// an exponent: integers of both signs, rationals (halves, thirds, quarters), a parameter, and
// each in the spellings 2^-1, 2^(-1), pow(a, b)
std::string exponent(SplitMix& rng) {
  static constexpr std::array<std::string_view, 16> kExponents = {
      "2",     "3",     "-1",     "(-2)", "-3", "(1/2)",   "(3/2)", "(-1/2)",
      "(1/3)", "(2/3)", "(-3/4)", "k",    "l",  "(k - 1)", "0.5",   "(-1.5)"};
  return pick(rng, kExponents);
}

// an argument that stays in a function's domain at most points: positive for log, sqrt and
// fractional powers, in (-1, 1) for asin and acos, small for exp, sinh, cosh
std::string domain_argument(SplitMix& rng, const std::string& f, const std::string& a) {
  if (f == "log" || f == "sqrt" || f == "pow")
    return rng.chance(1, 2) ? "1 + (" + a + ")^2" : "k + " + a + "^2";
  if (f == "asin" || f == "acos") return "(" + a + ")/(2 + abs(" + a + "))";
  if (f == "exp" || f == "sinh" || f == "cosh") return "(" + a + ")/(1 + (" + a + ")^2)";
  if (f == "tan") return "(" + a + ")/(1 + abs(" + a + "))";
  return a;
}

// a call of a builtin with random arguments
std::string call(SplitMix& rng, int depth) {
  static constexpr std::array<std::string_view, 16> kFunctions = {
      "sqrt", "sin",  "cos", "tan", "asin", "acos",  "atan",  "sinh",
      "cosh", "tanh", "exp", "log", "abs",  "atan2", "hypot", "pow"};
  const std::string f = pick(rng, kFunctions);
  std::string a = random_subexpression(rng, depth - 1, false);
  const bool safe = rng.chance(3, 4);
  if (f == "atan2" || f == "hypot")
    return f + "(" + a + ", " + random_subexpression(rng, depth - 1, false) + ")";
  if (f == "pow") {
    const std::string base = safe ? domain_argument(rng, f, a) : a;
    const std::string power =
        rng.chance(1, 2) ? exponent(rng) : random_subexpression(rng, 1, false);
    return "pow(" + base + ", " + power + ")";
  }
  return f + "(" + (safe ? domain_argument(rng, f, a) : a) + ")";
}

}  // namespace

std::string random_expression(SplitMix& rng, int depth) {
  return random_subexpression(rng, depth, /*top=*/true);
}

std::string random_subexpression(SplitMix& rng, int depth, bool top) {
  // the whole expression is never a bare leaf; below it, one in six ends early
  if (depth <= 0 || (!top && rng.chance(1, 6))) return leaf(rng);
  const std::string a = random_subexpression(rng, depth - 1, false);
  switch (rng.below(12)) {
    case 0:
    case 1:
      return a + " + " + random_subexpression(rng, depth - 1, false);
    case 2:
      return a + " - (" + random_subexpression(rng, depth - 1, false) + ")";
    case 3:
      return "(" + a + ")*(" + random_subexpression(rng, depth - 1, false) + ")";
    case 4:  // quotients, nested ones through the recursion: a/(b*c), a/(b/c), (a/b)/c
      return "(" + a + ")/(" + random_subexpression(rng, depth - 1, false) + ")";
    case 5:
      return "(" + a + ")/(" + random_subexpression(rng, depth - 1, false) + ")^" + exponent(rng);
    case 6:
      return "-(" + a + ")";
    case 7:
    case 8: {
      // a power of a positive base for fractional and parameter exponents, any base otherwise
      const std::string e = exponent(rng);
      const bool integer = e == "2" || e == "3" || e == "-1" || e == "(-2)" || e == "-3";
      return integer || rng.chance(1, 4) ? "(" + a + ")^" + e : "(1 + (" + a + ")^2)^" + e;
    }
    default:
      return call(rng, depth);
  }
}

}  // namespace printer_oracle
