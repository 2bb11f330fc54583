// @file random_expression.hpp: random model expressions as TEXT, over the whole expression
// language of generator/model/src/expression_parser.cpp, for the printer oracle.
#pragma once

#include <cstdint>
#include <string>

namespace printer_oracle {

// a small deterministic generator (splitmix64): the same cases on every platform, where the
// distributions of <random> are implementation-defined
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  // uniform in [0, n) (n > 0; the modulo bias is irrelevant here)
  std::uint64_t below(std::uint64_t n) { return next() % n; }
  // true with probability num / den
  bool chance(std::uint64_t num, std::uint64_t den) { return below(den) < num; }

 private:
  std::uint64_t state_;
};

// a random expression in the coordinates x, y, z and the parameters k, l, m1, m2, c of at most
// `depth` levels: + - * / ^, unary minus, every builtin function, pi, integer, decimal and
// exponent-notation numbers, powers with negative, rational and parameter exponents, nested
// quotients; domain-restricted functions get an argument of a safe shape most of the time
std::string random_expression(SplitMix& rng, int depth);

}  // namespace printer_oracle
