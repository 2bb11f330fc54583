// @file json_positions.hpp: where the keys and values of a JSON text are, so that a state file's
// errors carry FILE:LINE:COL (nlohmann::json keeps no positions).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "impactgen/model/diagnostics.hpp"

namespace impactgen {

// The members of every object of a JSON text, in the order of the text: a linear scan that
// stops at the first token that is not JSON (the parser reports that one) and below
// limits::kMaxNestingDepth (the parser refuses that deep a nesting).
class JsonPositions {
 public:
  explicit JsonPositions(const std::string& text);

  // the byte offset of the value at `path` (keys from the top level; {} is the top-level
  // value), of its key when `of_key`; the first occurrence; the offset of the top-level value
  // when there is none
  std::size_t offset(const std::vector<std::string>& path, bool of_key = false) const;
  // the byte offset of the key of the second member at `path`, a duplicate key
  std::size_t duplicate(const std::vector<std::string>& path) const;
  // the byte offset of the first array or object opened `depth` levels deep (the top level is 0)
  std::size_t first_at_depth(std::size_t depth) const;

  // the 1-based line and byte column of an offset of the text
  SourcePos position(std::size_t offset) const;

 private:
  struct Member {
    std::vector<std::string> path;  // the keys from the top level to this member's
    std::size_t key = 0;            // offset of the key's opening quote
    std::size_t value = 0;          // offset of the value's first byte
  };
  std::vector<Member> members_;
  std::vector<std::size_t> opens_;  // offset of the first container opened at each depth
  std::vector<std::size_t> line_starts_;
  std::size_t top_ = 0;  // offset of the top-level value
};

}  // namespace impactgen
