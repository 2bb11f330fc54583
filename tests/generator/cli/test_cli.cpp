// @file test_cli.cpp: the impactgen command line, run as a separate process in a fresh temporary
// directory: options and exit codes, byte-identical output across runs and processes, atomic
// failure (nothing written or changed on any error) and eval's checks of its state file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "impactgen/support/version.hpp"

namespace {

namespace fs = std::filesystem;

using impactgen_test::kGoodModel;
using impactgen_test::listing;
using impactgen_test::quoted;
using impactgen_test::read_bytes;
using impactgen_test::RunResult;
using impactgen_test::write_bytes;

// the example models, sorted by name
std::vector<fs::path> example_models() {
  std::vector<fs::path> models;
  for (const auto& entry : fs::directory_iterator(fs::path(IMPACTGEN_SOURCE_DIR) / "models"))
    if (entry.path().extension() == ".toml") models.push_back(entry.path());
  std::sort(models.begin(), models.end());
  return models;
}

// A bad model (unknown symbol at 9:14), next to kGoodModel (cli_support.hpp).
constexpr const char* kBadModel = R"(name = "m"

[[point]]
name = "p"
mass = 2
coordinates = ["x", "y"]

[contacts]
floor = "y + z"
)";

class Cli : public impactgen_test::TempDirTest {
 protected:
  // Runs `impactgen <args>` through /bin/sh in `cwd` (default: the temporary directory), with
  // `env` (e.g. "A=1 B=2") added to the environment.
  RunResult impactgen(const std::string& args, const fs::path& cwd = {},
                      const std::string& env = {}, const std::string& prefix = {}) {
    return impactgen_test::run_impactgen(args, cwd.empty() ? dir_ : cwd, dir_, env, prefix);
  }
};

TEST_F(Cli, HelpAndVersion) {
  const RunResult help = impactgen("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("impactgen generate MODEL.toml... -o DIR"), std::string::npos);
  EXPECT_NE(help.out.find("impactgen eval MODEL.toml"), std::string::npos);
  EXPECT_EQ(help.err, "");

  EXPECT_EQ(impactgen("-h").exit_code, 0);
  EXPECT_EQ(impactgen("generate --help").exit_code, 0);

  const RunResult version = impactgen("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out, "impactgen " IMPACTGEN_VERSION_STRING "\n");
  EXPECT_EQ(version.err, "");
}

TEST_F(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(impactgen("").exit_code, 2);

  const RunResult option = impactgen("generate m.toml -o out --bogus");
  EXPECT_EQ(option.exit_code, 2);
  EXPECT_EQ(option.err.rfind("impactgen: unknown option '--bogus'\n", 0), 0u) << option.err;

  const RunResult command = impactgen("compile m.toml");
  EXPECT_EQ(command.exit_code, 2);
  EXPECT_EQ(command.err.rfind("impactgen: unknown command 'compile'\n", 0), 0u) << command.err;

  EXPECT_EQ(impactgen("generate m.toml").exit_code, 2);  // no -o
  EXPECT_EQ(impactgen("generate -o out").exit_code, 2);  // no model
  EXPECT_EQ(impactgen("generate m.toml -o").exit_code, 2);
  EXPECT_EQ(impactgen("eval m.toml --state s.json").exit_code, 2);  // no --contact
  EXPECT_EQ(impactgen("eval m.toml --contact floor --state s.json --digits 3").exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(Cli, GenerateWritesTheHeader) {
  write_bytes(dir_ / "m.toml", kGoodModel);
  const RunResult run = impactgen("generate m.toml -o out/nested");  // the directory is created
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(listing(dir_ / "out" / "nested"), std::set<std::string>{"m.hpp"});
  const std::string header = read_bytes(dir_ / "out" / "nested" / "m.hpp");
  EXPECT_NE(header.find("namespace m {"), std::string::npos);

  // the other spellings of the option
  EXPECT_EQ(impactgen("generate m.toml --out out2").exit_code, 0);
  EXPECT_EQ(impactgen("generate --out=out3 m.toml").exit_code, 0);
  EXPECT_EQ(read_bytes(dir_ / "out2" / "m.hpp"), header);
  EXPECT_EQ(read_bytes(dir_ / "out3" / "m.hpp"), header);
}

// A model with two bilateral rows: auto picks qr for it.
constexpr const char* kTwoRodModel = R"(name = "two_rods"

[parameters]
l = 1

[[point]]
name = "p"
mass = 2
coordinates = ["x", "y"]

[[point]]
name = "r"
mass = 3
coordinates = ["u", "w"]

[constraints]
rod = "x^2 + y^2 - l^2"
link = "(u - x)^2 + (w - y)^2 - l^2"

[contacts]
floor = "w + 2"
)";

TEST_F(Cli, StrategyAndSuffix) {
  write_bytes(dir_ / "m.toml", kGoodModel);
  write_bytes(dir_ / "two_rods.toml", kTwoRodModel);
  ASSERT_EQ(impactgen("generate m.toml two_rods.toml -o auto").exit_code, 0);
  const std::string one_row = read_bytes(dir_ / "auto" / "m.hpp");
  const std::string two_rows = read_bytes(dir_ / "auto" / "two_rods.hpp");
  EXPECT_NE(one_row.find("// Strategy: cofactor (auto: at most one bilateral row)"),
            std::string::npos);
  EXPECT_NE(two_rows.find("// Strategy: qr (auto: the cheaper of qr and householder)"),
            std::string::npos);
  EXPECT_NE(two_rows.find("constexpr const char* kStrategy = \"qr\";"), std::string::npos);

  const RunResult qr = impactgen("generate two_rods.toml -o out --strategy qr --suffix _qr");
  ASSERT_EQ(qr.exit_code, 0) << qr.err;
  EXPECT_EQ(listing(dir_ / "out"), std::set<std::string>{"two_rods_qr.hpp"});
  const std::string suffixed = read_bytes(dir_ / "out" / "two_rods_qr.hpp");
  EXPECT_NE(suffixed.find("namespace two_rods_qr {"), std::string::npos);
  EXPECT_NE(suffixed.find("// Regenerate: impactgen generate two_rods.toml -o <dir> --strategy qr "
                          "--suffix _qr"),
            std::string::npos);
  EXPECT_NE(suffixed.find("// Strategy: qr (requested)"), std::string::npos);

  ASSERT_EQ(impactgen("generate two_rods.toml -o cof --strategy=cofactor").exit_code, 0);
  const std::string cofactor = read_bytes(dir_ / "cof" / "two_rods.hpp");
  EXPECT_NE(cofactor.find("constexpr const char* kStrategy = \"cofactor\";"), std::string::npos);
  EXPECT_NE(cofactor.find("cofactor form"), std::string::npos);
  EXPECT_NE(cofactor, two_rows);
  ASSERT_EQ(impactgen("generate two_rods.toml -o hh --strategy householder").exit_code, 0);
  const std::string householder = read_bytes(dir_ / "hh" / "two_rods.hpp");
  EXPECT_NE(householder.find("// Strategy: householder (requested)"), std::string::npos);
  EXPECT_NE(householder.find("using std::copysign;"), std::string::npos);

  const RunResult bad = impactgen("generate m.toml -o bad --strategy lu");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--strategy must be auto, cofactor, qr or householder (got 'lu')"),
            std::string::npos)
      << bad.err;
  EXPECT_EQ(impactgen("generate m.toml -o bad --suffix 'a-b'").exit_code, 2);
  EXPECT_EQ(impactgen("generate m.toml -o bad --strategy").exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

TEST_F(Cli, GeneratingAgainIsByteIdenticalAndKeepsTheFile) {
  write_bytes(dir_ / "m.toml", kGoodModel);
  ASSERT_EQ(impactgen("generate m.toml -o out").exit_code, 0);
  const std::string first = read_bytes(dir_ / "out" / "m.hpp");
  const auto first_time = fs::last_write_time(dir_ / "out" / "m.hpp");
  const RunResult again = impactgen("generate m.toml -o out");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_bytes(dir_ / "out" / "m.hpp"), first);
  EXPECT_EQ(fs::last_write_time(dir_ / "out" / "m.hpp"), first_time);  // not rewritten
  EXPECT_EQ(listing(dir_ / "out"), std::set<std::string>{"m.hpp"});
}

TEST_F(Cli, ExampleModelsAreByteIdenticalAcrossProcesses) {
  // Run 1: absolute model paths in file order, from one working directory. Run 2: the models
  // copied elsewhere and given by relative paths in reverse order (so GiNaC creates its symbols
  // in another order), from a deeper working directory, with a different environment (another
  // stack layout) and, when the system allows it, with address-space randomisation off.
  const std::vector<fs::path> models = example_models();
  ASSERT_GE(models.size(), 7u);
  std::string forward;
  for (const fs::path& m : models) forward += quoted(m.string()) + " ";
  fs::create_directories(dir_ / "w1");
  const RunResult first = impactgen("generate " + forward + "-o " + quoted((dir_ / "a").string()),
                                    dir_ / "w1", "IMPACTGEN_TEST_RUN=1");
  ASSERT_EQ(first.exit_code, 0) << first.err;

  const fs::path w2 = dir_ / "w2" / "deeper" / "still";
  fs::create_directories(w2 / "models");
  std::string backward;
  for (auto it = models.rbegin(); it != models.rend(); ++it) {
    fs::copy_file(*it, w2 / "models" / it->filename());
    backward += quoted("models/" + it->filename().string()) + " ";
  }
  const std::string no_aslr = std::system("setarch \"$(uname -m)\" -R true >/dev/null 2>&1") == 0
                                  ? "setarch \"$(uname -m)\" -R "
                                  : "";
  const RunResult second =
      impactgen("generate " + backward + "-o ../../../b", w2,
                "IMPACTGEN_TEST_RUN=2 IMPACTGEN_PADDING=" + std::string(4000, 'p'), no_aslr);
  ASSERT_EQ(second.exit_code, 0) << second.err;

  std::set<std::string> expected;
  for (const fs::path& m : models) expected.insert(m.stem().string() + ".hpp");
  EXPECT_EQ(listing(dir_ / "a"), expected);
  EXPECT_EQ(listing(dir_ / "b"), expected);
  for (const std::string& header : expected) {
    const std::string a = read_bytes(dir_ / "a" / header), b = read_bytes(dir_ / "b" / header);
    EXPECT_FALSE(a.empty()) << header;
    EXPECT_TRUE(a == b) << header << " differs between the two runs";
    // nothing machine-dependent: the model's directory does not appear in the header
    EXPECT_EQ(a.find(IMPACTGEN_SOURCE_DIR), std::string::npos) << header;
    EXPECT_EQ(b.find(w2.string()), std::string::npos) << header;
  }
}

TEST_F(Cli, FailedRunLeavesThePreviousHeaderIntact) {
  write_bytes(dir_ / "m.toml", kGoodModel);
  ASSERT_EQ(impactgen("generate m.toml -o out").exit_code, 0);
  const std::string before = read_bytes(dir_ / "out" / "m.hpp");
  const auto before_time = fs::last_write_time(dir_ / "out" / "m.hpp");

  write_bytes(dir_ / "m.toml", kBadModel);
  const RunResult run = impactgen("generate m.toml -o out");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(run.err, "m.toml:9:14: error: unknown symbol 'z'\n");
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(read_bytes(dir_ / "out" / "m.hpp"), before);
  EXPECT_EQ(fs::last_write_time(dir_ / "out" / "m.hpp"), before_time);
  EXPECT_EQ(listing(dir_ / "out"), std::set<std::string>{"m.hpp"});  // no temporary file left
}

TEST_F(Cli, FailedRunCreatesNothing) {
  write_bytes(dir_ / "m.toml", kBadModel);
  const RunResult run = impactgen("generate m.toml -o out");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "m.toml:9:14: error: unknown symbol 'z'\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));

  const RunResult missing = impactgen("generate absent.toml -o out");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.err, "absent.toml: error: cannot open the model file\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(Cli, TomlSyntaxErrorOnTheCommandLine) {
  write_bytes(dir_ / "m.toml", "name = \"m\"\n[[point]]\nname = \"p\"\nmass = m1\n");
  const RunResult run = impactgen("generate m.toml -o out");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "m.toml:4:8: error: TOML syntax: invalid value (text must be quoted, e.g. mass = "
            "\"m1\")\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(Cli, OneBadModelAmongSeveralWritesNone) {
  write_bytes(dir_ / "a.toml", kGoodModel);
  write_bytes(dir_ / "b.toml", kBadModel);
  write_bytes(dir_ / "c.toml", kGoodModel);
  ASSERT_EQ(impactgen("generate a.toml -o out").exit_code, 0);
  const std::string a_before = read_bytes(dir_ / "out" / "a.hpp");

  const RunResult run = impactgen("generate a.toml b.toml c.toml -o out");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "b.toml:9:14: error: unknown symbol 'z'\n");
  EXPECT_EQ(listing(dir_ / "out"), std::set<std::string>{"a.hpp"});  // c.hpp not written
  EXPECT_EQ(read_bytes(dir_ / "out" / "a.hpp"), a_before);

  // every bad model is reported, not only the first
  write_bytes(dir_ / "c.toml", std::string(kBadModel) + "wall = \"w\"\n");
  const RunResult both = impactgen("generate a.toml b.toml c.toml -o fresh");
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_EQ(both.err,
            "b.toml:9:14: error: unknown symbol 'z'\n"
            "c.toml:9:14: error: unknown symbol 'z'\n"
            "c.toml:10:9: error: unknown symbol 'w'\n");
  EXPECT_FALSE(fs::exists(dir_ / "fresh"));
}

// ---- eval -------------------------------------------------------------------------------------

class CliEval : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    write_bytes(dir_ / "m.toml", kGoodModel);
  }

  // runs eval on contact `floor` with the state file text `state`
  RunResult eval(const std::string& state, const std::string& contact = "floor") {
    write_bytes(dir_ / "state.json", state);
    return impactgen("eval m.toml --contact " + contact + " --state state.json --digits 30");
  }
};

TEST_F(CliEval, GoodState) {
  const RunResult run =
      eval(R"({"positions": {"x": 0, "y": 0}, "velocities": {"x": "1/2", "y": -2}})");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json out = nlohmann::json::parse(run.out);
  EXPECT_EQ(out["status"], "ok");
  EXPECT_TRUE(out["velocities_after"].contains("x"));
  EXPECT_EQ(std::stod(out["velocities_after"]["y"].get<std::string>()), 2.0);
  EXPECT_EQ(std::stod(out["velocities_after"]["x"].get<std::string>()), 0.5);
  EXPECT_EQ(out["generic"]["velocities_after"]["y"].get<double>(), 2.0);
}

TEST_F(CliEval, UnknownCoordinate) {
  const RunResult run = eval(R"({"positions": {"x": 0, "z": 0}, "velocities": {"x": 1, "y": -2}})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "state.json:1:24: error: \"positions\" has unknown name \"z\"\n");
  EXPECT_EQ(run.out, "");
}

TEST_F(CliEval, MalformedNumber) {
  const RunResult run =
      eval(R"({"positions": {"x": "1.2.3", "y": 0}, "velocities": {"x": 1, "y": -2}})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(
      run.err,
      "state.json:1:21: error: \"positions\".\"x\" must be a finite number or a string holding "
      "a decimal or a fraction\n");
}

TEST_F(CliEval, MissingVelocity) {
  const RunResult run = eval(R"({"positions": {"x": 0, "y": 0}, "velocities": {"x": 1}})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "state.json:1:47: error: \"velocities\" is missing \"y\"\n");
}

TEST_F(CliEval, MissingSection) {
  const RunResult run = eval(R"({"positions": {"x": 0, "y": 0}})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "state.json:1:1: error: missing \"velocities\"\n");
}

TEST_F(CliEval, UnknownParameter) {
  const RunResult run = eval(
      R"({"positions": {"x": 0, "y": 0}, "velocities": {"x": 1, "y": -2}, "parameters": {"k": 1}})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "state.json:1:81: error: \"parameters\" has unknown name \"k\"\n");
}

TEST_F(CliEval, InvalidJson) {
  const RunResult run = eval(R"({"positions": {"x": 0, "y": 0}, "velocities": {"x": 1, "y": -2})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind("state.json:1:64: error: invalid JSON: ", 0), 0u) << run.err;
}

TEST_F(CliEval, MissingStateFile) {
  const RunResult run = impactgen("eval m.toml --contact floor --state absent.json");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "absent.json: error: cannot open the state file\n");
}

TEST_F(CliEval, UnknownContact) {
  const RunResult run =
      eval(R"({"positions": {"x": 0, "y": 0}, "velocities": {"x": 1, "y": -2}})", "wall");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind("m.toml: error: no contact named 'wall'", 0), 0u) << run.err;
}

TEST_F(CliEval, BadModel) {
  write_bytes(dir_ / "m.toml", kBadModel);
  const RunResult run = eval(R"({"positions": {"x": 0, "y": 0}, "velocities": {"x": 1, "y": -2}})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "m.toml:9:14: error: unknown symbol 'z'\n");
  EXPECT_EQ(run.out, "");
}

}  // namespace
