// @file test_eval_negative_bases.cpp: `impactgen eval` at states where a negative number that
// is not an exact rational is raised to a power (issue 20, finding 2). Bounded evaluation once
// turned the exponent 2 into the float 2.0, and CLN's exp(2 log(b)) of a negative b has a tiny
// imaginary part: eval refused these real states as "not a real number". An integer power of a
// negative real is real; only a genuinely non-real value (a half power of a negative number)
// is refused.
#include <gtest/gtest.h>

#include <string>

#include "hostile_support.hpp"

namespace impactgen_test {
namespace {

// A test that runs eval on a model m.toml at a state s.json.
class EvalNegativeBases : public TempDirTest {
 protected:
  // writes the model and the state, runs `impactgen eval m.toml --contact <contact> --state
  // s.json --no-state-check`
  RunResult eval(const std::string& model, const std::string& contact, const std::string& state) {
    write_bytes(dir_ / "m.toml", model);
    write_bytes(dir_ / "s.json", state);
    return run_impactgen("eval m.toml --contact " + contact + " --state s.json --no-state-check",
                         dir_, dir_);
  }
};

// the example box at pitch 2: cos(pitch) < 0 is squared in M(q)
TEST_F(EvalNegativeBases, BoxCornerAtPitchTwo) {
  const std::string model =
      read_bytes(std::filesystem::path(IMPACTGEN_SOURCE_DIR) / "models" / "box_corner.toml");
  const RunResult run = eval(model, "corner",
                             R"({"positions": {"x": 0, "y": 0, "z": 0.5, "yaw": 0, "pitch": 2,)"
                             R"( "roll": 0}, "velocities": {"x": 0, "y": 0, "z": -1, "yaw": 0,)"
                             R"( "pitch": 0, "roll": 0}})");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("\"status\": \"ok\""), std::string::npos) << run.out;
}

// a v2 position cos(q) at q = 2: M_qq = sin(q)^2, the kinetic energy has cos(q) squared
TEST_F(EvalNegativeBases, PositionCosineAtTwo) {
  const RunResult run = eval(
      "name = \"m\"\ncoordinates = [\"q\", \"y\"]\n[[point]]\nname = \"p\"\nmass = 1\n"
      "position = [\"cos(q)\", \"y\"]\n[contacts]\nfloor = \"y + cos(q)^2\"\n",
      "floor", R"({"positions": {"q": 2, "y": 0}, "velocities": {"q": 1, "y": -1}})");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("\"status\": \"ok\""), std::string::npos) << run.out;
}

// a v1 contact y - cos(x)^2 at x = 2
TEST_F(EvalNegativeBases, ContactCosineSquaredAtTwo) {
  const RunResult run = eval(kPointModel + "[contacts]\nfloor = \"y - cos(x)^2\"\n", "floor",
                             R"({"positions": {"x": 2, "y": 0}, "velocities": {"x": 0, "y": -1}})");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("\"status\": \"ok\""), std::string::npos) << run.out;
}

// cos(x)^(3/2) at x = 2 is not real (the generated code's sqrt is NaN there): still refused
TEST_F(EvalNegativeBases, HalfPowerOfANegativeNumberIsStillRefused) {
  const RunResult run = eval(kPointModel + "[contacts]\nfloor = \"y - cos(x)^(3/2)\"\n", "floor",
                             R"({"positions": {"x": 2, "y": 0}, "velocities": {"x": 0, "y": -1}})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "s.json: error: the model does not evaluate to a real number at this state\n");
}

}  // namespace
}  // namespace impactgen_test
