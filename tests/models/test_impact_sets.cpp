// @file test_impact_sets.cpp: the generated two-phase routines of [impacts] sets and the moving
// contact, against the exact cases of tests/data/exact_impacts.json, the exact multi-contact
// reference and the generic Eigen solver. Bounds: the scenes are well conditioned (cond(D) <= 4),
// so double results must match exact values to 64 u relative to |v0|.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "ball_corner.hpp"
#include "compass_gait.hpp"
#include "cradle3.hpp"
#include "impactgen/analysis/front_end.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/multi_contact.hpp"
#include "impactgen/reference/reference_impact.hpp"
#include "impactgen/reference/state_file.hpp"
#include "model_files.hpp"
#include "newtons_cradle.hpp"
#include "paddle_ball.hpp"
#include "rod_two_supports.hpp"
#include "skate_wall.hpp"

namespace {

using GiNaC::numeric;
using nlohmann::json;

constexpr double kTol = 64 * std::numeric_limits<double>::epsilon();

// the case with the given name from the case file
json find_case(const std::string& name) {
  std::ifstream in(IMPACTGEN_SOURCE_DIR "/tests/data/exact_impacts.json");
  const json data = json::parse(in);
  for (const json& c : data["cases"])
    if (c["name"] == name) return c;
  throw std::runtime_error("no case " + name);
}

// exact value of a case-file number
double number(const json& value) {
  return impactgen::parse_exact_number(value.get<std::string>())->to_double();
}

// flattens [[x, y], ...] of case-file numbers
std::vector<double> flatten(const json& per_point) {
  std::vector<double> out;
  for (const json& point : per_point)
    for (const json& x : point) out.push_back(number(x));
  return out;
}

// a model from models/ or tests/models/scenes/
impactgen::Model load(const std::string& path) { return impactgen_test::load_source_model(path); }

TEST(ImpactSets, CradleOfThreeReproducesExactCase) {
  const json c = find_case("f_cradle_3_100");
  const std::vector<double> q = flatten(c["positions"]), v0 = flatten(c["v0"]);
  const std::vector<double> v = flatten(c["two_phase_lcp"]["v_plus"]);
  const std::vector<double> u = flatten(c["two_phase_lcp"]["u_inelastic"]);
  cradle3::MultiImpactResult_both<double> out;
  ASSERT_EQ(cradle3::impact_both(q.data(), v0.data(), cradle3::Parameters<double>{}, &out),
            impactgen::ImpactStatus::ok);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(out.velocities_after[i], v[i], kTol);
    EXPECT_NEAR(out.velocities_inelastic[i], u[i], kTol);
  }
  for (std::size_t j = 0; j < 2; ++j) {
    EXPECT_NEAR(out.lambda_phase1[j], number(c["two_phase_lcp"]["lambda_phase1"][j]), kTol);
    EXPECT_NEAR(out.lambda_total[j], number(c["two_phase_lcp"]["lambda_unilateral_total"][j]),
                kTol);
  }
  EXPECT_NEAR(out.kinetic_energy_after, number(c["two_phase_lcp"]["T_plus"]), kTol);
  EXPECT_EQ(out.conditioning(), 1.0);  // no bilateral rows: nothing to project against
}

TEST(ImpactSets, ObtuseCornerReproducesExactCase) {
  const json c = find_case("i_obtuse_corner");
  const std::vector<double> q = flatten(c["positions"]), v0 = flatten(c["v0"]);
  const std::vector<double> v = flatten(c["two_phase_lcp"]["v_plus"]);
  ball_corner::MultiImpactResult_corner<double> out;
  ASSERT_EQ(
      ball_corner::impact_corner(q.data(), v0.data(), ball_corner::Parameters<double>{}, &out),
      impactgen::ImpactStatus::ok);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(out.velocities_after[i], v[i], kTol);
  // phase 1 must not pull: the floor carries no impulse (a bilateral copy would give -4/3)
  EXPECT_NEAR(out.lambda_phase1[0], number(c["two_phase_lcp"]["lambda_phase1"][0]), kTol);
  EXPECT_EQ(out.lambda_phase1[1], 0.0);
  EXPECT_TRUE(out.carried_impulse[0]);
  EXPECT_FALSE(out.carried_impulse[1]);
}

TEST(ImpactSets, MovingPaddleReproducesExactCase) {
  const json c = find_case("h_paddle");
  const std::vector<double> q = flatten(c["positions"]), v0 = flatten(c["v0"]);
  const std::vector<double> v = flatten(c["two_phase_lcp"]["v_plus"]);
  paddle_ball::ImpactResult<double> out;
  const double t = 0;
  ASSERT_EQ(
      paddle_ball::impact_paddle(q.data(), t, v0.data(), paddle_ball::Parameters<double>{}, &out),
      impactgen::ImpactStatus::ok);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(out.velocities_after[i], v[i], kTol);
  EXPECT_NEAR(out.normal_velocity_before, number(c["gamma0"][0]), kTol);
  EXPECT_NEAR(out.normal_velocity_after, number(c["two_phase_lcp"]["gamma_plus"][0]), kTol);
}

TEST(ImpactSets, NewtonsCradleOfFive) {
  const double q[5] = {0, 2, 4, 6, 8}, v0[5] = {1, 0, 0, 0, 0};
  const double expected[5] = {-0.6, 0.4, 0.4, 0.4, 0.4};
  newtons_cradle::MultiImpactResult_cradle<double> out;
  ASSERT_EQ(newtons_cradle::impact_cradle(q, v0, newtons_cradle::Parameters<double>{}, &out),
            impactgen::ImpactStatus::ok);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(out.velocities_after[i], expected[i], kTol);
  EXPECT_NEAR(out.kinetic_energy_after, out.kinetic_energy_before, kTol);
}

TEST(ImpactSets, NothingApproachingLeavesVelocities) {
  const double q[5] = {0, 2, 4, 6, 8}, v0[5] = {-1, 0, 0, 0, 1};
  newtons_cradle::MultiImpactResult_cradle<double> out;
  ASSERT_EQ(newtons_cradle::impact_cradle(q, v0, newtons_cradle::Parameters<double>{}, &out),
            impactgen::ImpactStatus::not_approaching);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(out.velocities_after[i], v0[i]);
}

// the rod landing flat, at random tilts of its velocity, against the exact reference and the
// generic Lemke solver
TEST(ImpactSets, RodOnTwoSupportsMatchesReferenceAndGeneric) {
  const impactgen::Model model = load("models/rod_two_supports.toml");
  const rod_two_supports::Parameters<double> params;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> speed(-2, 2);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const double q[4] = {0, 0, 1.5, 0};
    // rigid motion of the rod: translation (a, b) and rotation w; velocities tangent to the rod
    const double a = speed(rng), b = -std::abs(speed(rng)) - 0.1, w = speed(rng);
    const double v0[4] = {a, b, a, b + 1.5 * w};
    rod_two_supports::MultiImpactResult_flat<double> out;
    const auto status = rod_two_supports::impact_flat(q, v0, params, &out);
    impactgen::ExactState state;
    for (int i = 0; i < 4; ++i) {
      state.positions.push_back(impactgen::exact_value_of(q[i]));
      state.velocities.push_back(impactgen::exact_value_of(v0[i]));
    }
    for (const auto& p : model.parameters) state.parameters.push_back(p.default_value);
    const auto ref = impactgen::reference_multi_impact(model, model.impacts[0].contacts, state);
    ASSERT_EQ(status, ref.status);
    if (status != impactgen::ImpactStatus::ok) continue;
    const double scale = std::max({std::abs(a), std::abs(b), std::abs(b + 1.5 * w)});
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(out.velocities_after[i], ref.velocities_after[i].to_double(), kTol * scale);
    for (int j = 0; j < 2; ++j)
      EXPECT_GE(out.normal_velocity_after[j], -kTol * scale);  // no penetration
    EXPECT_LE(out.kinetic_energy_after, out.kinetic_energy_before * (1 + kTol));
    // generic Lemke path on the same data
    Eigen::MatrixXd C(1, 4), B(2, 4);
    C << -3.0, 0, 3.0, 0;  // d/dq of (x2 - x1)^2 + (y2 - y1)^2 - l^2 at q
    B << 0, 1, 0, 0, 0, 0, 0, 1;
    Eigen::Vector4d m(1, 1, 2, 2), v(v0[0], v0[1], v0[2], v0[3]);
    const auto generic = impactgen::multi_contact_impact(C, Eigen::VectorXd::Zero(1), B,
                                                         Eigen::VectorXd::Zero(2), m, v, 1.0);
    ASSERT_EQ(generic.status, impactgen::ImpactStatus::ok);
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(out.velocities_after[i], generic.velocities_after(i), 4 * kTol * scale);
    ++compared;
  }
  EXPECT_GT(compared, 20);
}

TEST(ImpactSets, HeelStrikeWithZeroRestitutionIsInelastic) {
  // stance leg at 30 degrees from vertical, swing leg mirrored: both feet on the ground
  const double l = 1, a = 0.5, s = 0.5, c = std::sqrt(0.75);
  const double xh = l * s, yh = l * c;
  const double q[6] = {xh, yh, a * xh, a * yh, xh + (l - a) * s, yh - (l - a) * c};
  // rotation of the stance leg about the foot (omega) and of the swing leg about the hip
  const double omega = -1.0, omega_swing = 2.0;
  const double vh[2] = {omega * yh, -omega * xh};
  const double v0[6] = {vh[0],
                        vh[1],
                        a * vh[0],
                        a * vh[1],
                        vh[0] + omega_swing * (q[5] - yh),
                        vh[1] - omega_swing * (q[4] - xh)};
  compass_gait::ImpactResult<double> out;
  ASSERT_EQ(compass_gait::impact_heel(q, v0, compass_gait::Parameters<double>{}, &out),
            impactgen::ImpactStatus::ok);
  EXPECT_LT(out.normal_velocity_before, 0.0);
  EXPECT_NEAR(out.normal_velocity_after, 0.0, kTol * 4);  // e = 0: the heel stops
}

TEST(ImpactSets, SkateRespectsItsKnifeEdge) {
  // blade along x, rear at the origin, front on the wall x = d = 2 ... blade from (1, 0) to (2, 0)
  const double q[4] = {1, 0, 2, 0};
  // rear moves along the blade (knife edge), front turns the blade
  const double v0[4] = {1.0, 0.0, 1.0, 0.7};
  skate_wall::ImpactResult<double> out;
  ASSERT_EQ(skate_wall::impact_wall(q, v0, skate_wall::Parameters<double>{}, &out),
            impactgen::ImpactStatus::ok);
  double C[2 * 4], c[2];
  skate_wall::bilateral_rows(q, skate_wall::Parameters<double>{}, C);
  skate_wall::bilateral_offsets(q, skate_wall::Parameters<double>{}, c);
  for (int r = 0; r < 2; ++r) {
    double residual = c[r];
    for (int i = 0; i < 4; ++i) residual += C[r * 4 + i] * out.velocities_after[i];
    EXPECT_NEAR(residual, 0.0, kTol * 4);
  }
  EXPECT_NEAR(out.normal_velocity_after, -out.normal_velocity_before, kTol * 4);
}

// runs a command and returns its standard output
std::string run(const std::string& command, int& status) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (std::size_t got = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, got);
  status = pclose(pipe);
  return output;
}

// `impactgen eval` reproduces the multi-contact and moving cases to 40 digits
TEST(ImpactSets, EvalReproducesMultiContactCasesTo40Digits) {
  struct Target {
    std::string case_name, model, selection;
  };
  const Target targets[] = {
      {"f_cradle_3_100", "tests/models/scenes/cradle3.toml", "--impact both"},
      {"i_obtuse_corner", "models/ball_corner.toml", "--contact slope --contact floor"},
      {"h_paddle", "models/paddle_ball.toml", "--contact paddle"},
  };
  for (const Target& target : targets) {
    SCOPED_TRACE(target.case_name);
    const json c = find_case(target.case_name);
    const impactgen::Model model = load(target.model);
    json state;
    std::size_t i = 0;
    for (const json& point : c["positions"])
      for (const json& x : point) state["positions"][model.coordinates[i++].name] = x;
    i = 0;
    for (const json& point : c["v0"])
      for (const json& x : point) state["velocities"][model.coordinates[i++].name] = x;
    state["t"] = "0";
    const std::string path = testing::TempDir() + "/multi_" + target.case_name + ".json";
    std::ofstream(path) << state.dump();
    int status = 0;
    const std::string output =
        run(std::string("'") + IMPACTGEN_BINARY + "' eval '" + IMPACTGEN_SOURCE_DIR + "/" +
                target.model + "' " + target.selection + " --state '" + path + "' --digits 45",
            status);
    ASSERT_EQ(status, 0) << output;
    const json result = json::parse(output);
    ASSERT_EQ(result["status"], "ok");
    std::vector<numeric> expected;
    for (const json& point : c["two_phase_lcp"]["v_plus"])
      for (const json& x : point) expected.push_back(*impactgen::parse_exact_number(x));
    const numeric tolerance = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -40));
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const auto value = impactgen::parse_exact_number(
          result["velocities_after"][model.coordinates[k].name].get<std::string>());
      ASSERT_TRUE(value);
      EXPECT_TRUE(GiNaC::abs(*value - expected[k]) <=
                  tolerance * std::max(numeric(1), GiNaC::abs(expected[k])));
    }
    ASSERT_EQ(result["generic"]["status"], "ok");
  }
}

}  // namespace
