// @file test_fast_math.cpp: -ffast-math lets the compiler assume no NaN and no inf, so the
// checks behind non_finite_input and degenerate vanish and routines answered ok with NaN
// outputs (issue 20, finding 13): a generated header and the runtime's types refuse to compile
// under it, with the reason.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "hostile_support.hpp"

namespace impactgen_test {
namespace {

using FastMath = HostileModelTest;

// compiles `source` (in the temporary directory) with `flags`; the compiler's exit status and
// its messages in `messages`
int compile(const std::filesystem::path& dir, const std::string& source, const std::string& flags,
            std::string& messages) {
  write_bytes(dir / "use.cpp", source);
  const std::filesystem::path log = dir / "compile.log";
  const std::string command =
      std::string(IMPACTGEN_CXX_COMPILER) + " -std=c++17 -fsyntax-only " + flags + " -I" +
      quoted(IMPACTGEN_RUNTIME_INCLUDE) + " -I" + quoted((dir / "out").string()) + " " +
      quoted((dir / "use.cpp").string()) + " >" + quoted(log.string()) + " 2>&1";
  const int status = std::system(command.c_str());
  messages = read_bytes(log);
  return status;
}

TEST_F(FastMath, GeneratedHeaderRefusesToCompile) {
  ASSERT_EQ(generate(kPointModel + "[contacts]\nc = \"y\"\n").exit_code, 0);
  const std::string use = "#include \"m.hpp\"\nint main() { return 0; }\n";
  std::string messages;
  EXPECT_EQ(compile(dir_, use, "", messages), 0) << messages;
  for (const char* flags : {"-ffast-math", "-ffinite-math-only", "-O2 -ffast-math"}) {
    EXPECT_NE(compile(dir_, use, flags, messages), 0) << flags;
    EXPECT_NE(messages.find("m.toml: compiled with -ffast-math or -ffinite-math-only, under "
                            "which NaN and inf checks are removed and the status contract does "
                            "not hold"),
              std::string::npos)
        << flags << ": " << messages;
  }
  // -ffast-math with finite math turned back on keeps the checks: accepted
  EXPECT_EQ(compile(dir_, use, "-ffast-math -fno-finite-math-only", messages), 0) << messages;
}

TEST_F(FastMath, RuntimeTypesRefuseToCompile) {
  const std::string use = "#include \"impactgen/impact_types.hpp\"\nint main() { return 0; }\n";
  std::string messages;
  EXPECT_EQ(compile(dir_, use, "", messages), 0) << messages;
  EXPECT_NE(compile(dir_, use, "-ffast-math", messages), 0);
  EXPECT_NE(messages.find("impactgen: compiled with -ffast-math or -ffinite-math-only"),
            std::string::npos)
      << messages;
}

}  // namespace
}  // namespace impactgen_test
