// @file test_state_check.cpp: eval's state check. The residuals of generator/state_check at
// hand-checkable exact states (values, scales, relative sizes, degenerate scales), and the
// command line: a violated constraint, an open or penetrating struck contact, velocities off a
// constraint or a velocity constraint are refused with exit code 1 and a message naming the
// row; admissible states rounded to double are accepted; --no-state-check and
// --state-tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "impactgen/analysis/front_end.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/reference/state_check.hpp"
#include "impactgen/reference/state_file.hpp"
#include "model_files.hpp"

namespace {

using GiNaC::numeric;
using impactgen::ResidualKind;
using impactgen_test::RunResult;
using impactgen_test::write_bytes;
using nlohmann::json;

// an example model of models/
impactgen::Model example_model(const std::string& stem) {
  return impactgen_test::load_example_model(stem);
}

// the residuals of the state `state_text` (STATE.json text) striking the named contacts
impactgen::StateResiduals residuals_of(const impactgen::Model& model, const std::string& state_text,
                                       const std::vector<std::string>& contact_names) {
  std::string error;
  auto state = impactgen::read_state(state_text, model, error);
  if (!state) throw std::runtime_error(error);
  std::vector<std::size_t> contacts;
  for (const std::string& name : contact_names)
    for (std::size_t c = 0; c < model.contacts.size(); ++c)
      if (model.contacts[c].name == name) contacts.push_back(c);
  return impactgen::state_residuals(model, contacts, *state);
}

// checks one row: kind, name, exact value, exact scale and the relative size they give
void expect_row(const impactgen::StateResidual& row, ResidualKind kind, const std::string& name,
                const numeric& value, const numeric& scale) {
  SCOPED_TRACE(name);
  EXPECT_EQ(row.kind, kind);
  EXPECT_EQ(row.name, name);
  EXPECT_EQ(row.value, value) << row.value;
  EXPECT_EQ(row.scale, scale) << row.scale;
  EXPECT_DOUBLE_EQ(row.relative, (GiNaC::abs(value) / scale).to_double());
}

// A pendulum of length 2 l off its circle (q = (6/5, -8/5), |q| = 2, f = 3) swinging across
// its rod (v = (3, 4)); every norm is rational, so every scale is exact.
TEST(StateResiduals, ExactValuesAndScales) {
  const impactgen::Model model = example_model("pendulum_slanted_wall");
  const auto r = residuals_of(
      model, R"({"positions": {"x": "6/5", "y": "-8/5"}, "velocities": {"x": 3, "y": 4}})",
      {"wall"});
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(r.length_scale, 1);  // l = 1 is the largest parameter in the geometry
  EXPECT_TRUE(r.exact);
  // f = x^2 + y^2 - l^2 = 3; |grad f| = 4, max(|q|, L) = 2, |df/dl| |l| = 2: scale 10
  expect_row(r.rows[0], ResidualKind::constraint, "rod", 3, 10);
  // C v = (12/5, -16/5) . (3, 4) = -28/5; |C| |v| = 4 * 5
  expect_row(r.rows[1], ResidualKind::constraint_velocity, "rod", numeric(-28, 5), 20);
  // phi = -12/13 x + 5/13 y + 56/65 = -56/65; |grad| max(|q|, L) = 2 and the parameters'
  // |x nx| + |y ny| + |c| = 72/65 + 40/65 + 56/65
  expect_row(r.rows[2], ResidualKind::contact_gap, "wall", numeric(-56, 65), 2 + numeric(168, 65));
  ASSERT_NE(r.worst(), nullptr);
  EXPECT_EQ(r.worst(), &r.rows[0]);
  EXPECT_DOUBLE_EQ(r.worst()->relative, 0.3);
  EXPECT_EQ(impactgen::state_check_error(r, 1e-9),
            "the state violates constraint 'rod': relative residual 3.0e-01 > 1e-09 (f = "
            "3.00000e0); pass --no-state-check to evaluate it anyway");
  EXPECT_EQ(impactgen::state_check_error(r, 0.3), "");  // at the tolerance: accepted
}

TEST(StateResiduals, AdmissibleExactStateHasZeroResiduals) {
  const impactgen::Model model = example_model("pendulum_slanted_wall");
  const auto r = residuals_of(
      model, R"({"positions": {"x": "3/5", "y": "-4/5"}, "velocities": {"x": 4, "y": 3}})",
      {"wall"});
  ASSERT_EQ(r.rows.size(), 3u);
  for (const auto& row : r.rows) {
    EXPECT_TRUE(row.value.is_zero()) << row.name;
    EXPECT_EQ(row.relative, 0.0) << row.name;
  }
  EXPECT_EQ(impactgen::state_check_error(r, 1e-300), "");
  const json out = impactgen::residuals_json(r, 20);
  EXPECT_EQ(out["constraints"]["rod"]["value"], "0.0");
  EXPECT_EQ(out["velocity_rows"]["rod"]["relative"], 0.0);
  EXPECT_EQ(out["contact_gaps"]["wall"]["value"], "0.0");
  EXPECT_EQ(out["worst"]["name"], "rod");
}

// The skate's rear point moving sideways: the knife edge row is C = (0, 1, 0, 0), v = (1, 1, 1,
// 1), so C v = 1 against |C| |v| = 2; the blade's own rows hold exactly.
TEST(StateResiduals, VelocityConstraint) {
  const impactgen::Model model = example_model("skate_wall");
  const auto r = residuals_of(model,
                              R"({"positions": {"x1": 1, "y1": 0, "x2": 2, "y2": 0},
                                  "velocities": {"x1": 1, "y1": 1, "x2": 1, "y2": 1}})",
                              {"wall"});
  ASSERT_EQ(r.rows.size(), 4u);
  EXPECT_EQ(r.rows[0].kind, ResidualKind::constraint);
  EXPECT_TRUE(r.rows[0].value.is_zero());  // the blade has length l
  EXPECT_EQ(r.rows[1].kind, ResidualKind::constraint_velocity);
  EXPECT_TRUE(r.rows[1].value.is_zero());  // (-2, 0, 2, 0) . v
  EXPECT_EQ(r.rows[1].relative, 0.0);
  expect_row(r.rows[2], ResidualKind::velocity_constraint, "knife_edge", 1, 2);
  EXPECT_EQ(r.rows[3].kind, ResidualKind::contact_gap);
  EXPECT_EQ(impactgen::state_check_error(r, 1e-9),
            "the velocities violate velocity constraint 'knife_edge': relative residual 5.0e-01 "
            "> 1e-09 (C v + c = 1.00000e0); pass --no-state-check to evaluate it anyway");
}

// The paddle y >= h0 + w t at t = 1/2 with the ball at (0, 1): phi = 1/2 against
// |grad| max(|q|, L) = 1, |dphi/dt| |t| = 1/2 and |dphi/dw| |w| = |t| |w| = 1/2.
TEST(StateResiduals, MovingContactAtItsTime) {
  const impactgen::Model model = example_model("paddle_ball");
  const auto r = residuals_of(
      model, R"({"positions": {"x": 0, "y": 1}, "velocities": {"x": 0, "y": -1}, "t": 0.5})",
      {"paddle"});
  ASSERT_EQ(r.rows.size(), 1u);
  expect_row(r.rows[0], ResidualKind::contact_gap, "paddle", numeric(1, 2), 2);
  EXPECT_EQ(impactgen::state_check_error(r, 1e-9),
            "the struck contact 'paddle' is open: relative residual 2.5e-01 > 1e-09 (phi = "
            "5.00000e-1); pass --no-state-check to evaluate it anyway");
  const auto closed = residuals_of(
      model, R"({"positions": {"x": 0, "y": 0.5}, "velocities": {"x": 0, "y": -1}, "t": 0.5})",
      {"paddle"});
  EXPECT_TRUE(closed.rows[0].value.is_zero());
}

TEST(StateResiduals, DegenerateScales) {
  const impactgen::Model pendulum = example_model("pendulum_slanted_wall");
  // at rest: the velocity row is 0 / 0, reported as 0
  const auto rest = residuals_of(
      pendulum, R"({"positions": {"x": "3/5", "y": "-4/5"}, "velocities": {"x": 0, "y": 0}})",
      {"wall"});
  EXPECT_EQ(rest.rows[1].kind, ResidualKind::constraint_velocity);
  EXPECT_TRUE(rest.rows[1].value.is_zero());
  EXPECT_TRUE(rest.rows[1].scale.is_zero());
  EXPECT_EQ(rest.rows[1].relative, 0.0);
  // at the pivot grad f = 0: the parameter term |df/dl| |l| = 2 measures f = -1
  const auto pivot = residuals_of(
      pendulum, R"({"positions": {"x": 0, "y": 0}, "velocities": {"x": 1, "y": 0}})", {"wall"});
  expect_row(pivot.rows[0], ResidualKind::constraint, "rod", -1, 2);
  // ball_floor has no length parameter: L = 1 measures a ball 1e-20 above the floor at the
  // origin, where |q| = 1e-20 alone would call it a 100 % violation
  const impactgen::Model ball = example_model("ball_floor");
  const auto hair = residuals_of(
      ball, R"({"positions": {"x": 0, "y": "1e-20"}, "velocities": {"x": 0, "y": -1}})", {"floor"});
  EXPECT_EQ(hair.length_scale, 1);
  EXPECT_DOUBLE_EQ(hair.rows[0].relative, 1e-20);
  EXPECT_EQ(impactgen::state_check_error(hair, 1e-9), "");
}

// A constraint with a literal radius at its centre: f = -1 is stationary in every input, so its
// scale is 0 and it is measured against itself.
TEST(StateResiduals, ZeroScaleWithNonzeroResidual) {
  const std::string path = testing::TempDir() + "/state_check_literal.toml";
  write_bytes(path, R"(name = "literal"

[[point]]
name = "p"
mass = 1
coordinates = ["x", "y"]

[constraints]
circle = "x^2 + y^2 - 1"

[contacts]
floor = "y + 1"
)");
  impactgen::Diagnostics diags;
  const auto model = impactgen::load_model(path, diags);
  ASSERT_TRUE(model) << diags.to_string();
  const auto r = residuals_of(
      *model, R"({"positions": {"x": 0, "y": 0}, "velocities": {"x": 0, "y": 0}})", {"floor"});
  EXPECT_EQ(r.rows[0].value, -1);
  EXPECT_TRUE(r.rows[0].scale.is_zero());
  EXPECT_EQ(r.rows[0].relative, 1.0);
  for (const auto& row : r.rows) EXPECT_TRUE(std::isfinite(row.relative)) << row.name;
  const json out = impactgen::residuals_json(r, 20);
  EXPECT_EQ(out["worst"]["name"], "circle");
  EXPECT_EQ(out["worst"]["kind"], "constraint");
}

// ---- the command line ---------------------------------------------------------------------

// The double pendulum at an exact admissible state: (3/5, -4/5) and (11/5, 2/5) (the lower bob
// on the wall x = d = 2.2), velocities tangent to both rods and approaching the wall.
constexpr const char* kPendulumPositions =
    R"("positions": {"x1": "3/5", "y1": "-4/5", "x2": "11/5", "y2": "2/5"})";
constexpr const char* kPendulumVelocities =
    R"("velocities": {"x1": "4/5", "y1": "3/5", "x2": "7/5", "y2": "-1/5"})";

class StateCheckCli : public impactgen_test::TempDirTest {
 protected:
  // runs `impactgen eval models/<stem>.toml <selection> --state state.json <extra>`
  RunResult eval(const std::string& stem, const std::string& selection, const std::string& state,
                 const std::string& extra = {}) {
    write_bytes(dir_ / "state.json", state);
    const std::string model = std::string(IMPACTGEN_SOURCE_DIR) + "/models/" + stem + ".toml";
    return impactgen_test::run_impactgen("eval " + impactgen_test::quoted(model) + " " + selection +
                                             " --state state.json --digits 30 " + extra,
                                         dir_, dir_);
  }
  // the double pendulum's state with `parameters` (a JSON object's text) and velocities
  RunResult pendulum(const std::string& parameters, const std::string& velocities,
                     const std::string& extra = {}) {
    return eval("double_pendulum_wall", "--contact wall",
                std::string("{") + kPendulumPositions + ", " + velocities +
                    ", \"parameters\": " + parameters + "}",
                extra);
  }
};

// how every refusal ends (the whole message is compared where its numbers are hand-checked)
constexpr const char* kRefusalEnd = "; pass --no-state-check to evaluate it anyway\n";

// ends_with for the messages
bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

TEST_F(StateCheckCli, AdmissibleExactStateIsEvaluated) {
  const RunResult run = pendulum("{}", kPendulumVelocities);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  const json out = json::parse(run.out);
  EXPECT_EQ(out["status"], "ok");
  const json& r = out["state_residuals"];
  for (const char* name : {"upper_rod", "lower_rod"}) {
    EXPECT_EQ(r["constraints"][name]["value"], "0.0") << name;
    EXPECT_EQ(r["velocity_rows"][name]["relative"], 0.0) << name;
  }
  EXPECT_EQ(r["contact_gaps"]["wall"]["value"], "0.0");
  EXPECT_EQ(r["worst"]["relative"], 0.0);
  EXPECT_EQ(r["checked"], true);
  EXPECT_EQ(r["tolerance"], 1e-9);
}

// l1 = 1.1 moves the upper rod's circle off the bob: f = 1 - 1.21 = -0.21, against
// |grad f| |q| + |df/dl1| l1 = 2 sqrt(6) + 2.42; nothing else changes.
TEST_F(StateCheckCli, RefusesAViolatedConstraint) {
  const RunResult run = pendulum(R"({"l1": "1.1"})", kPendulumVelocities);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "state.json: error: the state violates constraint 'upper_rod': relative residual "
            "2.9e-02 > 1e-09 (f = -2.10000e-1); pass --no-state-check to evaluate it anyway\n");
}

// d = 2.3 leaves the lower bob 0.1 short of the wall; d = 2.1 puts it 0.1 into it
TEST_F(StateCheckCli, RefusesAnOpenOrPenetratingStruckContact) {
  const RunResult open = pendulum(R"({"d": "2.3"})", kPendulumVelocities);
  EXPECT_EQ(open.exit_code, 1);
  EXPECT_EQ(open.out, "");
  EXPECT_EQ(open.err,
            "state.json: error: the struck contact 'wall' is open: relative residual 2.1e-02 > "
            "1e-09 (phi = 1.00000e-1); pass --no-state-check to evaluate it anyway\n");
  const RunResult into = pendulum(R"({"d": "2.1"})", kPendulumVelocities);
  EXPECT_EQ(into.exit_code, 1);
  EXPECT_EQ(into.err.rfind("state.json: error: the struck contact 'wall' penetrates: ", 0), 0u)
      << into.err;
  EXPECT_NE(into.err.find("(phi = -1.00000e-1)"), std::string::npos) << into.err;
}

// the lower bob's velocity (7/5, 0) instead of (7/5, -1/5): C v = 2 (8/5, 6/5) . (3/5, -3/5)
TEST_F(StateCheckCli, RefusesVelocitiesOffAConstraint) {
  const RunResult run =
      pendulum("{}", R"("velocities": {"x1": "4/5", "y1": "3/5", "x2": "7/5", "y2": 0})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err.rfind("state.json: error: the velocities violate constraint 'lower_rod' at "
                          "velocity level: relative residual ",
                          0),
            0u)
      << run.err;
  EXPECT_NE(run.err.find("(C v + c = 4.80000e-1)"), std::string::npos) << run.err;
  EXPECT_TRUE(ends_with(run.err, kRefusalEnd)) << run.err;
}

TEST_F(StateCheckCli, RefusesVelocitiesOffAVelocityConstraint) {
  const RunResult run = eval("skate_wall", "--contact wall",
                             R"({"positions": {"x1": 1, "y1": 0, "x2": 2, "y2": 0},
                                 "velocities": {"x1": 1, "y1": 1, "x2": 1, "y2": 1}})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "state.json: error: the velocities violate velocity constraint 'knife_edge': "
            "relative residual 5.0e-01 > 1e-09 (C v + c = 1.00000e0); pass --no-state-check to "
            "evaluate it anyway\n");
}

// every contact of an impact set is a struck contact: the cradle with one gap of 1/2
TEST_F(StateCheckCli, RefusesAnOpenContactOfAnImpactSet) {
  const RunResult run = eval("newtons_cradle", "--impact cradle",
                             R"({"positions": {"x0": 0, "x1": 2, "x2": 4, "x3": 6.5, "x4": 8.5},
                                 "velocities": {"x0": 1, "x1": 0, "x2": 0, "x3": 0, "x4": 0}})");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err.rfind("state.json: error: the struck contact 'c23' is open: ", 0), 0u)
      << run.err;
}

TEST_F(StateCheckCli, NoStateCheckEvaluatesAnyway) {
  const RunResult run = pendulum(R"({"l1": "1.1"})", kPendulumVelocities, "--no-state-check");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  const json out = json::parse(run.out);
  EXPECT_EQ(out["status"], "ok");
  const json& r = out["state_residuals"];
  EXPECT_EQ(r["constraints"]["upper_rod"]["value"], "-2.10000000000000000000000000000e-1");
  EXPECT_NEAR(r["constraints"]["upper_rod"]["relative"].get<double>(),
              0.21 / (2 * std::sqrt(6.0) + 2.42), 1e-15);
  EXPECT_EQ(r["worst"]["kind"], "constraint");
  EXPECT_EQ(r["worst"]["name"], "upper_rod");
  EXPECT_EQ(r["checked"], false);
}

TEST_F(StateCheckCli, StateTolerance) {
  // the violated constraint's relative residual is 2.87e-2
  const RunResult loose =
      pendulum(R"({"l1": "1.1"})", kPendulumVelocities, "--state-tolerance 0.05");
  ASSERT_EQ(loose.exit_code, 0) << loose.err;
  EXPECT_EQ(json::parse(loose.out)["state_residuals"]["tolerance"], 0.05);
  const RunResult tight =
      pendulum(R"({"l1": "1.1"})", kPendulumVelocities, "--state-tolerance=0.01");
  EXPECT_EQ(tight.exit_code, 1);
  EXPECT_NE(tight.err.find("relative residual 2.9e-02 > 0.01 (f = "), std::string::npos)
      << tight.err;
  EXPECT_EQ(pendulum("{}", kPendulumVelocities, "--state-tolerance 0").exit_code, 2);
  EXPECT_EQ(pendulum("{}", kPendulumVelocities, "--state-tolerance abc").exit_code, 2);
}

// ---- admissible states rounded to double ----------------------------------------------------

// a JSON object {name: value} of doubles
json by_name(const std::vector<std::string>& names, const std::vector<double>& values) {
  json out = json::object();
  for (std::size_t i = 0; i < names.size(); ++i) out[names[i]] = values[i];
  return out;
}

// A state of one of the example models computed in double from angles (as a simulation
// would), printed with the shortest round-trip digits: admissible up to rounding.
struct DoubleState {
  std::string model, selection;
  json state;
};

// the double pendulum at theta1 = 0.4 with its lower bob on the wall x = 2.2
DoubleState double_pendulum_state() {
  const double t1 = 0.4, x1 = std::sin(t1), y1 = -std::cos(t1), t2 = std::asin((2.2 - x1) / 2);
  const double w1 = 0.7, w2 = 1.3;
  const double vx1 = w1 * std::cos(t1), vy1 = w1 * std::sin(t1);
  return {"double_pendulum_wall",
          "--contact wall",
          {{"positions", by_name({"x1", "y1", "x2", "y2"},
                                 {x1, y1, x1 + 2 * std::sin(t2), y1 - 2 * std::cos(t2)})},
           {"velocities", by_name({"x1", "y1", "x2", "y2"}, {vx1, vy1, vx1 + 2 * w2 * std::cos(t2),
                                                             vy1 + 2 * w2 * std::sin(t2)})}}};
}

// the triple pendulum (l = 1, 0.8, 0.6) with its lowest bob on the wall x = 1.5
DoubleState triple_pendulum_state() {
  const double l[3] = {1, 0.8, 0.6}, w[3] = {0.5, -0.4, 1.1};
  double theta[3] = {0.3, 1.0, 0};
  double x = 0, y = 0, vx = 0, vy = 0;
  std::vector<double> q, v;
  for (int k = 0; k < 3; ++k) {
    if (k == 2) theta[2] = std::asin((1.5 - x) / l[2]);
    x += l[k] * std::sin(theta[k]);
    y -= l[k] * std::cos(theta[k]);
    vx += l[k] * w[k] * std::cos(theta[k]);
    vy += l[k] * w[k] * std::sin(theta[k]);
    q.insert(q.end(), {x, y});
    v.insert(v.end(), {vx, vy});
  }
  const std::vector<std::string> names = {"x1", "y1", "x2", "y2", "x3", "y3"};
  return {"triple_pendulum_wall",
          "--contact wall",
          {{"positions", by_name(names, q)}, {"velocities", by_name(names, v)}}};
}

// the skate's blade at angle 0.3 with its front on the wall x = 2, the rear moving along it
DoubleState skate_state() {
  const double psi = 0.3, c = std::cos(psi), s = std::sin(psi), x1 = 2 - c, y1 = 0.25;
  const double speed = 1, turn = 0.5;
  const std::vector<std::string> names = {"x1", "y1", "x2", "y2"};
  return {"skate_wall",
          "--contact wall",
          {{"positions", by_name(names, {x1, y1, x1 + c, y1 + s})},
           {"velocities",
            by_name(names, {speed * c, speed * s, speed * c - turn * s, speed * s + turn * c})}}};
}

// the ball on a paddle moving at w = 0.7, met at t = 0.3 (y = w t rounded)
DoubleState paddle_state() {
  const double w = 0.7, t = 0.3;
  return {"paddle_ball",
          "--contact paddle",
          {{"positions", by_name({"x", "y"}, {0.3, w * t})},
           {"velocities", by_name({"x", "y"}, {0.2, -1})},
           {"parameters", {{"w", w}}},
           {"t", t}}};
}

// the exact cases of tests/data/exact_impacts.json (b, d, g) with every value rounded to double
std::vector<DoubleState> rounded_exact_cases() {
  return {{"pendulum_slanted_wall",
           "--contact wall",
           {{"positions", by_name({"x", "y"}, {0.6, -0.8})},
            {"velocities", by_name({"x", "y"}, {4, 3})}}},
          {"dumbbell_floor",
           "--contact floor1",
           {{"positions", by_name({"x1", "y1", "x2", "y2"}, {0, 0, 0.8, 0.6})},
            {"velocities", by_name({"x1", "y1", "x2", "y2"}, {1, -2, 0.4, -1.2})}}},
          {"sphere_point_plane",
           "--contact plane",
           {{"positions", by_name({"x", "y", "z"}, {3, 0, 4})},
            {"velocities", by_name({"x", "y", "z"}, {4, 1, -3})}}}};
}

TEST_F(StateCheckCli, AcceptsAdmissibleStatesRoundedToDouble) {
  std::vector<DoubleState> states = rounded_exact_cases();
  for (auto make : {double_pendulum_state, triple_pendulum_state, skate_state, paddle_state})
    states.push_back(make());
  for (const DoubleState& s : states) {
    SCOPED_TRACE(s.model);
    const RunResult run = eval(s.model, s.selection, s.state.dump());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json out = json::parse(run.out);
    EXPECT_EQ(out["status"], "ok");
    // a few unit roundoffs (1.1e-16) of each input: far below the 1e-9 default
    EXPECT_LT(out["state_residuals"]["worst"]["relative"].get<double>(), 1e-15)
        << out["state_residuals"].dump(2);
  }
  // the rounding is there: a tolerance below it refuses the paddle's state (y = fl(w t))
  const DoubleState paddle = paddle_state();
  const RunResult strict =
      eval(paddle.model, paddle.selection, paddle.state.dump(), "--state-tolerance 1e-30");
  EXPECT_EQ(strict.exit_code, 1);
  EXPECT_EQ(strict.err.rfind("state.json: error: the struck contact 'paddle' ", 0), 0u)
      << strict.err;
}

}  // namespace
