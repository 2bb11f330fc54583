// @file toml_shape_scan.cpp: the linear pre-scan of the TOML text and its messages.
#include "impactgen/model/toml_shape_scan.hpp"

#include <vector>

#include "impactgen/support/input_limits.hpp"

namespace impactgen {

// The first place where a TOML text exceeds a limit of its shape, skipping strings and
// comments: a '[' or '{' nested deeper than limits::kMaxNestingDepth, the '.' of a dotted key
// with more parts than that, the ',' of an array or inline table with more than
// limits::kMaxListItems items. toml11 parses nesting by recursion (a deep enough file
// overflows the stack), long dotted keys and lists in quadratic time: this runs before it, in
// linear time. Dots are counted from the last newline, '=', ',', bracket or brace: a value
// between them (a float, a date) has at most one.
ShapeExcess too_large_shape(const std::string& text) {
  using Kind = ShapeExcess::Kind;
  int dots = 0;
  std::vector<std::size_t> items;  // per open bracket or brace: the commas seen in it
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    if (c == '#') {
      while (i < n && text[i] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      const bool multiline = text.compare(i, 3, std::string(3, c)) == 0;
      const std::string closing(multiline ? 3 : 1, c);
      for (i += closing.size(); i < n; ++i) {
        if (c == '"' && text[i] == '\\') {
          ++i;  // an escaped character
        } else if (text.compare(i, closing.size(), closing) == 0) {
          i += closing.size() - 1;
          break;
        } else if (!multiline && text[i] == '\n') {
          break;  // unterminated: toml11 reports it
        }
      }
    } else if (c == '.') {
      if (++dots >= limits::kMaxNestingDepth) return {Kind::dotted_key, i};
    } else if (c == '\n' || c == '=' || c == ',') {
      dots = 0;
      if (c == ',' && !items.empty() && ++items.back() >= limits::kMaxListItems)
        return {Kind::list_items, i};
    } else if (c == '[' || c == '{') {
      dots = 0;
      items.push_back(0);
      if (items.size() > static_cast<std::size_t>(limits::kMaxNestingDepth))
        return {Kind::nesting, i};
    } else if (c == ']' || c == '}') {
      dots = 0;
      if (!items.empty()) items.pop_back();
    }
  }
  return {};
}

// the message for a shape beyond its limit
std::string shape_message(ShapeExcess::Kind kind) {
  const std::string depth = std::to_string(limits::kMaxNestingDepth);
  switch (kind) {
    case ShapeExcess::Kind::dotted_key:
      return "a dotted key has more than " + depth +
             " parts (kMaxNestingDepth, see Limits in docs/model-format.md); a model needs at "
             "most 1";
    case ShapeExcess::Kind::list_items:
      return "an array or inline table has more than " + std::to_string(limits::kMaxListItems) +
             " items (kMaxListItems, see Limits in docs/model-format.md); a model needs at most " +
             std::to_string(limits::kMaxCoordinates) + " (format v2's coordinates)";
    default:
      return "arrays and inline tables are nested more than " + depth +
             " levels deep (kMaxNestingDepth, see Limits in docs/model-format.md); a model needs "
             "at most 2";
  }
}

}  // namespace impactgen
