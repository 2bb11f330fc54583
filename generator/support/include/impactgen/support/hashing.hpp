// @file hashing.hpp: FNV-1a 64, the one hash of the project: stable across runs and machines
// (unlike GiNaC's or std::hash), for the banner's model file hash and the DAG's node keys.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace impactgen {

inline constexpr std::uint64_t kFnv1aOffsetBasis = 14695981039346656037ull;

// continues an FNV-1a 64 hash `h` over `size` bytes at `data`
std::uint64_t fnv1a_append(std::uint64_t h, const void* data, std::size_t size);

// FNV-1a 64 of a byte string
std::uint64_t fnv1a64(std::string_view bytes);

}  // namespace impactgen
