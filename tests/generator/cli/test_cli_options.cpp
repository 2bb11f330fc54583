// @file test_cli_options.cpp: which options each command takes (issue 20, findings 9 and 12):
// an option of the other command and a single-valued option given twice are usage errors, "--"
// ends the options, eval evaluates at --freeze values, and the namespace a --suffix makes is
// checked as a model name is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using impactgen_test::kGoodModel;
using impactgen_test::listing;
using impactgen_test::read_bytes;
using impactgen_test::RunResult;
using impactgen_test::write_bytes;

// A point on the slope y = k x, struck straight down: the normal, hence the answer, depends on k.
constexpr const char* kSlopeModel = R"(name = "slope"

[parameters]
k = 1

[[point]]
name = "p"
mass = 2
coordinates = ["x", "y"]

[contacts]
slope = "y - k*x"
)";

// At the origin, falling.
constexpr const char* kFallingState = R"({"positions": {"x": 0, "y": 0},
"velocities": {"x": 0, "y": -1}})";

class CliOptions : public impactgen_test::TempDirTest {
 protected:
  // writes the models and the state, so each test only runs commands
  void SetUp() override {
    TempDirTest::SetUp();
    write_bytes(dir_ / "m.toml", kGoodModel);
    write_bytes(dir_ / "slope.toml", kSlopeModel);
    write_bytes(dir_ / "state.json", kFallingState);
  }
  // `impactgen <args>` in the temporary directory
  RunResult impactgen(const std::string& args) {
    return impactgen_test::run_impactgen(args, dir_, dir_);
  }
  // `impactgen generate` on a model named `name` (written as n.toml) with `suffix`
  RunResult generate_named(const std::string& name, const std::string& suffix) {
    std::string text = kGoodModel;
    text.replace(text.find("\"m\""), 3, "\"" + name + "\"");
    write_bytes(dir_ / "n.toml", text);
    return impactgen("generate n.toml -o out --suffix " + suffix);
  }
};

constexpr const char* kEval = "eval m.toml --contact floor --state state.json";

TEST_F(CliOptions, EachCommandRefusesTheOptionsOfTheOther) {
  struct Case {
    std::string command, arguments, option, owner;
  };
  const std::string generate = "generate m.toml -o out ";
  for (const Case& c :
       {Case{kEval, "-o out", "--out", "generate"}, Case{kEval, "--out=out", "--out", "generate"},
        Case{kEval, "--suffix _x", "--suffix", "generate"},
        Case{kEval, "--strategy qr", "--strategy", "generate"},
        Case{generate, "--digits 30", "--digits", "eval"},
        Case{generate, "--state state.json", "--state", "eval"},
        Case{generate, "--state-tolerance 1e-6", "--state-tolerance", "eval"},
        Case{generate, "--no-state-check", "--no-state-check", "eval"}}) {
    const RunResult run = impactgen(c.command + " " + c.arguments);
    const std::string name = c.command.substr(0, c.command.find(' '));
    EXPECT_EQ(run.exit_code, 2) << c.arguments;
    EXPECT_EQ(run.out, "") << c.arguments;
    EXPECT_EQ(run.err, "impactgen " + name + ": " + c.option + " is an option of " + c.owner +
                           ", not of " + name + " (impactgen --help)\n");
  }
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(CliOptions, SingleValuedOptionsGivenTwiceAreRefused) {
  const std::string eval = kEval;
  for (const std::string& args : std::vector<std::string>{
           "generate m.toml -o out --strategy qr --strategy cofactor",
           "generate m.toml -o a --out b", "generate m.toml -o out --suffix _a --suffix=_b",
           eval + " --digits 20 --digits 30", eval + " --state s.json",
           eval + " --no-state-check --no-state-check"}) {
    const RunResult run = impactgen(args);
    EXPECT_EQ(run.exit_code, 2) << args;
    EXPECT_NE(run.err.find(" is given twice; give it once\n"), std::string::npos)
        << args << ": " << run.err;
  }
  EXPECT_TRUE(listing(dir_).count("out") == 0 && listing(dir_).count("a") == 0);
  // the repeatable ones stay repeatable
  EXPECT_EQ(impactgen("generate m.toml -o out --contact floor --contact floor").exit_code, 0);
}

TEST_F(CliOptions, DoubleDashEndsTheOptions) {
  write_bytes(dir_ / "-m.toml", kGoodModel);
  const RunResult run = impactgen("generate -o out -- -m.toml");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(listing(dir_ / "out"), std::set<std::string>{"-m.hpp"});
  EXPECT_EQ(impactgen("generate -o out2 -m.toml").exit_code, 2);  // without "--": an option
}

TEST_F(CliOptions, EvalEvaluatesAtTheFrozenValues) {
  // --freeze k=2 must give the answer of the state file's "parameters": {"k": 2}, not of k = 1
  const RunResult frozen = impactgen(
      "eval slope.toml --contact slope --state state.json "
      "--freeze k=2");
  ASSERT_EQ(frozen.exit_code, 0) << frozen.err;
  write_bytes(dir_ / "k2.json", R"({"positions": {"x": 0, "y": 0},
"velocities": {"x": 0, "y": -1}, "parameters": {"k": 2}})");
  const RunResult given = impactgen("eval slope.toml --contact slope --state k2.json");
  ASSERT_EQ(given.exit_code, 0) << given.err;
  const RunResult unfrozen = impactgen("eval slope.toml --contact slope --state state.json");
  ASSERT_EQ(unfrozen.exit_code, 0) << unfrozen.err;
  const nlohmann::json at_frozen = nlohmann::json::parse(frozen.out);
  const nlohmann::json at_given = nlohmann::json::parse(given.out);
  EXPECT_EQ(at_frozen["velocities_after"], at_given["velocities_after"]);
  EXPECT_NE(at_frozen["velocities_after"], nlohmann::json::parse(unfrozen.out)["velocities_after"]);
  EXPECT_EQ(at_frozen["frozen"], nlohmann::json::parse(R"({"k": "2"})"));
  EXPECT_FALSE(at_given.contains("frozen"));
  // a frozen parameter is not a parameter of the state any more
  EXPECT_EQ(impactgen("eval slope.toml --contact slope --state k2.json --freeze k").exit_code, 1);
}

TEST_F(CliOptions, SuffixedNamespaceIsCheckedAsAModelName) {
  struct Case {
    const char* name;
    const char* suffix;
    const char* why;
  };
  const std::string macro =
      "is a macro of the C/C++ headers generated code is compiled with (it would be replaced in "
      "the header)";
  for (const Case& c : {
           Case{"M_", "PI", ""},
           Case{"NU", "LL", ""},
           Case{"lin", "ux", ""},
           Case{"flo", "or",
                "would clash, as the generated namespace, with the C library's global 'floor'"},
           Case{"impact", "gen",
                "would clash, as the generated namespace, with 'impactgen' (a namespace of the "
                "same name)"},
           Case{"ma", "in",
                "would clash, as the generated namespace, with 'main' (the program's main "
                "function)"},
           Case{"st", "d",
                "would clash, as the generated namespace, with 'std' (a namespace of the same "
                "name)"},
           Case{"a_", "_b",
                "is reserved (names starting with '_' or containing '__' belong to C++)"},
       }) {
    const RunResult run = generate_named(c.name, c.suffix);
    EXPECT_EQ(run.exit_code, 1) << c.name << c.suffix;
    EXPECT_EQ(run.err, std::string("n.toml: error: --suffix ") + c.suffix + ": the namespace '" +
                           c.name + c.suffix + "' " + (*c.why ? c.why : macro) + "\n");
  }
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  const RunResult fine = generate_named("M_", "PIX");
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  EXPECT_NE(read_bytes(dir_ / "out" / "nPIX.hpp").find("namespace M_PIX {"), std::string::npos);
}

// the alternatives of every "<flag> a|b|c" in `text` (e.g. "--strategy auto|cofactor|qr")
std::vector<std::set<std::string>> listed_alternatives(const std::string& text,
                                                       const std::string& flag) {
  std::vector<std::set<std::string>> lists;
  for (std::size_t at = text.find(flag + " "); at != std::string::npos;
       at = text.find(flag + " ", at + 1)) {
    std::size_t begin = at + flag.size() + 1, end = begin;
    while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) ||
                                 text[end] == '|' || text[end] == '_'))
      ++end;
    const std::string words = text.substr(begin, end - begin);
    if (words.find('|') == std::string::npos) continue;  // "--strategy qr": not a list
    std::set<std::string> list;
    for (std::size_t from = 0; from <= words.size();) {
      const std::size_t bar = std::min(words.find('|', from), words.size());
      list.insert(words.substr(from, bar - from));
      from = bar + 1;
    }
    lists.push_back(list);
  }
  return lists;
}

TEST_F(CliOptions, DocumentedStrategiesAreTheToolsOwn) {
  // generated-api.md and the CMake function listed auto|cofactor|qr, without householder
  // (issue 20, finding 19)
  const std::set<std::string> strategies = {"auto", "cofactor", "qr", "householder"};
  for (const std::string& name : strategies)
    EXPECT_EQ(impactgen("generate m.toml -o out_" + name + " --strategy " + name).exit_code, 0)
        << name;
  const fs::path source = IMPACTGEN_SOURCE_DIR;
  std::size_t lists = 0;
  for (const char* file : {"docs/generated-api.md", "README.md", "cmake/ImpactgenGenerate.cmake"}) {
    const std::string text = read_bytes(source / file);
    for (const char* flag : {"--strategy", "STRATEGY"})
      for (const std::set<std::string>& list : listed_alternatives(text, flag)) {
        EXPECT_EQ(list, strategies) << file << ": " << flag;
        ++lists;
      }
  }
  EXPECT_GE(lists, 3u);  // the synopsis, the CMake section, the function's comment
  // theory.md once called householder the default for two or more rows: auto decides by cost
  const std::string theory = read_bytes(source / "docs/theory.md");
  EXPECT_EQ(theory.find("the default for two or more"), std::string::npos);
}

}  // namespace
