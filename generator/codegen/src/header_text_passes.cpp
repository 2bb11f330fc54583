// @file header_text_passes.cpp: the passes over the finished header text (the std:: names
// each routine uses, lines wrapped at 100 columns).
#include "impactgen/codegen/header_text_passes.hpp"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace impactgen {
namespace {

constexpr std::size_t kLineLimit = 100;

// where wrap_long_lines breaks a line: the position of a space, npos for none
std::size_t break_point(const std::string& line, bool comment, std::size_t least) {
  auto precedes = [&](std::size_t at, std::string_view op) {
    return line.compare(at + 1, op.size(), op) == 0;
  };
  auto low_precedence = [&](std::size_t at) {
    return comment || line[at - 1] == ',' || precedes(at, "+ ") || precedes(at, "- ") ||
           precedes(at, "&& ") || precedes(at, "|| ");
  };
  auto high_precedence = [&](std::size_t at) {
    return precedes(at, "* ") || precedes(at, "/ ") || precedes(at, "= ");
  };
  auto last_space = [&](auto allowed) {
    for (std::size_t at = kLineLimit; at > least; --at)
      if (line[at] == ' ' && allowed(at)) return at;
    return std::string::npos;
  };
  const std::size_t cut = last_space(low_precedence);
  return cut != std::string::npos ? cut : last_space(high_precedence);
}

}  // namespace

// Breaks every line longer than kLineLimit columns, deterministically. Code breaks at the last
// space before the limit that follows a comma or precedes + - && || (else * / =), continuing
// 4 columns deeper; a comment breaks at its last space, continuing as a comment. Lines of
// the preprocessor or with string literals stay whole.
std::string wrap_long_lines(const std::string& text) {
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    const std::size_t indent = line.find_first_not_of(' ');
    const bool comment = indent != std::string::npos && line.compare(indent, 2, "//") == 0;
    const bool breakable = indent != std::string::npos && line[indent] != '#' &&
                           (comment || line.find('"') == std::string::npos);
    const std::string continuation =
        std::string(indent == std::string::npos ? 0 : indent, ' ') + (comment ? "//   " : "    ");
    while (breakable && line.size() > kLineLimit) {
      const std::size_t cut = break_point(line, comment, continuation.size() + 8);
      if (cut == std::string::npos) break;  // nothing to break at: leave it long
      out += line.substr(0, cut) + "\n";
      line = continuation + line.substr(cut + 1);
    }
    out += line;
    if (end < text.size()) out += "\n";
  }
  return out;
}

// Replaces each routine's block of `using std::f;` lines (kUsings) by one line naming only
// the functions its body calls.
std::string only_used_functions(const std::string& text, const std::string& block) {
  static const char* const kFunctions[] = {"abs",  "acos", "asin", "atan",    "atan2", "cos",
                                           "cosh", "exp",  "log",  "pow",     "sin",   "sinh",
                                           "sqrt", "tan",  "tanh", "copysign"};
  std::string out;
  std::size_t at = 0;
  for (std::size_t found = text.find(block); found != std::string::npos;
       found = text.find(block, at)) {
    out += text.substr(at, found - at);
    at = found + block.size();
    const std::size_t end = std::min(text.find("\n}\n", at), text.size());
    const std::string body = text.substr(at, end - at);
    std::string usings;
    for (const char* f : kFunctions) {
      const std::string call = std::string(f) + "(";
      for (std::size_t c = body.find(call); c != std::string::npos; c = body.find(call, c + 1)) {
        const char before = c == 0 ? ' ' : body[c - 1];
        if (std::isalnum(static_cast<unsigned char>(before)) || before == '_' || before == ':')
          continue;
        usings += std::string(usings.empty() ? "  " : " ") + "using std::" + f + ";";
        break;
      }
    }
    if (!usings.empty()) out += usings + "\n";
  }
  return out + text.substr(at);
}

}  // namespace impactgen
