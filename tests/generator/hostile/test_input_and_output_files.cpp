// @file test_input_and_output_files.cpp: files that are not what a run expects (issue 20,
// finding 18): a FIFO as the model or the state file is refused unread (it blocked forever), a
// header name of 255 bytes is written (its temporary's name was too long), and what a killed
// run left in the output directory is removed by the next run, not what a running one has.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

#include "hostile_support.hpp"

namespace impactgen_test {
namespace {

using InputAndOutputFiles = HostileModelTest;

// every run here ends within seconds, or `timeout` ends it with 124
constexpr const char* kTimeout = "timeout 20 ";

TEST_F(InputAndOutputFiles, FifoModelFileIsRefusedUnread) {
  ASSERT_EQ(::mkfifo((dir_ / "m.toml").c_str(), 0600), 0);
  const RunResult run = run_impactgen("generate m.toml -o out", dir_, dir_, {}, kTimeout);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "m.toml: error: the model file is not a regular file (a FIFO, a device or a "
            "directory is refused unread: it could block or never end); give a file\n");
  EXPECT_TRUE(nothing_written());
}

TEST_F(InputAndOutputFiles, FifoStateFileIsRefusedUnread) {
  write_bytes(dir_ / "m.toml", kPointModel + "[contacts]\nc = \"y\"\n");
  ASSERT_EQ(::mkfifo((dir_ / "state.json").c_str(), 0600), 0);
  const RunResult run =
      run_impactgen("eval m.toml --contact c --state state.json", dir_, dir_, {}, kTimeout);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "state.json: error: the state file is not a regular file (a FIFO, a device or a "
            "directory is refused unread: it could block or never end); give a file\n");
  EXPECT_EQ(run.out, "");
}

TEST_F(InputAndOutputFiles, HeaderNameOfTheFullLengthIsWritten) {
  // a model file of 255 bytes (NAME_MAX) gives a header of 254: "<name>.tmp.<16 hex>" was 275
  const std::string stem(250, 'a');
  write_bytes(dir_ / (stem + ".toml"), kPointModel + "[contacts]\nc = \"y\"\n");
  const RunResult run = run_impactgen("generate " + stem + ".toml -o out", dir_, dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(listing(dir_ / "out"), std::set<std::string>{stem + ".hpp"});
}

// the pid of a process that has exited (and been reaped): no process has it now
pid_t finished_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST_F(InputAndOutputFiles, LeftoversOfAKilledRunAreRemovedByTheNext) {
  std::filesystem::create_directories(dir_ / "out");
  const std::string dead = ".impactgen." + std::to_string(finished_pid()) + ".0123456789abcdef";
  const std::string alive = ".impactgen." + std::to_string(::getpid()) + ".0123456789abcdef";
  for (const std::string& name : {dead + ".tmp", dead + ".old", alive + ".tmp", dead + ".txt"})
    write_bytes(dir_ / "out" / name, "left over");
  // a link planted under a leftover's name is removed, never followed
  write_bytes(dir_ / "victim", "precious\n");
  const std::string planted =
      ".impactgen." + std::to_string(finished_pid()) + ".fedcba9876543210.old";
  std::filesystem::create_symlink("../victim", dir_ / "out" / planted);
  const RunResult run = generate(kPointModel + "[contacts]\nc = \"y\"\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(read_bytes(dir_ / "victim"), "precious\n");
  // the dead runs' temporaries and backups go; a live process's and any other file stay
  EXPECT_EQ(listing(dir_ / "out"), (std::set<std::string>{alive + ".tmp", dead + ".txt", "m.hpp"}));
}

}  // namespace
}  // namespace impactgen_test
