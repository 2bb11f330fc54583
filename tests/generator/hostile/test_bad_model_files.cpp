// @file test_bad_model_files.cpp: every model in tests/data/bad_models/ is refused with exactly
// the diagnostics its "# expect: " lines give (message, LINE:COL), exit status 1 and nothing
// written; each is a reproducer of a crash, hang or silent acceptance (issue 10).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "hostile_support.hpp"

namespace impactgen_test {
namespace {

// the diagnostics a bad model's "# expect: " comment lines announce, one per line
std::string expected_diagnostics(const std::string& text) {
  std::istringstream lines(text);
  std::string line, out;
  const std::string tag = "# expect: ";
  while (std::getline(lines, line))
    if (line.rfind(tag, 0) == 0) out += line.substr(tag.size()) + "\n";
  return out;
}

class BadModelFiles : public TempDirTest {};

TEST_F(BadModelFiles, EachIsRefusedAtItsPositionAndWritesNothing) {
  const std::filesystem::path folder =
      std::filesystem::path(IMPACTGEN_SOURCE_DIR) / "tests" / "data" / "bad_models";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".toml") continue;
    ++count;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    const std::string expected = expected_diagnostics(read_bytes(entry.path()));
    ASSERT_NE(expected, "") << "a bad model needs its '# expect: ' lines";
    const RunResult run = run_impactgen(
        "generate " + quoted(name) + " -o " + quoted((dir_ / "out").string()), folder, dir_);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_EQ(run.err, expected);
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
  }
  EXPECT_GT(count, 0) << "no bad models found in " << folder;
}

}  // namespace
}  // namespace impactgen_test
