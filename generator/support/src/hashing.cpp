// @file hashing.cpp: FNV-1a 64 (see the header).
#include "impactgen/support/hashing.hpp"

namespace impactgen {

std::uint64_t fnv1a_append(std::uint64_t h, const void* data, std::size_t size) {
  constexpr std::uint64_t kPrime = 1099511628211ull;
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= bytes[i];
    h *= kPrime;
  }
  return h;
}

std::uint64_t fnv1a64(std::string_view bytes) {
  return fnv1a_append(kFnv1aOffsetBasis, bytes.data(), bytes.size());
}

}  // namespace impactgen
