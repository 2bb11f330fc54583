// @file atomic_file.hpp: replace a file atomically (write a temporary beside it, then rename).
#pragma once

#include <string>

namespace impactgen {

// writes `contents` to `path` via a temporary in the same directory and rename(2); on failure
// the previous file is intact and `error` says why
bool write_file_atomically(const std::string& path, const std::string& contents,
                           std::string& error);

// reads a whole file; false when it cannot be opened
bool read_file(const std::string& path, std::string& contents);

}  // namespace impactgen
