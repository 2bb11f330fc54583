// @file test_generate_outputs.cpp: the output side of `impactgen generate`, run as a separate
// process in a fresh temporary directory: all headers of a run or none (a directory in an
// output's place, two models with one output path, an output over a model file of the run), links
// never followed (a planted temporary, an output that is a link), and user text (file names,
// descriptions) copied into a header as comments and string literals that cannot inject code.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;

using impactgen_test::kGoodModel;
using impactgen_test::listing;
using impactgen_test::quoted;
using impactgen_test::read_bytes;
using impactgen_test::RunResult;
using impactgen_test::write_bytes;

class GenerateOutputs : public impactgen_test::TempDirTest {
 protected:
  // Runs `impactgen <args>` in the temporary directory, `prefix` (shell text) before it.
  RunResult impactgen(const std::string& args, const std::string& prefix = {}) {
    return impactgen_test::run_impactgen(args, dir_, dir_, {}, prefix);
  }
};

TEST_F(GenerateOutputs, ADirectoryInAnOutputsPlaceWritesNothing) {
  write_bytes(dir_ / "a.toml", kGoodModel);
  write_bytes(dir_ / "b.toml", kGoodModel);
  fs::create_directories(dir_ / "out" / "b.hpp");
  const RunResult run = impactgen("generate a.toml b.toml -o out");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "out/b.hpp: error: a directory is in the output's place: remove it or choose another "
            "output directory\n");
  EXPECT_EQ(listing(dir_ / "out"), std::set<std::string>{"b.hpp"});  // a.hpp not written

  // the same before the output directory exists: it is not created either
  const RunResult fresh = impactgen("generate a.toml b.toml -o out/b.hpp/deeper/x");
  EXPECT_EQ(fresh.exit_code, 0) << fresh.err;  // a directory b.hpp is fine as a parent
  write_bytes(dir_ / "file", "not a directory");
  const RunResult under_file = impactgen("generate a.toml -o file/out");
  EXPECT_EQ(under_file.exit_code, 1);
  EXPECT_EQ(under_file.err,
            "file/out/a.hpp: error: a part of the output directory is not a directory\n");
}

TEST_F(GenerateOutputs, TwoModelsWithOneOutputPathAreRefused) {
  write_bytes(dir_ / "m.toml", kGoodModel);
  fs::create_directories(dir_ / "sub");
  write_bytes(dir_ / "sub" / "m.toml", kGoodModel);
  const RunResult run = impactgen("generate m.toml sub/m.toml -o out");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "out/m.hpp: error: two outputs of this run have this path (from m.toml and "
            "sub/m.toml): give the model files different names, or generate them into different "
            "directories\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));

  // through a link to an existing directory: refused, nothing written there
  fs::create_directories(dir_ / "out");
  fs::create_directory_symlink("out", dir_ / "alias");
  const RunResult same = impactgen("generate m.toml sub/m.toml -o ./sub/../alias");
  EXPECT_EQ(same.exit_code, 1);
  EXPECT_NE(same.err.find("error: two outputs of this run have this path"), std::string::npos);
  EXPECT_EQ(listing(dir_ / "out"), std::set<std::string>{});

  // the same model twice is the same collision
  EXPECT_EQ(impactgen("generate m.toml m.toml -o out").exit_code, 1);
  // different suffixes are different paths
  EXPECT_EQ(impactgen("generate m.toml -o out --suffix _a").exit_code, 0);
}

TEST_F(GenerateOutputs, AModelIsNeverItsOwnOutput) {
  write_bytes(dir_ / "m.hpp", kGoodModel);  // a model file whose name is its header's name
  const RunResult run = impactgen("generate m.hpp -o .");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "./m.hpp: error: the output would overwrite its own model file m.hpp\n");
  EXPECT_EQ(read_bytes(dir_ / "m.hpp"), kGoodModel);

  // the directories are compared canonically: alias is a link to ., sub/.. is .
  fs::create_directories(dir_ / "sub");
  fs::create_directory_symlink(".", dir_ / "alias");
  const RunResult linked = impactgen("generate sub/../m.hpp -o alias");
  EXPECT_EQ(linked.exit_code, 1);
  EXPECT_EQ(linked.err,
            "alias/m.hpp: error: the output would overwrite its own model file sub/../m.hpp\n");
  EXPECT_EQ(read_bytes(dir_ / "m.hpp"), kGoodModel);

  // nor another model's file of the run: x.toml's header sub/x_s.hpp is the second model
  write_bytes(dir_ / "x.toml", kGoodModel);
  write_bytes(dir_ / "sub" / "x_s.hpp", kGoodModel);
  const RunResult other = impactgen("generate x.toml sub/x_s.hpp -o sub --suffix _s");
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_EQ(other.err,
            "sub/x_s.hpp: error: the output would overwrite the model file sub/x_s.hpp\n");
  EXPECT_EQ(read_bytes(dir_ / "sub" / "x_s.hpp"), kGoodModel);
  EXPECT_FALSE(fs::exists(dir_ / "sub" / "x_s_s.hpp"));
}

TEST_F(GenerateOutputs, APlantedTemporaryLinkIsNotFollowed) {
  write_bytes(dir_ / "m.toml", kGoodModel);
  write_bytes(dir_ / "victim", "precious\n");
  fs::create_directories(dir_ / "out");
  // the former temporary name, DIR/<stem>.hpp.tmp.<pid>: exec keeps the shell's pid ($$)
  const RunResult run =
      impactgen("generate m.toml -o out", "ln -s ../victim out/m.hpp.tmp.$$ && exec ");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(read_bytes(dir_ / "victim"), "precious\n");
  struct stat st {};
  ASSERT_EQ(::lstat((dir_ / "out" / "m.hpp").c_str(), &st), 0);
  EXPECT_TRUE(S_ISREG(st.st_mode));  // the header itself, not the planted link
  EXPECT_NE(read_bytes(dir_ / "out" / "m.hpp").find("namespace m {"), std::string::npos);
  EXPECT_EQ(listing(dir_ / "out").size(), 2u);  // the header and the planted link, no temporary
}

TEST_F(GenerateOutputs, AnOutputThatIsALinkIsReplacedNotWrittenThrough) {
  write_bytes(dir_ / "m.toml", kGoodModel);
  write_bytes(dir_ / "victim", "precious\n");
  fs::create_directories(dir_ / "out");
  fs::create_symlink("../victim", dir_ / "out" / "m.hpp");
  const RunResult run = impactgen("generate m.toml -o out");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(read_bytes(dir_ / "victim"), "precious\n");
  EXPECT_FALSE(fs::is_symlink(dir_ / "out" / "m.hpp"));
  EXPECT_EQ(listing(dir_ / "out"), std::set<std::string>{"m.hpp"});

  // a FIFO in an output's place is refused (reading it to compare would block)
  ASSERT_EQ(::mkfifo((dir_ / "out" / "f.hpp").c_str(), 0600), 0);
  write_bytes(dir_ / "f.toml", kGoodModel);
  const RunResult fifo = impactgen("generate f.toml -o out");
  EXPECT_EQ(fifo.exit_code, 1);
  EXPECT_EQ(fifo.err,
            "out/f.hpp: error: something other than a regular file is in the output's place: "
            "remove it\n");
}

TEST_F(GenerateOutputs, UserTextCannotInjectCode) {
  // a file name with a newline, a quote and a backslash, a description with control characters
  // and a line-splicing backslash at its end: each line the emitter copies them into must stay
  // a comment, and the #error literal must stay one string
  const std::string name = "m\n#error injected \"\\.toml";
  std::string model = kGoodModel;
  model.insert(model.find('\n') + 1,
               "description = \"nul \\u0000 bell \\u0007 cr \\r newline \\n#error injected too "
               "\\\\\"\n");
  write_bytes(dir_ / name, model);
  const RunResult run = impactgen("generate " + quoted(name) + " -o out");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const fs::path header = dir_ / "out" / "m\n#error injected \"\\.hpp";
  const std::string text = read_bytes(header);
  EXPECT_EQ(text.find("\n#error injected"), std::string::npos);
  EXPECT_EQ(text.find('\0'), std::string::npos);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("from m\\n#error injected \"\\.toml. DO NOT EDIT!"), std::string::npos);
  EXPECT_NE(text.find("#error \"m\\n#error injected \\\"\\\\.toml was compiled"),
            std::string::npos);
  // and it compiles, with the warnings about splices and null characters as errors
  fs::copy_file(header, dir_ / "h.hpp");
  write_bytes(dir_ / "use.cpp", "#include \"h.hpp\"\nint main() { return m::kNumContacts - 1; }\n");
  const std::string command = std::string(IMPACTGEN_CXX_COMPILER) +
                              " -std=c++17 -fsyntax-only -Wall -Wextra -Wcomment -Werror -I" +
                              quoted(std::string(IMPACTGEN_SOURCE_DIR) + "/runtime/include") + " " +
                              quoted((dir_ / "use.cpp").string()) + " 2>" +
                              quoted((dir_ / "compile.err").string());
  EXPECT_EQ(std::system(command.c_str()), 0) << read_bytes(dir_ / "compile.err");
}

}  // namespace
