// @file model_source_text.hpp: the model file's text by line and column, and its TOML string
// literals decoded with the position of every byte (for diagnostics inside strings).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "impactgen/model/diagnostics.hpp"

namespace impactgen {

// The model file's text with 1-based line/column addressing.
class SourceText {
 public:
  explicit SourceText(const std::string& text) : text_(text) {
    line_start_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') line_start_.push_back(i + 1);
  }

  // the text of a 1-based line, without its newline (empty when out of range)
  std::string line(std::uint32_t number) const {
    if (number == 0 || number > line_start_.size()) return {};
    const std::size_t start = line_start_[number - 1];
    const std::size_t end = text_.find('\n', start);
    std::string out = text_.substr(start, end == std::string::npos ? end : end - start);
    if (!out.empty() && out.back() == '\r') out.pop_back();
    return out;
  }

  // byte offset of a position, or npos when it lies outside the text
  std::size_t offset_of(SourcePos pos) const {
    if (pos.line == 0 || pos.line > line_start_.size() || pos.column == 0) return std::string::npos;
    const std::size_t at = line_start_[pos.line - 1] + pos.column - 1;
    return at < text_.size() ? at : std::string::npos;
  }

  // Decodes the TOML string literal that starts at `pos` (its opening quote) and records the
  // position of every decoded byte. Returns false when the literal is not recognised.
  bool decode_string(SourcePos pos, std::string& decoded, std::vector<SourcePos>& where) const;

 private:
  // Where decode_string is: a byte offset and its line and column, moved together.
  struct Cursor {
    std::size_t i;
    SourcePos at;
  };

  // moves over `count` bytes (fewer at the end of the text), keeping line and column in step
  void advance(Cursor& cur, std::size_t count) const;

  // Up to two quotes just before the closing ones of a multi-line string belong to the content
  // (TOML allows """a"""" for `a"`).
  void quotes_before_closing(Cursor& cur, char quote, std::string& decoded,
                             std::vector<SourcePos>& where) const;

  // the byte a one-letter escape (\b \t \n \f \r \" \\) stands for, or 0 for any other letter
  static char simple_escape(char e);

  // the UTF-8 of the code point in the `digits` hexadecimal digits at byte `first`, or nullopt
  // when they are missing or not all hexadecimal
  std::optional<std::string> unicode_escape(std::size_t first, std::size_t digits) const;

  // Decodes the escape sequence at the cursor (a backslash); every decoded byte is attributed to
  // the backslash. A line-ending backslash (multi-line only) trims all whitespace up to the next
  // text. False for an invalid escape.
  bool decode_escape(Cursor& cur, bool multiline, std::string& decoded,
                     std::vector<SourcePos>& where) const;

  const std::string& text_;
  std::vector<std::size_t> line_start_;
};

}  // namespace impactgen
