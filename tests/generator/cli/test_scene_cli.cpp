// @file test_scene_cli.cpp: `generate --contact/--impact/--freeze` from the command line: what
// the header keeps, the banner, and the errors naming the option.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using impactgen_test::read_bytes;
using impactgen_test::RunResult;

// Runs impactgen on the repository's models in a temporary directory.
class SceneCli : public impactgen_test::TempDirTest {
 protected:
  // `impactgen <args>` with the models folder as the working directory
  RunResult impactgen(const std::string& args) {
    return impactgen_test::run_impactgen(args, fs::path(IMPACTGEN_SOURCE_DIR) / "models", dir_);
  }
  // the header generated from `model` with `options` (empty when the run failed)
  std::string header(const std::string& model, const std::string& options) {
    const RunResult run =
        impactgen("generate " + model + ".toml -o " +
                  impactgen_test::quoted((dir_ / "out").string()) + " " + options);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return read_bytes(dir_ / "out" / (model + ".hpp"));
  }
};

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(SceneCli, ContactSelectionKeepsOnlyThatContact) {
  const std::string full = header("rod_two_supports", "");
  EXPECT_TRUE(has(full, "impact_right(") && has(full, "impact_flat("));
  const std::string left = header("rod_two_supports", "--contact left");
  EXPECT_TRUE(has(left, "inline ::impactgen::ImpactStatus impact_left("));
  EXPECT_FALSE(has(left, "impact_right("));
  EXPECT_FALSE(has(left, "impact_flat("));  // sets only with --impact
  EXPECT_TRUE(has(left, "constexpr std::size_t kNumContacts = 1;"));
  EXPECT_TRUE(has(left, "static constexpr std::size_t kNumImpactSets = 0;"));
  EXPECT_TRUE(has(
      left, "// Regenerate: impactgen generate rod_two_supports.toml -o <dir> --contact left\n"));
}

TEST_F(SceneCli, ImpactSelectionKeepsTheSetAndItsContacts) {
  const std::string set = header("ball_corner", "--impact corner");
  EXPECT_TRUE(has(set, "inline ::impactgen::ImpactStatus impact_corner("));
  EXPECT_TRUE(has(set, "struct ImpactSet_corner {"));
  EXPECT_TRUE(has(set, "constexpr std::size_t kNumContacts = 2;"));
}

TEST_F(SceneCli, FreezingFoldsTheParameter) {
  const std::string frozen =
      header("double_pendulum_wall", "--freeze m1 --freeze l2=5/2 --freeze=m2=3");
  EXPECT_TRUE(has(frozen, "constexpr std::size_t kNumParameters = 2;"));  // l1 and d remain
  EXPECT_FALSE(has(frozen, "params.m1"));
  EXPECT_FALSE(has(frozen, "params.l2"));
  EXPECT_TRUE(has(frozen, "params.l1"));
  EXPECT_TRUE(has(frozen, "  Scalar d = "));
  EXPECT_TRUE(has(frozen,
                  "// Frozen parameters (exact constants in the code, not in "
                  "Parameters): m1 = 1, m2 = 3, l2 = 5/2\n"));
  // deterministic, like every header
  EXPECT_EQ(frozen, header("double_pendulum_wall", "--freeze m1 --freeze l2=5/2 --freeze=m2=3"));
}

TEST_F(SceneCli, FrozenValuesAreChecked) {
  // a mass frozen at 0 is refused by the checker, as a default of 0 would be
  const RunResult zero_mass = impactgen("generate double_pendulum_wall.toml -o " +
                                        (dir_ / "out").string() + " --freeze m1=0");
  EXPECT_EQ(zero_mass.exit_code, 1);
  EXPECT_TRUE(has(zero_mass.err, "error:")) << zero_mass.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// A point under the contact k^5 y >= 0 and of mass m: the frozen values are checked as the
// file's own constants are (issue 20, finding 11).
constexpr const char* kPowerModel = R"(name = "power"

[parameters]
k = 2
m = 1

[[point]]
name = "p"
mass = "m"
coordinates = ["x", "y"]

[contacts]
c = "k^5*y"
)";

TEST_F(SceneCli, FrozenValuesAreHeldToTheLimitsOfTheFile) {
  impactgen_test::write_bytes(dir_ / "power.toml", kPowerModel);
  const std::string generate = "generate " +
                               impactgen_test::quoted((dir_ / "power.toml").string()) + " -o " +
                               impactgen_test::quoted((dir_ / "out").string());
  // 1e1000^5 in the file is refused; k^5 at k = 1e1000 wrote Scalar(1e5000L), beyond long double
  const RunResult huge = impactgen(generate + " --freeze k=1e1000");
  EXPECT_EQ(huge.exit_code, 1);
  const std::string file = (dir_ / "power.toml").string();
  EXPECT_EQ(
      huge.err,
      file +
          ": error: --freeze k=1e1000: a constant of contact 'c' at the frozen value "
          "is too large to compute exactly (a numerator or denominator of more than 4096 bits, "
          "about 1233 decimal digits: kMaxExactNumberBits, see Limits in docs/model-format.md); "
          "write the model in other units\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  // a mass of 1e400 overflows double: refused by the mass rule (a positive normal double with
  // margin, docs/model-format.md), as the same value in the file is, naming the --freeze
  const RunResult heavy = impactgen(generate + " --freeze m=1e400");
  EXPECT_EQ(heavy.exit_code, 1);
  EXPECT_NE(heavy.err.find("power.toml:9:9: error: mass of point 'p' must be a positive normal "
                           "double with margin at the frozen value of 'm' (--freeze m=1e400); "),
            std::string::npos)
      << heavy.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  const RunResult light = impactgen(generate + " --freeze k=1e-100");
  EXPECT_EQ(light.exit_code, 0) << light.err;
  EXPECT_NE(light.err.find("warning: --freeze k=1e-100: contact 'c' has a constant outside"),
            std::string::npos)
      << light.err;  // k^5 = 1e-500
  EXPECT_EQ(impactgen(generate + " --freeze k=10").err, "");
}

TEST_F(SceneCli, ErrorsNameTheOption) {
  const std::string out = " -o " + (dir_ / "out").string();
  RunResult run = impactgen("generate double_pendulum_wall.toml" + out + " --contact floor");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "double_pendulum_wall.toml: error: --contact floor: the model has no contact "
            "'floor' (contacts: wall)\n");
  run = impactgen("generate double_pendulum_wall.toml" + out + " --impact both");
  EXPECT_EQ(run.err,
            "double_pendulum_wall.toml: error: --impact both: the model has no impact "
            "set 'both' (impact sets: none)\n");
  run = impactgen("generate double_pendulum_wall.toml" + out + " --freeze mass");
  EXPECT_EQ(run.err,
            "double_pendulum_wall.toml: error: --freeze mass: the model has no "
            "parameter 'mass' (parameters: m1, m2, l1, l2, d)\n");
  run = impactgen("generate double_pendulum_wall.toml" + out + " --freeze m1=heavy");
  EXPECT_EQ(run.err,
            "double_pendulum_wall.toml: error: --freeze m1=heavy: the value must be an "
            "exact number (e.g. 2, 0.1, 3/5)\n");
  run = impactgen("generate double_pendulum_wall.toml" + out + " --freeze m1 --freeze m1=2");
  EXPECT_EQ(run.err,
            "double_pendulum_wall.toml: error: --freeze m1: the parameter is frozen twice\n");
  run = impactgen("generate double_pendulum_wall.toml" + out + " --freeze =2");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// an error caused by a value of --freeze says so, and a pole names its expression and the
// value (issue 20, finding 15): not GiNaC's "power::eval(): division by zero"
TEST_F(SceneCli, FrozenValueErrorsSayFrozen) {
  const std::string out = " -o " + (dir_ / "out").string();
  RunResult run = impactgen("generate double_pendulum_wall.toml" + out + " --freeze m1=0");
  EXPECT_EQ(run.err,
            "double_pendulum_wall.toml:13:9: error: mass of point 'upper' must be positive; with "
            "the frozen value of 'm1' (--freeze m1=0) it is 0\n");
  {
    std::ofstream model(dir_ / "pole.toml");
    model << "name = \"pole\"\n[parameters]\nd = 3\n[[point]]\nname = \"p\"\nmass = 1\n"
             "coordinates = [\"x\", \"y\"]\n[contacts]\nwall = \"y - x/(d - 2)\"\n";
  }
  run = impactgen_test::run_impactgen("generate pole.toml" + out + " --freeze d=2", dir_, dir_);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "pole.toml:9:9: error: contact 'wall' has a pole with the frozen value of 'd' "
            "(--freeze d=2): 1/(-2+d) is a division by zero at d = 2\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
