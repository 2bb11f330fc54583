// @file hostile_support.hpp: what the hostile-input tests share: a small valid model to edit,
// running `impactgen generate` on a model text in a temporary directory, the position of a byte
// offset in a text.
#pragma once

#include <cstdint>
#include <string>

#include "cli_support.hpp"

namespace impactgen_test {

// A valid model with one point (x, y) and one contact: the tests append to or edit it.
inline const std::string kPointModel =
    "name = \"m\"\n[[point]]\nname = \"p\"\nmass = 1\ncoordinates = [\"x\", \"y\"]\n";

// "LINE:COL" of byte `offset` of `text` (1-based; columns count bytes)
inline std::string position_of(const std::string& text, std::size_t offset) {
  std::uint32_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

// A test that writes a model file m.toml and runs `impactgen generate m.toml -o out` on it.
class HostileModelTest : public TempDirTest {
 protected:
  // writes `text` as m.toml and generates it; the run's exit code and output
  RunResult generate(const std::string& text) {
    write_bytes(dir_ / "m.toml", text);
    return run_impactgen("generate m.toml -o out", dir_, dir_);
  }
  // true when the failed run wrote nothing
  bool nothing_written() const { return !std::filesystem::exists(dir_ / "out"); }
};

}  // namespace impactgen_test
