// @file cli_support.hpp: running the impactgen binary (IMPACTGEN_BINARY) from the generator
// tests as a separate process, the file helpers those tests use and the small valid model they
// write (tests/generator/cli/, test_atomic_file.cpp, test_state_check.cpp, hostile/).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace impactgen_test {

// A valid model for the command-line tests: the point strikes the floor y = 0.
inline constexpr const char* kGoodModel = R"(name = "m"

[[point]]
name = "p"
mass = 2
coordinates = ["x", "y"]

[contacts]
floor = "y"
)";

// A finished run of a command: exit code (-1 when it did not exit normally), stdout, stderr.
struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// the whole content of a file ("" when it cannot be read)
inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// replaces a file's content
inline void write_bytes(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// the names of the entries of a directory (empty when it does not exist)
inline std::set<std::string> listing(const std::filesystem::path& dir) {
  std::set<std::string> names;
  if (!std::filesystem::exists(dir)) return names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.insert(entry.path().filename());
  return names;
}

// quotes a word for /bin/sh
inline std::string quoted(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs `impactgen <args>` through /bin/sh in `cwd`, with `env` (e.g. "A=1 B=2") added to the
// environment and `prefix` before the binary; stdout and stderr go through files in `scratch`.
inline RunResult run_impactgen(const std::string& args, const std::filesystem::path& cwd,
                               const std::filesystem::path& scratch, const std::string& env = {},
                               const std::string& prefix = {}) {
  static int counter = 0;
  const std::filesystem::path out = scratch / (".out" + std::to_string(counter));
  const std::filesystem::path err = scratch / (".err" + std::to_string(counter++));
  const std::string command = "cd " + quoted(cwd.string()) + " && " +
                              (env.empty() ? "" : "env " + env + " ") + prefix +
                              quoted(IMPACTGEN_BINARY) + " " + args + " >" + quoted(out.string()) +
                              " 2>" + quoted(err.string());
  const int status = std::system(command.c_str());
  RunResult run;
  if (status != -1 && WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  run.out = read_bytes(out);
  run.err = read_bytes(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return run;
}

// A test in a fresh temporary directory `dir_`, removed afterwards.
class TempDirTest : public ::testing::Test {
 protected:
  // creates the directory
  void SetUp() override {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "impactgen_cli_XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  // removes it with everything in it
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  std::filesystem::path dir_;
};

}  // namespace impactgen_test
