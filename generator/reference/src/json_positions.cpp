// @file json_positions.cpp: the byte offsets of a JSON text's keys and values (see the header).
#include "impactgen/reference/json_positions.hpp"

#include <algorithm>

#include "impactgen/support/input_limits.hpp"
#include "impactgen/support/utf8.hpp"

namespace impactgen {
namespace {

// true for JSON's insignificant whitespace
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// the value of the 4 hex digits at `i`, or -1
long hex4(const std::string& text, std::size_t i) {
  if (i + 4 > text.size()) return -1;
  long value = 0;
  for (std::size_t k = i; k < i + 4; ++k) {
    const char c = text[k];
    const int digit = c >= '0' && c <= '9'   ? c - '0'
                      : c >= 'a' && c <= 'f' ? c - 'a' + 10
                      : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                             : -1;
    if (digit < 0) return -1;
    value = value * 16 + digit;
  }
  return value;
}

// the offset after the string literal opening at `i` (a quote), decoded as JSON decodes it into
// `out` (escapes, \u of the BMP and surrogate pairs), so that a key compares equal to the parser's;
// npos when it does not close
std::size_t end_of_string(const std::string& text, std::size_t i, std::string& out) {
  out.clear();
  for (++i; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') return i + 1;
    if (c != '\\' || i + 1 >= text.size()) {
      out += c;
      continue;
    }
    const char e = text[++i];
    const std::string simple = "\"\\/bfnrt", decoded = "\"\\/\b\f\n\r\t";
    if (const std::size_t k = simple.find(e); k != std::string::npos) {
      out += decoded[k];
    } else if (e == 'u') {
      long code = hex4(text, i + 1);
      if (code < 0) return std::string::npos;
      i += 4;
      if (code >= 0xD800 && code < 0xDC00 && i + 2 < text.size() && text[i + 1] == '\\' &&
          text[i + 2] == 'u') {
        const long low = hex4(text, i + 3);
        if (low >= 0xDC00 && low < 0xE000) {
          code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          i += 6;
        }
      }
      out += utf8_encoding(static_cast<std::uint32_t>(code));
    }
  }
  return std::string::npos;
}

}  // namespace

JsonPositions::JsonPositions(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i)
    if (i == 0 || text[i - 1] == '\n') line_starts_.push_back(i);
  if (line_starts_.empty()) line_starts_.push_back(0);
  // one frame per open container: its keys' path, whether it is an object, the next array index
  struct Frame {
    bool object = false;
    std::size_t index = 0;
  };
  std::vector<Frame> frames;
  std::vector<std::string> path;
  bool expect_key = false, top_seen = false;
  std::string pending_key;
  std::size_t pending_key_at = 0;
  std::size_t i = 0;
  // a value starts at `at`: a member of the open object, an element of the open array, or the top
  auto value_starts = [&](std::size_t at) {
    if (frames.empty()) {
      if (!top_seen) top_ = at;
      top_seen = true;
    } else if (frames.back().object) {
      path.push_back(pending_key);
      members_.push_back({path, pending_key_at, at});
    } else {
      path.push_back(std::to_string(frames.back().index++));
    }
  };
  // a value ended: the path drops the member's key or the element's index
  auto value_ends = [&]() {
    if (!frames.empty()) path.pop_back();
  };
  while (i < text.size()) {
    const char c = text[i];
    if (is_blank(c) || c == ',' || c == ':') {
      ++i;
      continue;
    }
    if (c == '"' && expect_key) {
      pending_key_at = i;
      i = end_of_string(text, i, pending_key);
      if (i == std::string::npos) return;
      expect_key = false;
      continue;
    }
    if (c == '}' || c == ']') {
      if (frames.empty()) return;
      frames.pop_back();
      value_ends();
      expect_key = !frames.empty() && frames.back().object;
      ++i;
      continue;
    }
    value_starts(i);
    if (c == '{' || c == '[') {
      if (frames.size() == opens_.size()) opens_.push_back(i);  // depths open one at a time
      // deeper than the parser goes: the members there are never asked for
      if (frames.size() >= static_cast<std::size_t>(limits::kMaxNestingDepth)) return;
      frames.push_back({c == '{', 0});
      expect_key = c == '{';
      ++i;
      continue;
    }
    if (c == '"') {
      std::string ignored;
      i = end_of_string(text, i, ignored);
      if (i == std::string::npos) return;
    } else {  // a number, true, false or null
      while (i < text.size() && !is_blank(text[i]) && text[i] != ',' && text[i] != '}' &&
             text[i] != ']')
        ++i;
    }
    value_ends();
    expect_key = !frames.empty() && frames.back().object;
  }
}

std::size_t JsonPositions::offset(const std::vector<std::string>& path, bool of_key) const {
  if (path.empty()) return top_;
  for (const Member& m : members_)
    if (m.path == path) return of_key ? m.key : m.value;
  return top_;
}

std::size_t JsonPositions::duplicate(const std::vector<std::string>& path) const {
  bool first = true;
  for (const Member& m : members_) {
    if (m.path != path) continue;
    if (!first) return m.key;
    first = false;
  }
  return offset(path, true);
}

std::size_t JsonPositions::first_at_depth(std::size_t depth) const {
  return depth < opens_.size() ? opens_[depth] : top_;
}

SourcePos JsonPositions::position(std::size_t offset) const {
  const auto after = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const std::size_t line = static_cast<std::size_t>(after - line_starts_.begin());
  const std::size_t start = line_starts_[line == 0 ? 0 : line - 1];
  return {static_cast<std::uint32_t>(std::max<std::size_t>(line, 1)),
          static_cast<std::uint32_t>(offset - start + 1)};
}

}  // namespace impactgen
