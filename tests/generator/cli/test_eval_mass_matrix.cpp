// @file test_eval_mass_matrix.cpp: eval's JSON for format v2 models (a mass matrix M(q)), built
// by hand (hand_v2_models.hpp) and passed to eval_report directly: velocities keyed by the
// generalized coordinates, M at the state, the generic double path (the runtime's mass-matrix
// overloads, which work in w = L^T v) agreeing with the reference, and a singular M reported as
// degenerate with its reason. v1 output has neither key (its bytes are the CLI tests').
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "hand_v2_models.hpp"
#include "impactgen/cli/eval_report.hpp"
#include "impactgen/reference/mass_matrix_at_state.hpp"
#include "impactgen/reference/reference_impact.hpp"
#include "model_files.hpp"

namespace {

using GiNaC::numeric;
using impactgen::ExactState;
using impactgen::Model;
using nlohmann::ordered_json;

// eval's JSON of `model` at (q, v) with its default parameters: one contact, or the two-phase
// law when `simultaneous`
ordered_json eval_json(const Model& model, const std::vector<numeric>& q,
                       const std::vector<numeric>& v, bool simultaneous) {
  ExactState state;
  state.positions = q;
  state.velocities = v;
  for (const impactgen::Parameter& p : model.parameters)
    state.parameters.push_back(p.default_value);
  const impactgen::EvalInputs in{&model, {0}, {model.contacts[0].name}, "", &state, 30};
  ordered_json out;
  if (simultaneous)
    impactgen::add_simultaneous_impact(in, out);
  else
    impactgen::add_single_contact_impact(in, out);
  return out;
}

// the 2-norm condition number of M (n x n, symmetric positive definite)
double condition_number(const Eigen::MatrixXd& M) {
  const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues();
  return lambda.maxCoeff() / lambda.minCoeff();
}

// The double pendulum in its angles at th1 = 1/3, th2 = 2/5 (M(q) full, cos(th1 - th2)
// transcendental). The generic path works on the data rounded to double and on w = L^T v: each
// rounding and each triangular solve with L perturbs the result by a few u relative to |v0|,
// amplified by at most cond(M) (the change of metric) times cond(J) (generic_impact's bound; J
// is well conditioned here, one constraint-free contact): 16 n cond(M) u bounds it.
TEST(EvalMassMatrix, VelocitiesAndMassMatrixByGeneralizedCoordinate) {
  const Model model = impactgen_test::double_pendulum_in_angles();
  const std::vector<numeric> q{numeric(1, 3), numeric(2, 5)}, v{2, numeric(3, 2)};
  Eigen::Matrix2d M;
  M << 4, 6 * std::cos(1.0 / 3 - 0.4), 6 * std::cos(1.0 / 3 - 0.4), 12;
  const double bound = 16 * 2 * condition_number(M) * std::numeric_limits<double>::epsilon();
  for (bool simultaneous : {false, true}) {
    SCOPED_TRACE(simultaneous);
    const ordered_json out = eval_json(model, q, v, simultaneous);
    ASSERT_EQ(out["status"], "ok") << out.dump(2);
    EXPECT_FALSE(out.contains("reason"));
    EXPECT_EQ(out["exact"], false);
    ASSERT_TRUE(out["velocities_after"].contains("th1")) << out.dump(2);
    ASSERT_TRUE(out["velocities_after"].contains("th2"));
    EXPECT_EQ(out["velocities_after"].size(), 2u);
    // M at the state, row by row, keyed by coordinate: M_11 = 4, M_22 = 12 exactly
    const ordered_json& m = out["mass_matrix"];
    EXPECT_EQ(m["th1"]["th1"], impactgen::decimal_string(4, 30));
    EXPECT_EQ(m["th2"]["th2"], impactgen::decimal_string(12, 30));
    EXPECT_EQ(m["th1"]["th2"], m["th2"]["th1"]);
    EXPECT_NEAR(std::stod(m["th1"]["th2"].get<std::string>()), M(0, 1), 1e-15 * 6);
    const ordered_json& g = out["generic"];
    ASSERT_EQ(g["status"], "ok") << g.dump(2);
    EXPECT_TRUE(g["velocities_after"].contains("th2"));
    EXPECT_LE(g["relative_error"].get<double>(), bound) << g.dump(2);
    // the generic velocities are the reference's mapped back from w (not w itself)
    EXPECT_NEAR(g["velocities_after"]["th1"].get<double>(),
                std::stod(out["velocities_after"]["th1"].get<std::string>()), 2 * bound);
  }
}

// a singular M: the reference and the generic path are degenerate, the reference says why
TEST(EvalMassMatrix, SingularMassMatrixIsDegenerateWithItsReason) {
  const Model model = impactgen_test::two_coordinates(1, 1, 1);
  for (bool simultaneous : {false, true}) {
    SCOPED_TRACE(simultaneous);
    const ordered_json out = eval_json(model, {0, 0}, {-1, 0}, simultaneous);
    EXPECT_EQ(out["status"], "degenerate") << out.dump(2);
    EXPECT_EQ(out["reason"], impactgen::kMassMatrixNotPositiveDefinite);
    EXPECT_EQ(out["generic"]["status"], "degenerate");
    EXPECT_TRUE(out.contains("mass_matrix"));
  }
}

// v1 output carries neither the mass matrix nor a reason
TEST(EvalMassMatrix, V1OutputHasNoMassMatrix) {
  const Model model = impactgen_test::load_example_model("double_pendulum_wall");
  for (bool simultaneous : {false, true}) {
    const ordered_json out = eval_json(model, {0, -1, 0, -3}, {1, 0, 2, 0}, simultaneous);
    EXPECT_EQ(out["status"], "ok") << out.dump(2);
    EXPECT_FALSE(out.contains("mass_matrix"));
    EXPECT_FALSE(out.contains("reason"));
  }
}

}  // namespace
