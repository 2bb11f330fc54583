// @file toml_shape_scan.hpp: the pre-scan of a model's TOML text before toml11 parses it:
// nesting depth, dotted-key length and list sizes within the limits, in linear time.
#pragma once

#include <cstddef>
#include <string>

namespace impactgen {

// What too_large_shape found: where, and which limit the text exceeds there.
struct ShapeExcess {
  enum class Kind { none, nesting, dotted_key, list_items } kind = Kind::none;
  std::size_t offset = 0;
};

// The first place where a TOML text exceeds a limit of its shape, skipping strings and
// comments: a '[' or '{' nested deeper than limits::kMaxNestingDepth, the '.' of a dotted key
// with more parts than that, the ',' of an array or inline table with more than
// limits::kMaxListItems items. toml11 parses nesting by recursion (a deep enough file
// overflows the stack), long dotted keys and lists in quadratic time: this runs before it, in
// linear time. Dots are counted from the last newline, '=', ',', bracket or brace: a value
// between them (a float, a date) has at most one.
ShapeExcess too_large_shape(const std::string& text);

// the message for a shape beyond its limit
std::string shape_message(ShapeExcess::Kind kind);

}  // namespace impactgen
