// @file test_exact_cases.cpp: the exact answers of tests/data/exact_impacts.json reproduced by
// the generated code (1e-14 relative), by the generic path, and by `impactgen eval` (40 digits).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "ball_floor.hpp"
#include "dumbbell_floor.hpp"
#include "impactgen/analysis/front_end.hpp"
#include "impactgen/generic_impact.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/reference/state_file.hpp"
#include "pendulum_slanted_wall.hpp"
#include "sphere_point_plane.hpp"

namespace {

using GiNaC::numeric;
using nlohmann::json;

// the case file, parsed once
const json& cases() {
  static const json data = [] {
    std::ifstream in(IMPACTGEN_SOURCE_DIR "/tests/data/exact_impacts.json");
    return json::parse(in);
  }();
  return data;
}

// the case with the given name
const json& find_case(const std::string& name) {
  for (const json& c : cases()["cases"])
    if (c["name"] == name) return c;
  throw std::runtime_error("no case " + name);
}

// exact value of a case-file string ("3/5")
numeric exact(const json& value) {
  auto parsed = impactgen::parse_exact_number(value.get<std::string>());
  if (!parsed) throw std::runtime_error("bad number in case file");
  return *parsed;
}

// flattens [[x, y], [x, y]] into q0, q1, ...
std::vector<numeric> flatten(const json& per_point) {
  std::vector<numeric> out;
  for (const json& point : per_point)
    for (const json& x : point) out.push_back(exact(x));
  return out;
}

// the model and contact each time-independent one-contact case is checked with
struct CaseModel {
  std::string model;
  std::string contact;
};
const std::map<std::string, CaseModel>& case_models() {
  static const std::map<std::string, CaseModel> table = {
      {"a_ball_floor", {"ball_floor", "floor"}},
      {"b_pendulum_wall", {"pendulum_slanted_wall", "wall"}},
      {"d_dumbbell_one_end", {"dumbbell_floor", "floor1"}},
      {"g_sphere_plane", {"sphere_point_plane", "plane"}},
  };
  return table;
}

// the largest |x| of a vector, at least 1e-300
double max_abs(const std::vector<numeric>& values) {
  double m = 1e-300;
  for (const numeric& x : values) m = std::max(m, std::abs(x.to_double()));
  return m;
}

// Runs one case through a generated model: the impact, its multipliers, and the generic path.
template <typename Result, typename ImpactFn, typename JacobianFn, typename MassFn,
          typename GradientFn, std::size_t N, std::size_t K>
void check_generated(const json& c, ImpactFn impact, JacobianFn jacobian, MassFn masses,
                     GradientFn gradient) {
  SCOPED_TRACE(c["name"].get<std::string>());
  const std::vector<numeric> q_exact = flatten(c["positions"]);
  const std::vector<numeric> v0_exact = flatten(c["v0"]);
  const std::vector<numeric> v_exact = flatten(c["two_phase_lcp"]["v_plus"]);
  ASSERT_EQ(q_exact.size(), N);
  double q[N], v0[N];
  for (std::size_t i = 0; i < N; ++i) {
    q[i] = q_exact[i].to_double();
    v0[i] = v0_exact[i].to_double();
  }
  Result out{};
  ASSERT_EQ(impact(q, v0, &out), impactgen::ImpactStatus::ok);
  // inputs such as 3/5 are rounded to double first: the bound is the data's rounding (u) times
  // the model's conditioning (1 here, the scenes are well conditioned) times a small count
  const double scale = max_abs(v0_exact);
  for (std::size_t i = 0; i < N; ++i)
    EXPECT_NEAR(out.velocities_after[i], v_exact[i].to_double(), 1e-14 * scale) << "i=" << i;
  const numeric mu = exact(c["kirgetov_formula"]["mu"]);
  EXPECT_NEAR(out.mu, mu.to_double(), 1e-14 * std::abs(mu.to_double()));
  const json& kappa = c["two_phase_lcp"]["kappa_bilateral_total"];
  ASSERT_EQ(kappa.size(), K);
  for (std::size_t a = 0; a < K; ++a) {
    // the case file's kappa multiplies grad f in the impulse; the paper's lambda is -kappa
    const double lambda = -exact(kappa[a]).to_double();
    EXPECT_NEAR(out.multipliers[a], lambda, 1e-14 * std::abs(lambda));
  }
  const double gamma_plus = exact(c["two_phase_lcp"]["gamma_plus"][0]).to_double();
  EXPECT_NEAR(out.normal_velocity_after, gamma_plus, 1e-14 * scale);

  // the generic path on the generated Jacobians
  double G[K == 0 ? 1 : K * N], b[N], m[N];
  jacobian(q, G);
  gradient(q, b);
  masses(m);
  Eigen::MatrixXd Gm(K, N);
  for (std::size_t a = 0; a < K; ++a)
    for (std::size_t i = 0; i < N; ++i)
      Gm(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i)) = G[a * N + i];
  const Eigen::VectorXd bv = Eigen::Map<Eigen::VectorXd>(b, N);
  const Eigen::VectorXd mv = Eigen::Map<Eigen::VectorXd>(m, N);
  const Eigen::VectorXd v0v = Eigen::Map<Eigen::VectorXd>(v0, N);
  const auto generic = impactgen::generic_impact<double>(Gm, bv, mv, v0v);
  ASSERT_EQ(generic.status, impactgen::ImpactStatus::ok);
  for (std::size_t i = 0; i < N; ++i)
    EXPECT_NEAR(generic.velocities_after(i), v_exact[i].to_double(), 1e-14 * scale);
}

}  // namespace

#define EXACT_CASE_TEST(test_name, ns, contact_name, case_name)                                 \
  TEST(ExactCases, test_name) {                                                                 \
    const ns::Parameters<double> params;                                                        \
    auto impact = [&](const double* q, const double* v0, ns::ImpactResult<double>* out) {       \
      return ns::impact_##contact_name(q, v0, params, out);                                     \
    };                                                                                          \
    auto jacobian = [&](const double* q, double* G) { ns::constraint_jacobian(q, params, G); }; \
    auto masses = [&](double* m) { ns::masses(params, m); };                                    \
    auto gradient = [&](const double* q, double* b) {                                           \
      ns::contact_jacobian_##contact_name(q, params, b);                                        \
    };                                                                                          \
    check_generated<ns::ImpactResult<double>, decltype(impact), decltype(jacobian),             \
                    decltype(masses), decltype(gradient), ns::kNumCoordinates,                  \
                    ns::kNumConstraints>(find_case(case_name), impact, jacobian, masses,        \
                                         gradient);                                             \
  }

EXACT_CASE_TEST(BallFloor, ball_floor, floor, "a_ball_floor")
EXACT_CASE_TEST(PendulumWall, pendulum_slanted_wall, wall, "b_pendulum_wall")
EXACT_CASE_TEST(DumbbellOneEnd, dumbbell_floor, floor1, "d_dumbbell_one_end")
EXACT_CASE_TEST(SpherePlane, sphere_point_plane, plane, "g_sphere_plane")

// every time-independent one-contact case must be mapped to a model (moving contacts such as
// h_paddle need `t`, which the model format does not have yet)
TEST(ExactCases, EveryStaticOneContactCaseIsChecked) {
  for (const json& c : cases()["cases"]) {
    if (c["unilateral"].size() != 1) continue;
    const std::string phi = c["unilateral"][0];
    if (std::regex_search(phi, std::regex(R"(\bt\b)"))) continue;
    EXPECT_TRUE(case_models().count(c["name"])) << c["name"] << " has no model";
  }
}

// runs a command and returns its standard output
std::string run(const std::string& command, int& status) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    status = -1;
    return output;
  }
  char buffer[4096];
  while (std::size_t got = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, got);
  status = pclose(pipe);
  return output;
}

// `impactgen eval` reproduces every mapped case to 40 significant digits
TEST(ExactCases, EvalReproducesCasesTo40Digits) {
  for (const auto& [case_name, target] : case_models()) {
    SCOPED_TRACE(case_name);
    const json& c = find_case(case_name);
    // coordinates in model order: the models list them as the case's q0, q1, ...
    impactgen::Diagnostics diags;
    auto model = impactgen::load_model(
        std::string(IMPACTGEN_SOURCE_DIR) + "/models/" + target.model + ".toml", diags);
    ASSERT_TRUE(model) << diags.to_string();
    json state;
    std::size_t i = 0;
    for (const json& point : c["positions"])
      for (const json& x : point) state["positions"][model->coordinates[i++].name] = x;
    i = 0;
    for (const json& point : c["v0"])
      for (const json& x : point) state["velocities"][model->coordinates[i++].name] = x;
    // masses and geometry come from the model defaults, which match the case file
    const std::string state_path = testing::TempDir() + "/exact_" + case_name + ".json";
    std::ofstream(state_path) << state.dump();
    int status = 0;
    const std::string output =
        run(std::string("'") + IMPACTGEN_BINARY + "' eval '" + IMPACTGEN_SOURCE_DIR + "/models/" +
                target.model + ".toml' --contact " + target.contact + " --state '" + state_path +
                "' --digits 45",
            status);
    ASSERT_EQ(status, 0) << output;
    const json result = json::parse(output);
    ASSERT_EQ(result["status"], "ok");
    const std::vector<numeric> v_exact = flatten(c["two_phase_lcp"]["v_plus"]);
    const numeric tolerance = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -40));
    for (std::size_t k = 0; k < v_exact.size(); ++k) {
      const std::string text = result["velocities_after"][model->coordinates[k].name];
      auto value = impactgen::parse_exact_number(text);
      ASSERT_TRUE(value) << text;
      const numeric scale = std::max(numeric(1), GiNaC::abs(v_exact[k]));
      EXPECT_TRUE(GiNaC::abs(*value - v_exact[k]) <= tolerance * scale)
          << model->coordinates[k].name << ": " << text;
    }
    const auto mu = impactgen::parse_exact_number(result["mu"].get<std::string>());
    ASSERT_TRUE(mu);
    const numeric mu_exact = exact(c["kirgetov_formula"]["mu"]);
    EXPECT_TRUE(GiNaC::abs(*mu - mu_exact) <= tolerance * GiNaC::abs(mu_exact));
    const auto energy =
        impactgen::parse_exact_number(result["kinetic_energy_after"].get<std::string>());
    ASSERT_TRUE(energy);
    EXPECT_TRUE(GiNaC::abs(*energy - exact(c["two_phase_lcp"]["T_plus"])) <= tolerance * 100);
  }
}
