// @file test_eval_inertia_parameters.cpp: eval checks the inertias at its state's parameters
// as the checker does at the defaults (issue 20, finding 6): a negative planar moment, and
// principal moments that violate the triangle inequality, are refused; a mass
// below the normal range of double is refused as at the defaults.
#include <gtest/gtest.h>

#include <string>

#include "hostile_support.hpp"

namespace impactgen_test {
namespace {

// A planar rod and a spatial box whose inertias and mass are parameters.
const std::string kModel =
    "name = \"m\"\ncoordinates = [\"x\", \"y\", \"th\", \"z\", \"yaw\", \"pitch\", \"roll\"]\n"
    "[parameters]\nI = 1\nIa = 1\nmb = 1\n"
    "[[body]]\nname = \"rod\"\nmass = 1\ninertia = \"I\"\nposition = [\"x\", \"y\"]\n"
    "angle = \"th\"\n"
    "[[body]]\nname = \"box\"\nmass = \"mb\"\ninertia = [\"Ia\", \"1\", \"1\"]\n"
    "position = [\"x\", \"y\", \"z\"]\nrotation = [\"z:yaw\", \"y:pitch\", \"x:roll\"]\n"
    "[contacts]\nfloor = \"y\"\n";

// A test that runs eval on kModel with the given "parameters" (JSON object text).
class EvalInertiaParameters : public TempDirTest {
 protected:
  RunResult eval(const std::string& parameters) {
    write_bytes(dir_ / "m.toml", kModel);
    write_bytes(dir_ / "s.json",
                R"({"positions": {"x": 0, "y": 0, "th": 0, "z": 0, "yaw": 0, "pitch": 0,)"
                R"( "roll": 0}, "velocities": {"x": 0, "y": -1, "th": 0, "z": 0, "yaw": 0,)"
                R"( "pitch": 0, "roll": 0}, "parameters": )" +
                    parameters + "}");
    return run_impactgen("eval m.toml --contact floor --state s.json", dir_, dir_);
  }
};

TEST_F(EvalInertiaParameters, NegativeMomentIsRefused) {
  const RunResult run = eval(R"({"I": -1})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(
      run.err,
      "s.json:1:180: error: the \"parameters\" give body 'rod' an inertia that is not that of a "
      "rigid body: its moment is -1: a moment of inertia must be nonnegative (see the "
      "[parameters] of the model)\n");
}

TEST_F(EvalInertiaParameters, TriangleInequalityIsChecked) {
  const RunResult run = eval(R"({"Ia": 5})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("give body 'box' an inertia that is not that of a rigid body: its "
                         "principal moments violate the triangle inequality I1 + I2 >= I3"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(eval(R"({"Ia": 2})").exit_code, 0);  // 1 + 1 = 2: the limit is a rigid body's
}

TEST_F(EvalInertiaParameters, MassBelowTheNormalRangeIsRefused) {
  const RunResult run = eval(R"({"mb": "1e-320"})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("give body 'box' a mass that is not a positive normal double with "
                         "margin"),
            std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace impactgen_test
