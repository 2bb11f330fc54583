// @file seeds.hpp: the seeds of the tests' random states, from names, written once here (free of
// Eigen and of the generator: every test executable can include it).
#pragma once

#include <cstdint>
#include <string_view>

namespace impactgen_test {

// The seed of a test's random states from a name (a model, a contact, an impact set), so that a
// failure reproduces on every machine: FNV-1a's step over the name's bytes, started from
// 1469598103934665603, which is not FNV's offset basis (14695981039346656037, one digit more:
// impactgen/support/hashing.hpp). It stays: every random state of the suites derives from it,
// and the tolerances were checked on those states.
inline std::uint64_t name_seed(std::string_view name) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char ch : name) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
  return h;
}

}  // namespace impactgen_test
