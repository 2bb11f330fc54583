// @file model_source_text.cpp: decoding TOML string literals byte by byte, with positions.
#include "impactgen/model/model_source_text.hpp"

#include <cctype>

#include "impactgen/support/utf8.hpp"

namespace impactgen {

// Decodes the TOML string literal that starts at `pos` (its opening quote) and records the
// position of every decoded byte. Returns false when the literal is not recognised.
bool SourceText::decode_string(SourcePos pos, std::string& decoded,
                               std::vector<SourcePos>& where) const {
  Cursor cur{offset_of(pos), pos};
  if (cur.i == std::string::npos) return false;
  const char quote = text_[cur.i];
  if (quote != '"' && quote != '\'') return false;
  const bool multiline = text_.compare(cur.i, 3, std::string(3, quote)) == 0;
  advance(cur, multiline ? 3 : 1);
  if (multiline) {  // a newline right after the opening quotes is trimmed
    if (text_.compare(cur.i, 2, "\r\n") == 0)
      advance(cur, 2);
    else if (cur.i < text_.size() && text_[cur.i] == '\n')
      advance(cur, 1);
  }
  const std::string closing(multiline ? 3 : 1, quote);
  while (cur.i < text_.size()) {
    if (text_.compare(cur.i, closing.size(), closing) == 0) {
      if (multiline) quotes_before_closing(cur, quote, decoded, where);
      where.push_back(cur.at);  // the end of the text: the closing quote
      return true;
    }
    const char c = text_[cur.i];
    if (!multiline && (c == '\n' || c == '\r')) return false;
    if (c == '\\' && quote != '\'') {
      if (!decode_escape(cur, multiline, decoded, where)) return false;
      continue;
    }
    if (multiline && c == '\r' && cur.i + 1 < text_.size() && text_[cur.i + 1] == '\n') {
      advance(cur, 1);  // toml11 keeps "\n" of a CRLF line ending
      continue;
    }
    decoded += c;
    where.push_back(cur.at);
    advance(cur, 1);
  }
  return false;
}

// moves over `count` bytes (fewer at the end of the text), keeping line and column in step
void SourceText::advance(Cursor& cur, std::size_t count) const {
  for (std::size_t k = 0; k < count && cur.i < text_.size(); ++k, ++cur.i) {
    if (text_[cur.i] == '\n') {
      ++cur.at.line;
      cur.at.column = 1;
    } else {
      ++cur.at.column;
    }
  }
}

// Up to two quotes just before the closing ones of a multi-line string belong to the content
// (TOML allows """a"""" for `a"`).
void SourceText::quotes_before_closing(Cursor& cur, char quote, std::string& decoded,
                                       std::vector<SourcePos>& where) const {
  std::size_t extra = 0;
  while (extra < 2 && cur.i + 3 + extra < text_.size() && text_[cur.i + 3 + extra] == quote)
    ++extra;
  for (std::size_t k = 0; k < extra; ++k) {
    decoded += quote;
    where.push_back(cur.at);
    advance(cur, 1);
  }
}

// the byte a one-letter escape (\b \t \n \f \r \" \\) stands for, or 0 for any other letter
char SourceText::simple_escape(char e) {
  switch (e) {
    case 'b':
      return '\b';
    case 't':
      return '\t';
    case 'n':
      return '\n';
    case 'f':
      return '\f';
    case 'r':
      return '\r';
    case '"':
      return '"';
    case '\\':
      return '\\';
    default:
      return 0;
  }
}

// the UTF-8 of the code point in the `digits` hexadecimal digits at byte `first`, or nullopt
// when they are missing or not all hexadecimal
std::optional<std::string> SourceText::unicode_escape(std::size_t first, std::size_t digits) const {
  if (first + digits > text_.size()) return std::nullopt;
  std::uint32_t cp = 0;
  for (std::size_t k = 0; k < digits; ++k) {
    const char h = text_[first + k];
    if (!std::isxdigit(static_cast<unsigned char>(h))) return std::nullopt;
    cp = cp * 16 +
         static_cast<std::uint32_t>(std::isdigit(static_cast<unsigned char>(h))
                                        ? h - '0'
                                        : std::tolower(static_cast<unsigned char>(h)) - 'a' + 10);
  }
  return utf8_encoding(cp);
}

// Decodes the escape sequence at the cursor (a backslash); every decoded byte is attributed to
// the backslash. A line-ending backslash (multi-line only) trims all whitespace up to the next
// text. False for an invalid escape.
bool SourceText::decode_escape(Cursor& cur, bool multiline, std::string& decoded,
                               std::vector<SourcePos>& where) const {
  const SourcePos backslash = cur.at;
  if (cur.i + 1 >= text_.size()) return false;
  const char e = text_[cur.i + 1];
  std::string bytes;
  std::size_t length = 2;
  if (const char byte = simple_escape(e); byte != 0) {
    bytes = std::string(1, byte);
  } else if (e == 'u' || e == 'U') {
    const std::size_t digits = e == 'u' ? 4 : 8;
    const std::optional<std::string> encoded = unicode_escape(cur.i + 2, digits);
    if (!encoded) return false;
    bytes = *encoded;
    length = 2 + digits;
  } else {
    std::size_t j = cur.i + 1;
    while (j < text_.size() && (text_[j] == ' ' || text_[j] == '\t')) ++j;
    if (!multiline || j >= text_.size() || (text_[j] != '\n' && text_[j] != '\r')) return false;
    advance(cur, j - cur.i);
    while (cur.i < text_.size() && std::string(" \t\r\n").find(text_[cur.i]) != std::string::npos)
      advance(cur, 1);
    return true;
  }
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    decoded += bytes[k];
    where.push_back(backslash);
  }
  advance(cur, length);
  return true;
}
}  // namespace impactgen
