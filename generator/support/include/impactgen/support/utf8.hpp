// @file utf8.hpp: validation of UTF-8 text (TOML files must be UTF-8, and toml11 reads past
// its buffer on some invalid bytes, so the reader checks before handing the text over), and the
// encoding of a code point (the \u escapes of TOML and JSON strings).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace impactgen {

// the offset of the first byte that does not start or continue a well-formed UTF-8 sequence
// (overlong forms, surrogates and code points beyond U+10FFFF included), or npos
std::size_t first_invalid_utf8(std::string_view text);

// the UTF-8 encoding of the code point `cp` (1 to 4 bytes; not checked for surrogates)
std::string utf8_encoding(std::uint32_t cp);

}  // namespace impactgen
