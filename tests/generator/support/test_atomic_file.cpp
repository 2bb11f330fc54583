// @file test_atomic_file.cpp: the all-or-nothing writer (generator/atomic_file.hpp) where the
// command line cannot reach: a rename that fails after others succeeded puts the previous files
// back (from hard links, or from copies where link(2) fails), new files of the run are removed,
// and exclusive creation refuses files and links already there; and the escaping of user text
// for comments and string literals (text_escape.hpp).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>

#include "cli_support.hpp"
#include "impactgen/support/atomic_file.hpp"
#include "impactgen/support/text_escape.hpp"

namespace {

namespace fs = std::filesystem;

using impactgen_test::listing;
using impactgen_test::read_bytes;
using impactgen_test::write_bytes;

// renames calls before the failing one, and the calls made
int g_renames_allowed = 0;
int g_renames = 0;
// rename(2) that fails with EIO once g_renames_allowed calls have succeeded
int failing_rename(const char* from, const char* to) {
  if (g_renames++ >= g_renames_allowed) {
    errno = EIO;
    return -1;
  }
  return ::rename(from, to);
}

class AtomicFile : public impactgen_test::TempDirTest {};

TEST_F(AtomicFile, AFailedRenameRestoresTheFilesAlreadyReplaced) {
  write_bytes(dir_ / "a.hpp", "old a\n");
  write_bytes(dir_ / "c.hpp", "old c\n");
  const std::vector<impactgen::OutputFile> files = {{(dir_ / "a.hpp").string(), "new a\n", ""},
                                                    {(dir_ / "b.hpp").string(), "new b\n", ""},
                                                    {(dir_ / "c.hpp").string(), "new c\n", ""}};
  for (int allowed = 0; allowed < 3; ++allowed) {
    g_renames_allowed = allowed;
    g_renames = 0;
    impactgen::WriteError error;
    EXPECT_FALSE(impactgen::write_files_atomically(files, error, {&failing_rename, nullptr}));
    EXPECT_EQ(g_renames, allowed + 1);
    EXPECT_EQ(error.path, files[static_cast<std::size_t>(allowed)].path);
    EXPECT_EQ(error.message, "cannot replace the file: " + std::string(std::strerror(EIO)));
    // the previous files back, the new one gone, no temporary or backup left
    EXPECT_EQ(read_bytes(dir_ / "a.hpp"), "old a\n");
    EXPECT_EQ(read_bytes(dir_ / "c.hpp"), "old c\n");
    EXPECT_EQ(listing(dir_), (std::set<std::string>{"a.hpp", "c.hpp"})) << allowed;
  }
  impactgen::WriteError error;
  ASSERT_TRUE(impactgen::write_files_atomically(files, error)) << error.message;
  EXPECT_EQ(read_bytes(dir_ / "b.hpp"), "new b\n");
  EXPECT_EQ(listing(dir_), (std::set<std::string>{"a.hpp", "b.hpp", "c.hpp"}));
}

// link(2) of a file system without hard links
int no_hard_links(const char*, const char*) {
  errno = EPERM;
  return -1;
}

TEST_F(AtomicFile, WithoutHardLinksThePreviousFilesAreKeptAsCopies) {
  write_bytes(dir_ / "a.hpp", "old a\n");
  ASSERT_EQ(::chmod((dir_ / "a.hpp").c_str(), 0640), 0);
  write_bytes(dir_ / "target", "link target\n");
  fs::create_symlink("target", dir_ / "c.hpp");
  const std::vector<impactgen::OutputFile> files = {{(dir_ / "a.hpp").string(), "new a\n", ""},
                                                    {(dir_ / "c.hpp").string(), "new c\n", ""}};
  g_renames_allowed = 1;  // a.hpp replaced, then c.hpp fails: a.hpp comes back from its copy
  g_renames = 0;
  impactgen::WriteError error;
  EXPECT_FALSE(impactgen::write_files_atomically(files, error, {&failing_rename, &no_hard_links}));
  EXPECT_EQ(error.path, files[1].path);
  EXPECT_EQ(read_bytes(dir_ / "a.hpp"), "old a\n");
  EXPECT_EQ(fs::status(dir_ / "a.hpp").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_TRUE(fs::is_symlink(dir_ / "c.hpp"));
  EXPECT_EQ(listing(dir_), (std::set<std::string>{"a.hpp", "c.hpp", "target"}));

  ASSERT_TRUE(impactgen::write_files_atomically(files, error, {nullptr, &no_hard_links}))
      << error.message;
  EXPECT_EQ(read_bytes(dir_ / "a.hpp"), "new a\n");
  EXPECT_EQ(read_bytes(dir_ / "c.hpp"), "new c\n");
  EXPECT_EQ(read_bytes(dir_ / "target"), "link target\n");
  EXPECT_EQ(listing(dir_), (std::set<std::string>{"a.hpp", "c.hpp", "target"}));
}

TEST_F(AtomicFile, AFailedRunRemovesTheDirectoriesItCreated) {
  const std::vector<impactgen::OutputFile> files = {
      {(dir_ / "new" / "deeper" / "a.hpp").string(), "a\n", ""}};
  g_renames_allowed = 0;
  g_renames = 0;
  impactgen::WriteError error;
  EXPECT_FALSE(impactgen::write_files_atomically(files, error, {&failing_rename, nullptr}));
  EXPECT_EQ(listing(dir_), std::set<std::string>{});
}

TEST_F(AtomicFile, NewFilesAreCreatedExclusively) {
  const fs::path fresh = dir_ / "fresh";
  const int fd = impactgen::open_new_file(fresh.string());
  ASSERT_GE(fd, 0);
  ::close(fd);
  EXPECT_EQ(impactgen::open_new_file(fresh.string()), -1);  // a file already there
  EXPECT_EQ(errno, EEXIST);
  write_bytes(dir_ / "victim", "precious\n");
  fs::create_symlink("victim", dir_ / "link");
  fs::create_symlink("absent", dir_ / "dangling");
  EXPECT_EQ(impactgen::open_new_file((dir_ / "link").string()), -1);      // a link
  EXPECT_EQ(impactgen::open_new_file((dir_ / "dangling").string()), -1);  // a dangling link
  EXPECT_FALSE(fs::exists(dir_ / "absent"));
  EXPECT_EQ(read_bytes(dir_ / "victim"), "precious\n");
}

TEST(TextEscape, CommentsCannotEndOrSplice) {
  EXPECT_EQ(impactgen::comment_safe("plain text, UTF-8 \xc3\xa9"), "plain text, UTF-8 \xc3\xa9");
  EXPECT_EQ(impactgen::comment_safe("a\nb\rc\td"), "a\\nb\\rc\\td");
  EXPECT_EQ(impactgen::comment_safe(std::string("nul\0del\x7f", 8)), "nul\\000del\\177");
  // a backslash that a line break could follow (at the end, before a space) is not kept as one
  EXPECT_EQ(impactgen::comment_safe("end\\"), "end\\134");
  EXPECT_EQ(impactgen::comment_safe("a\\ b"), "a\\134 b");
  EXPECT_EQ(impactgen::comment_safe("\\alpha"), "\\alpha");
}

TEST(TextEscape, StringLiteralsStayOneLiteral) {
  EXPECT_EQ(impactgen::string_literal_safe("m.toml"), "m.toml");
  EXPECT_EQ(impactgen::string_literal_safe("a\"b\\c"), "a\\\"b\\\\c");
  EXPECT_EQ(impactgen::string_literal_safe("a\nb"), "a\\nb");
  EXPECT_EQ(impactgen::string_literal_safe("\x01"
                                           "0"),
            "\\0010");  // octal: never extended
  EXPECT_EQ(impactgen::string_literal_safe("?"
                                           "?/"),
            "?\\?/");  // no trigraph
}

}  // namespace
