// @file text_escape.cpp: escaping of user text copied into generated headers and diagnostics.
#include "impactgen/support/text_escape.hpp"

#include <cstdio>

namespace impactgen {
namespace {

// the C escape of a control character: \n, \r, \t, else three octal digits
std::string control_escape(unsigned char c) {
  if (c == '\n') return "\\n";
  if (c == '\r') return "\\r";
  if (c == '\t') return "\\t";
  char octal[8];
  std::snprintf(octal, sizeof octal, "\\%03o", static_cast<unsigned>(c));
  return octal;
}

// true for the bytes that are not printable text: C0 controls and DEL
bool is_control(unsigned char c) { return c < 0x20 || c == 0x7f; }

}  // namespace

std::string comment_safe(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const bool line_end_follows = i + 1 == text.size() || text[i + 1] == ' ' ||
                                  is_control(static_cast<unsigned char>(text[i + 1]));
    if (is_control(c))
      out += control_escape(c);
    else if (c == '\\' && line_end_follows)
      out += "\\134";
    else
      out += static_cast<char>(c);
  }
  return out;
}

std::string message_safe(const std::string& text) {
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  for (const char byte : text) {
    const auto c = static_cast<unsigned char>(byte);
    if (is_control(c))
      out += std::string("\\x") + kHex[c >> 4] + kHex[c & 0xF];
    else
      out += byte;
  }
  return out;
}

std::string string_literal_safe(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (is_control(c))
      out += control_escape(c);
    else if (c == '"' || c == '\\')
      out += std::string("\\") + static_cast<char>(c);
    else if (c == '?' && i + 1 < text.size() && text[i + 1] == '?')
      out += "?\\";  // ?\? : no trigraph
    else
      out += static_cast<char>(c);
  }
  return out;
}

}  // namespace impactgen
