// @file bounded_read.hpp: reading an input file of at most a given size. Only regular files are
// read: a FIFO would block the run forever, and /dev/zero never ends; both are refused unread.
#pragma once

#include <cstddef>
#include <string>

namespace impactgen {

// What read_bounded found.
enum class ReadStatus { ok, cannot_open, not_regular, too_large };

// Reads the regular file at `path` into `text` when it has at most `max_bytes` bytes (the read
// stops one byte past the limit, should the file grow while it is read). The file is opened
// without blocking and checked with fstat before anything is read.
ReadStatus read_bounded(const std::string& path, std::size_t max_bytes, std::string& text);

// the refusal of ReadStatus::not_regular for "the model file", "the state file", ...
std::string not_regular_message(const std::string& what);

}  // namespace impactgen
