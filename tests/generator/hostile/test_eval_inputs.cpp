// @file test_eval_inputs.cpp: `impactgen eval` on hostile state files and options: numbers
// that aborted, overflowed the stack or hung (subnormals, huge exponents, 50,000 digits), a
// wrapped --digits, repeated contacts, duplicate keys, deep nesting, parameters outside their
// domain. Each ends within seconds with its message and exit status.
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "hostile_support.hpp"
#include "impactgen/reference/reference_impact.hpp"
#include "impactgen/reference/state_file.hpp"
#include "impactgen/support/input_limits.hpp"

namespace impactgen_test {
namespace {

namespace limits = impactgen::limits;

// A model with a mass and a restitution given by parameters, and 13 contacts c01..c13.
std::string eval_model() {
  std::string text =
      "name = \"m\"\n[parameters]\nmp = 1\ne = 1\n[[point]]\nname = \"p\"\nmass = \"mp\"\n"
      "coordinates = [\"x\", \"y\"]\n[contacts]\nc01 = { phi = \"y\", restitution = \"e\" }\n";
  for (int i = 2; i <= 13; ++i) {
    const std::string n = (i < 10 ? "0" : "") + std::to_string(i);
    text += "c" + n + " = \"y + " + std::to_string(i) + "\"\n";
  }
  return text;
}

// A test that runs eval on the model above with a state file s.json.
class EvalInputs : public TempDirTest {
 protected:
  // writes the model and the state, runs `impactgen eval m.toml <options> --state s.json`
  RunResult eval(const std::string& state, const std::string& options = "--contact c01",
                 const std::string& model = eval_model()) {
    write_bytes(dir_ / "m.toml", model);
    write_bytes(dir_ / "s.json", state);
    return run_impactgen("eval m.toml " + options + " --state s.json", dir_, dir_);
  }
  // a state with the velocity x given as `vx` (JSON text)
  static std::string state_with_vx(const std::string& vx) {
    return R"({"positions": {"x": 0, "y": 0}, "velocities": {"x": )" + vx + R"(, "y": -1}})";
  }
};

// the error message of a velocity x out of range for `why`
std::string out_of_range(const std::string& why) {
  return "s.json:1:53: error: \"velocities\".\"x\" is out of range: " + why + "\n";  // at the value
}

// the reader's reason for an exponent beyond the limit
std::string exponent_reason() {
  return "its exponent is beyond the limit of +-" + std::to_string(limits::kMaxLiteralExponent) +
         " (kMaxLiteralExponent, see Limits in docs/model-format.md); write the value in other "
         "units";
}

TEST_F(EvalInputs, SubnormalJsonNumberIsExact) {
  // aborted: an uncaught cln::floating_point_underflow_exception
  const RunResult run = eval(state_with_vx("5e-324"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const double smallest = std::numeric_limits<double>::denorm_min();
  const std::string exact = impactgen::decimal_string(impactgen::exact_value_of(smallest), 50);
  // x is not struck: its velocity after is the velocity before, exactly
  EXPECT_NE(run.out.find("\"x\": \"" + exact + "\""), std::string::npos) << run.out;
  EXPECT_EQ(impactgen::exact_value_of(smallest) * GiNaC::pow(GiNaC::numeric(2), 1074), 1);
}

TEST_F(EvalInputs, ExponentsBeyondTheLimitAreRefused) {
  // aborted (std::out_of_range from stol), hung, or hung at 1.3 GB
  for (const char* text : {"1e99999999999999999999", "1e999999", "1e99999999999"}) {
    SCOPED_TRACE(text);
    const RunResult run = eval(state_with_vx(std::string("\"") + text + "\""));
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_EQ(run.err, out_of_range(exponent_reason()));
  }
}

TEST_F(EvalInputs, FiftyThousandDigitsAreRefused) {
  // overflowed the stack in std::regex
  const RunResult run = eval(state_with_vx("\"" + std::string(50000, '1') + "\""));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, out_of_range("it has 50000 digits, more than the limit of " +
                                  std::to_string(limits::kMaxLiteralDigits) +
                                  " (kMaxLiteralDigits, see Limits in docs/model-format.md); "
                                  "round it"));
}

TEST_F(EvalInputs, DigitsBeyondIntAreRefused) {
  // 4294967346 wrapped to 50 as an int
  const RunResult run = eval(state_with_vx("0"), "--contact c01 --digits 4294967346");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "impactgen: --digits must be an integer in 10..1000\n");
  EXPECT_EQ(run.out, "");
}

TEST_F(EvalInputs, RepeatedContactIsRefused) {
  // 30 repetitions never finished: the time doubled per contact
  std::string options;
  for (int i = 0; i < 30; ++i) options += " --contact c01";
  const RunResult run = eval(state_with_vx("0"), options);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "m.toml: error: contact 'c01' is given twice: name each struck contact once\n");
}

TEST_F(EvalInputs, MoreContactsThanTheLimitAreRefused) {
  std::string options;
  for (int i = 1; i <= 13; ++i)
    options += std::string(" --contact c") + (i < 10 ? "0" : "") + std::to_string(i);
  ASSERT_GT(13u, limits::kMaxSimultaneousContacts);
  const RunResult run = eval(state_with_vx("0"), options);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "m.toml: error: 13 contacts struck at once, more than the limit of " +
                         std::to_string(limits::kMaxSimultaneousContacts) +
                         " (kMaxSimultaneousContacts, see Limits in docs/model-format.md)\n");
}

TEST_F(EvalInputs, DuplicateKeysAreRefusedAtAnyDepth) {
  const RunResult nested =
      eval(R"({"positions": {"x": 0, "y": 0, "x": 1}, "velocities": {"x": 0, "y": -1}})");
  EXPECT_EQ(nested.exit_code, 1);
  EXPECT_EQ(nested.err,
            "s.json:1:32: error: duplicate key \"x\" in \"positions\" (each key may appear "
            "once)\n");  // at the second "x"
  const RunResult top =
      eval(R"({"positions": {"x": 0, "y": 0}, "velocities": {"x": 0, "y": -1}, "positions": {}})");
  EXPECT_EQ(top.exit_code, 1);
  EXPECT_EQ(top.err,
            "s.json:1:66: error: duplicate key \"positions\" in the top level (each key may "
            "appear once)\n");
}

// a state file's errors carry LINE:COL, and a key's control characters are escaped, so that a
// key cannot forge a line (issue 20, finding 16)
TEST_F(EvalInputs, StateErrorsArePlacedAndEscaped) {
  const RunResult run = eval(
      "{\"positions\": {\"x\": 0, \"y\": 0},\n  \"velocities\": {\"x\": 0, \"y\": -1},\n"
      "  \"p\\u001b[31m\\nm.toml:1:1: error: forged\": {}}");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "s.json:3:3: error: unknown key \"p\\x1b[31m\\x0am.toml:1:1: error: forged\" "
            "(expected positions, velocities, parameters, t)\n");
  const RunResult value = eval(
      "{\"positions\": {\"x\": 0, \"y\": 0},\n \"velocities\": {\"x\": "
      "true, \"y\": -1}}");
  EXPECT_EQ(value.err,
            "s.json:2:22: error: \"velocities\".\"x\" must be a finite number or a string "
            "holding a decimal or a fraction\n");
}

TEST_F(EvalInputs, DeepNestingIsRefused) {
  const RunResult run =
      eval(R"({"positions": )" + std::string(100000, '[') + std::string(100000, ']') + "}");
  EXPECT_EQ(run.exit_code, 1);
  // at the first container too deep: the 32nd '[' (the object is the first level)
  EXPECT_EQ(run.err, "s.json:1:" + std::to_string(15 + limits::kMaxNestingDepth - 1) +
                         ": error: arrays and objects are nested more than " +
                         std::to_string(limits::kMaxNestingDepth) +
                         " levels deep (kMaxNestingDepth, see Limits in docs/model-format.md); "
                         "a state needs 2\n");
}

TEST_F(EvalInputs, StateFileBeyondTheSizeLimitIsRefusedUnread) {
  const std::string state = state_with_vx("0") + std::string(limits::kMaxStateFileBytes, ' ');
  const RunResult run = eval(state);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "s.json:1:1: error: the state file has " + std::to_string(state.size()) +
                         " bytes, more than the limit of " +
                         std::to_string(limits::kMaxStateFileBytes) +
                         " (kMaxStateFileBytes, see Limits in docs/model-format.md)\n");
}

TEST_F(EvalInputs, HugeStateValuesArePrintedInSeconds) {
  // values of 10^99000 (100 x^99 at x = 10^1000): printing searched their decimal exponent
  // with exact powers of 10 one at a time (more than 60 s)
  const std::string model = kPointModel + "[contacts]\nc01 = \"y + x^100\"\n";
  const RunResult run =
      eval(R"({"positions": {"x": "1e1000", "y": 0}, "velocities": {"x": "-1e1000", "y": 0}})",
           "--contact c01 --no-state-check", model);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto out = nlohmann::json::parse(run.out);
  ASSERT_EQ(out["status"], "ok");
  // elastic and exact: the normal velocity is reversed exactly (the same 50 digits, the other
  // sign); beyond the literal limits, so compared as text
  ASSERT_EQ(out["exact"], true);
  const std::string before = out["normal_velocity_before"], after = out["normal_velocity_after"];
  ASSERT_FALSE(before.empty());
  EXPECT_EQ(before[0] == '-' ? before.substr(1) : "-" + before, after);
  // gamma0 = 100 x^99 v_x = -10^(2 + 99 * 1000 + 1000)
  EXPECT_EQ(before, "-1." + std::string(49, '0') + "e" + std::to_string(2 + 99 * 1000 + 1000));
}

TEST_F(EvalInputs, ExponentialTowerAtAStateIsRefusedInSeconds) {
  // exp(exp(exp(20))): CLN would build integers of 10^8 bits; valid at the checker's samples
  const std::string model = kPointModel + "[contacts]\nc01 = \"y + exp(exp(exp(x)))/10^1000\"\n";
  const RunResult run = eval(R"({"positions": {"x": 20, "y": 0}, "velocities": {"x": 0, "y": -1}})",
                             "--contact c01 --no-state-check", model);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "s.json: error: the model cannot be evaluated at this state: it is undefined there, "
            "or an argument of exp, sinh, cosh, sin, cos or tan (or the logarithm of a power) "
            "exceeds " +
                std::to_string(limits::kMaxEvaluationArgument) +
                " (kMaxEvaluationArgument, see Limits in docs/model-format.md)\n");
}

TEST_F(EvalInputs, EndlessStateFileIsRefusedUnread) {
  write_bytes(dir_ / "m.toml", eval_model());
  const RunResult run = run_impactgen("eval m.toml --contact c01 --state /dev/zero", dir_, dir_);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err,
            "/dev/zero: error: the state file is not a regular file (a FIFO, a device "
            "or a directory is refused unread: it could block or never end); give a "
            "file\n");
}

TEST_F(EvalInputs, ParametersOutsideTheirDomainAreRefused) {
  const std::string base = R"({"positions": {"x": 0, "y": 0}, "velocities": {"x": 0, "y": -1}, )";
  for (const char* mass : {"0", "-1", "\"-1/3\""}) {
    SCOPED_TRACE(mass);
    const RunResult run = eval(base + R"("parameters": {"mp": )" + mass + "}}");
    EXPECT_EQ(run.exit_code, 1);
    const std::string shown = std::string(mass) == "\"-1/3\"" ? "-1/3" : mass;
    EXPECT_EQ(run.err, "s.json:1:80: error: the \"parameters\" give point 'p' the mass " + shown +
                           ": masses must be positive (see the [parameters] of the model)\n");
  }
  const RunResult restitution = eval(base + R"("parameters": {"e": 2}})");
  EXPECT_EQ(restitution.exit_code, 1);
  EXPECT_EQ(restitution.err,
            "s.json:1:80: error: the \"parameters\" give contact 'c01' the restitution 2: a "
            "restitution must lie in [0, 1]\n");
  const RunResult fine = eval(base + R"("parameters": {"mp": "1/3", "e": 0}})");
  EXPECT_EQ(fine.exit_code, 0) << fine.err;
}

}  // namespace
}  // namespace impactgen_test
