// @file bounded_read.cpp: reads at most max_bytes + 1 bytes of a file.
#include "impactgen/support/bounded_read.hpp"

#include <fstream>

namespace impactgen {

ReadStatus read_bounded(const std::string& path, std::size_t max_bytes, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return ReadStatus::cannot_open;
  text.clear();
  char buffer[1 << 16];
  while (in && text.size() <= max_bytes) {
    in.read(buffer, sizeof buffer);
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) return ReadStatus::cannot_open;  // e.g. a directory
  return text.size() > max_bytes ? ReadStatus::too_large : ReadStatus::ok;
}

}  // namespace impactgen
