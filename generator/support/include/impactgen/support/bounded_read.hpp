// @file bounded_read.hpp: reading an input file of at most a given size, whatever it is (a
// regular file, /dev/zero, a pipe): the read stops one byte past the limit.
#pragma once

#include <cstddef>
#include <string>

namespace impactgen {

// What read_bounded found.
enum class ReadStatus { ok, cannot_open, too_large };

// Reads the file at `path` into `text` when it has at most `max_bytes` bytes.
ReadStatus read_bounded(const std::string& path, std::size_t max_bytes, std::string& text);

}  // namespace impactgen
