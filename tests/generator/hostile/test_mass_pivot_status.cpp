// @file test_mass_pivot_status.cpp: a generated impact routine is `degenerate` where M is not
// positive definite at the state, as eval is (issue 20, finding 3). A position y^(3/2) gives
// M_yy = 9/4 y, negative at y < 0, where the diagonal M was never checked (ok, mu > 0); a full
// M from (x + y)^(3/2), (x - y)^(3/2) is negative definite at x < 0, and its Hadamard ratio
// D_1 / M_11, the only test of a full M, is positive there; a v1 mass given as a negative
// parameter at run time was not checked either.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "hostile_support.hpp"

namespace impactgen_test {
namespace {

// A test that generates the models below, runs eval on them and a program that calls their
// impact routines.
class MassPivotStatus : public TempDirTest {
 protected:
  // writes `text` as NAME.toml
  void write_model(const std::string& name, const std::string& text) {
    write_bytes(dir_ / (name + ".toml"), text);
  }
  // eval's status of contact `floor` of NAME.toml at `state` (JSON)
  std::string eval_status(const std::string& name, const std::string& state) {
    write_bytes(dir_ / "s.json", state);
    const RunResult run = run_impactgen(
        "eval " + name + ".toml --contact floor --state s.json --no-state-check", dir_, dir_);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    const std::size_t at = run.out.find("\"status\": \"");
    if (at == std::string::npos) return "none";
    const std::size_t from = at + 11;
    return run.out.substr(from, run.out.find('"', from) - from);
  }
  // compiles `main_body` against the generated headers and returns what it prints
  std::string run_program(const std::string& main_body) {
    write_bytes(dir_ / "use.cpp",
                "#include <cstdio>\n#include \"diagonal.hpp\"\n#include \"full.hpp\"\n"
                "#include \"point.hpp\"\nint main() {\n" +
                    main_body + "}\n");
    const std::string compile =
        std::string(IMPACTGEN_CXX_COMPILER) + " -std=c++17 -Wall -Wextra -Werror -I" +
        quoted(IMPACTGEN_RUNTIME_INCLUDE) + " -I" + quoted((dir_ / "out").string()) + " " +
        quoted((dir_ / "use.cpp").string()) + " -o " + quoted((dir_ / "use").string());
    EXPECT_EQ(std::system(compile.c_str()), 0) << compile;
    const std::string run = "cd " + quoted(dir_.string()) + " && ./use > printed.txt";
    EXPECT_EQ(std::system(run.c_str()), 0);
    return read_bytes(dir_ / "printed.txt");
  }
};

TEST_F(MassPivotStatus, NotPositiveDefiniteIsDegenerateAsInEval) {
  const std::string v2 = "coordinates = [\"x\", \"y\"]\n[[point]]\nname = \"p\"\nmass = 1\n";
  write_model("diagonal", "name = \"diagonal\"\n" + v2 +
                              "position = [\"x\", \"y^(3/2)\"]\n[contacts]\nfloor = \"x + y\"\n");
  write_model("full", "name = \"full\"\n" + v2 +
                          "position = [\"(x + y)^(3/2)\", \"(x - y)^(3/2)\"]\n"
                          "[contacts]\nfloor = \"x + 2*y\"\n");
  write_model("point",
              "name = \"point\"\n[parameters]\nm = 1\n[[point]]\nname = \"p\"\n"
              "mass = \"m\"\ncoordinates = [\"x\", \"y\"]\n[contacts]\nfloor = \"y\"\n");
  const RunResult run =
      run_impactgen("generate diagonal.toml full.toml point.toml -o out", dir_, dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // M_yy = 9/4 y < 0 at y = -1; M = 9/4 [2x 2y; 2y 2x] negative definite at (-1, 1/10)
  EXPECT_EQ(eval_status("diagonal", R"({"positions": {"x": 0, "y": -1},)"
                                    R"( "velocities": {"x": -1, "y": 0}})"),
            "degenerate");
  EXPECT_EQ(eval_status("full", R"({"positions": {"x": -1, "y": 0.1},)"
                                R"( "velocities": {"x": -1, "y": 0}})"),
            "degenerate");
  // the status of each routine, then the same models where M is positive definite (ok); the
  // v1 model with the mass -1 given at run time
  const std::string printed = run_program(
      "  const double v0[2] = {-1, 0}, vy[2] = {0, -1};\n"
      "  const double qd[2] = {0, -1}, qf[2] = {-1, 0.1}, qd_ok[2] = {0, 1}, qf_ok[2] = {1, 0.1};\n"
      "  diagonal::ImpactResult<double> rd{};\n  full::ImpactResult<double> rf{};\n"
      "  point::ImpactResult<double> rp{};\n"
      "  const diagonal::Parameters<double> pd{};\n  const full::Parameters<double> pf{};\n"
      "  point::Parameters<double> negative{}, ok{};\n  negative.m = -1;\n"
      "  std::printf(\"%d %d %d %d %d %d\\n\",\n"
      "              static_cast<int>(diagonal::impact_floor(qd, v0, pd, &rd)),\n"
      "              static_cast<int>(full::impact_floor(qf, v0, pf, &rf)),\n"
      "              static_cast<int>(point::impact_floor(qd, vy, negative, &rp)),\n"
      "              static_cast<int>(diagonal::impact_floor(qd_ok, v0, pd, &rd)),\n"
      "              static_cast<int>(full::impact_floor(qf_ok, v0, pf, &rf)),\n"
      "              static_cast<int>(point::impact_floor(qd, vy, ok, &rp)));\n");
  // degenerate (2) three times, then ok (0) three times
  EXPECT_EQ(printed, "2 2 2 0 0 0\n");
}

}  // namespace
}  // namespace impactgen_test
