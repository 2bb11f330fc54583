// @file text_escape.hpp: user text (file names, descriptions, expressions, keys) made safe to
// copy into generated C++ (a // comment or a string literal it cannot end, extend or break) or
// into a diagnostic (a line it cannot break or colour).
#pragma once

#include <string>

namespace impactgen {

// `text` for one line of a // comment: control characters (a newline would end the comment and
// start code) become C escapes (\n, \t, \ooo), and a backslash before whitespace or at the end
// (a line splice would swallow the next line) becomes \134; other bytes, UTF-8 included, stay
std::string comment_safe(const std::string& text);

// `text` for one line of a diagnostic on a terminal: every control character (NUL, ESC, a
// newline that would start a forged `FILE:LINE:COL: error:` line) becomes \xHH, as the
// expression parser shows a stray byte; other bytes, UTF-8 included, stay
std::string message_safe(const std::string& text);

// `text` as the inside of a C++ string literal: quotes, backslashes, control characters and
// trigraph-forming `??` escaped (octal escapes: never extended by the next character)
std::string string_literal_safe(const std::string& text);

}  // namespace impactgen
