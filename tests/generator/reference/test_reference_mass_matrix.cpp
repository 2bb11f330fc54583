// @file test_reference_mass_matrix.cpp: the reference impact with a full mass matrix M(q) (format
// v2, generalized coordinates). The v2 models are built by hand as Model IRs (the v2 reader is
// not there yet): a pendulum in its angle and a uniform rod hitting the floor against their
// closed forms, a double pendulum in its two angles against models/double_pendulum_wall.toml
// in Cartesian coordinates (v_cart = J(q) qdot), exactly at a rational configuration and at 50
// digits at a transcendental one; a singular or indefinite M is degenerate; v2 states are read
// keyed by the generalized coordinates.
//
// Tolerances at transcendental states: the reference works at digits + 10 = 60 digits (its
// DigitsGuard), the systems here have condition numbers below 10^3, and the inputs (the v1
// state, the closed forms) are evaluated at 70 digits, so both sides agree to about 10^-55;
// 10^-40 (relative to the size of the velocities) leaves 15 digits of margin and still fails
// on any error of the formulas.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hand_v2_models.hpp"
#include "impactgen/reference/mass_matrix_at_state.hpp"
#include "impactgen/reference/reference_impact.hpp"
#include "impactgen/reference/state_file.hpp"
#include "impactgen/support/digits_guard.hpp"
#include "model_files.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using impactgen::ExactState;
using impactgen::ImpactStatus;
using impactgen::Model;
using impactgen::NumericMatrix;
using impactgen::NumericVector;
using impactgen_test::two_coordinates;
using impactgen_test::V2Model;

const int kDigits = 50;
const numeric kTolerance = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -40));

// the state (positions, velocities) with the model's default parameters
ExactState state_of(const Model& model, const NumericVector& q, const NumericVector& v) {
  ExactState s;
  s.positions = q;
  s.velocities = v;
  for (const impactgen::Parameter& p : model.parameters) s.parameters.push_back(p.default_value);
  return s;
}

// the value of e at 70 digits (exact when rational)
numeric value70(const ex& e) {
  const impactgen::DigitsGuard guard(70);
  bool exact = true;
  return impactgen::evaluate_at(e, {}, exact);
}

// max_i |a_i - b_i| <= tolerance * max(1, max_i |b_i|)
void expect_close(const NumericVector& a, const NumericVector& b, const numeric& tolerance) {
  ASSERT_EQ(a.size(), b.size());
  numeric scale = 1, worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, GiNaC::abs(b[i]));
    worst = std::max(worst, GiNaC::abs(a[i] - b[i]));
  }
  EXPECT_TRUE(worst <= tolerance * scale) << "difference " << worst << " at scale " << scale;
}

// ---- a pendulum in its angle: M = m l^2, the bob strikes the wall x = d ----------------------

// bob at l (sin th, -cos th); the wall x = d; restitution e
Model pendulum(const numeric& e) {
  V2Model b("pendulum_angle");
  const auto th = b.coordinate("th");
  const auto m = b.parameter("m", 3), l = b.parameter("l", 2), d = b.parameter("d", 1);
  b.model.mass_matrix = {{m * l * l}};
  b.contact("wall", d - l * GiNaC::sin(th), e);
  return b.model;
}

// at th = 0 everything is rational: thdot' = -e thdot, exactly; T = 1/2 m l^2 thdot^2
TEST(ReferenceMassMatrix, PendulumInItsAngleExact) {
  for (const numeric& e : {numeric(1), numeric(1, 2), numeric(0)}) {
    const Model model = pendulum(e);
    const auto ref = impactgen::reference_impact(model, 0, state_of(model, {0}, {5}), kDigits);
    ASSERT_EQ(ref.status, ImpactStatus::ok);
    EXPECT_TRUE(ref.exact);
    EXPECT_EQ(ref.velocities_after, NumericVector{-e * 5});
    EXPECT_EQ(ref.kinetic_energy_before, numeric(3 * 4 * 25, 2));
    EXPECT_EQ(ref.kinetic_energy_after, numeric(3 * 4 * 25, 2) * e * e);
    EXPECT_EQ(ref.mass_matrix, NumericMatrix{{12}});
    EXPECT_TRUE(ref.masses.empty());  // v2: no per-coordinate masses
    // b = -l cos th = -2, gamma0 = -10; M dv + mu b = 0, b dv = 10 (1 + e): mu = -30 (1 + e)
    EXPECT_EQ(ref.mu, -30 * (1 + e));
  }
}

// at th = 1/2 the gradient -l cos(1/2) is transcendental: still thdot' = -e thdot
TEST(ReferenceMassMatrix, PendulumInItsAngleTranscendental) {
  const Model model = pendulum(numeric(1, 2));
  const auto ref =
      impactgen::reference_impact(model, 0, state_of(model, {numeric(1, 2)}, {5}), kDigits);
  ASSERT_EQ(ref.status, ImpactStatus::ok);
  EXPECT_FALSE(ref.exact);
  expect_close(ref.velocities_after, {numeric(-5, 2)}, kTolerance);
}

// ---- a uniform rod hitting the floor -----------------------------------------------------------

// centre (x, y), angle th from the horizontal; the lower end y - l/2 sin(th) strikes the floor
Model falling_rod(const numeric& e) {
  V2Model b("rod_floor");
  const auto x = b.coordinate("x"), y = b.coordinate("y"), th = b.coordinate("th");
  const auto m = b.parameter("m", 2), l = b.parameter("l", 3);
  (void)x;
  b.model.mass_matrix = {{m, 0, 0}, {0, m, 0}, {0, 0, m * l * l / 12}};
  b.contact("floor", y - l / 2 * GiNaC::sin(th), e);
  return b.model;
}

// Closed form (impulse P up at the end r = -l/2 (cos th, sin th) from the centre, I = m l^2/12):
// m (vy' + V) = P, I w' = -(l/2) cos(th) P, and the end's normal velocity vy' - (l/2) cos(th) w'
// becomes e V: P = (1 + e) m V / (1 + 3 cos^2 th); vx' = 0, vy' = -V + P / m,
// w' = -6 cos(th) P / (m l).
NumericVector rod_closed_form(const ex& th, const numeric& V, const numeric& e) {
  const ex c = GiNaC::cos(th), m = 2, l = 3;
  const ex P = (1 + e) * m * V / (1 + 3 * c * c);
  return {0, value70(-V + P / m), value70(-6 * c * P / (m * l))};
}

// the rod at rest in rotation, centre falling with speed V = 4: elastic and plastic
TEST(ReferenceMassMatrix, UniformRodHitsTheFloor) {
  const numeric V = 4;
  for (const numeric& e : {numeric(1), numeric(0)}) {
    SCOPED_TRACE(e);
    const Model model = falling_rod(e);
    // horizontal (th = 0): rational, exact; P = (1 + e) m V / 4
    auto ref = impactgen::reference_impact(model, 0, state_of(model, {0, 0, 0}, {0, -V, 0}));
    ASSERT_EQ(ref.status, ImpactStatus::ok);
    EXPECT_TRUE(ref.exact);
    EXPECT_EQ(ref.velocities_after, rod_closed_form(0, V, e));
    EXPECT_EQ(ref.normal_velocity_after, e * V);
    // tilted (th = 1/2, cos transcendental), the centre at the height that closes the gap
    const numeric th = numeric(1, 2);
    ref = impactgen::reference_impact(
        model, 0, state_of(model, {1, value70(GiNaC::sin(th) * 3 / 2), th}, {0, -V, 0}), kDigits);
    ASSERT_EQ(ref.status, ImpactStatus::ok);
    EXPECT_FALSE(ref.exact);
    expect_close(ref.velocities_after, rod_closed_form(th, V, e), kTolerance);
    // elastic: T is conserved; plastic: the end stops
    if (e == 1)
      EXPECT_TRUE(GiNaC::abs(ref.kinetic_energy_after - 16) <= kTolerance * 16);
    else
      EXPECT_TRUE(GiNaC::abs(ref.normal_velocity_after) <= kTolerance * V);
  }
}

// ---- a double pendulum in its two angles against the Cartesian v1 model ------------------------

// models/double_pendulum_wall.toml in both formats (hand_v2_models.hpp); the kinematics
// x1 = l1 sin th1, y1 = -l1 cos th1, x2 = x1 + l2 sin th2, y2 = y1 - l2 cos th2
struct DoublePendulum {
  Model v2 = impactgen_test::double_pendulum_in_angles();
  Model v1 = impactgen_test::load_example_model("double_pendulum_wall");
  std::vector<ex> cartesian;  // (x1, y1, x2, y2) in th1, th2 and the v1 parameters' values
  GiNaC::realsymbol th1, th2;

  DoublePendulum() {
    th1 = v2.coordinates[0].position;
    th2 = v2.coordinates[1].position;
    const ex x1 = GiNaC::sin(th1), y1 = -GiNaC::cos(th1);  // l1 = 1, l2 = 2
    cartesian = {x1, y1, x1 + 2 * GiNaC::sin(th2), y1 - 2 * GiNaC::cos(th2)};
  }
  // the v1 state of (q, qdot): positions and v_cart = J(q) qdot at 70 digits
  ExactState v1_state(const NumericVector& q, const NumericVector& qdot) const {
    const GiNaC::exmap at{{th1, q[0]}, {th2, q[1]}};
    NumericVector x, v;
    for (const ex& c : cartesian) {
      x.push_back(value70(c.subs(at)));
      v.push_back(value70((c.diff(th1) * qdot[0] + c.diff(th2) * qdot[1]).subs(at)));
    }
    return state_of(v1, x, v);
  }
  // J(q) qdot at 70 digits
  NumericVector cartesian_velocity(const NumericVector& q, const NumericVector& qdot) const {
    return v1_state(q, qdot).velocities;
  }
};

// compares the v2 impact at (q, qdot) with the v1 impact of the same motion
void expect_same_impact(const DoublePendulum& p, const NumericVector& q, const NumericVector& qdot,
                        bool exact) {
  const auto v2 = impactgen::reference_impact(p.v2, 0, state_of(p.v2, q, qdot), kDigits);
  const auto v1 = impactgen::reference_impact(p.v1, 0, p.v1_state(q, qdot), kDigits);
  ASSERT_EQ(v2.status, ImpactStatus::ok);
  ASSERT_EQ(v1.status, ImpactStatus::ok);
  EXPECT_EQ(v2.exact, exact);
  const numeric tolerance = exact ? numeric(0) : kTolerance;
  expect_close(p.cartesian_velocity(q, v2.velocities_after), v1.velocities_after, tolerance);
  expect_close({v2.mu, v2.kinetic_energy_before, v2.kinetic_energy_after},
               {v1.mu, v1.kinetic_energy_before, v1.kinetic_energy_after}, tolerance);
  // the same through the two-phase law (its release solves with the full M)
  const auto m2 = impactgen::reference_multi_impact(p.v2, {0}, state_of(p.v2, q, qdot), kDigits);
  const auto m1 = impactgen::reference_multi_impact(p.v1, {0}, p.v1_state(q, qdot), kDigits);
  ASSERT_EQ(m2.status, ImpactStatus::ok);
  ASSERT_EQ(m1.status, ImpactStatus::ok);
  expect_close(p.cartesian_velocity(q, m2.velocities_after), m1.velocities_after, tolerance);
  expect_close(p.cartesian_velocity(q, m2.velocities_inelastic), m1.velocities_inelastic,
               tolerance);
  expect_close(m2.lambda_total, m1.lambda_total, tolerance);
}

// hanging straight down (th1 = th2 = 0) every value is rational: the same impact exactly
TEST(ReferenceMassMatrix, DoublePendulumMatchesCartesianExactly) {
  const DoublePendulum p;
  expect_same_impact(p, {0, 0}, {3, numeric(-1, 2)}, true);
  // M(0) = [[(m1 + m2) l1^2, m2 l1 l2], [m2 l1 l2, m2 l2^2]]
  const auto ref = impactgen::reference_impact(p.v2, 0, state_of(p.v2, {0, 0}, {3, 1}), kDigits);
  EXPECT_EQ(ref.mass_matrix, (NumericMatrix{{4, 6}, {6, 12}}));
  EXPECT_TRUE(ref.masses.empty());
}

// at th1 = 1/3, th2 = 2/5 (cos(th1 - th2) transcendental): the same impact to 10^-40
TEST(ReferenceMassMatrix, DoublePendulumMatchesCartesianAt50Digits) {
  const DoublePendulum p;
  expect_same_impact(p, {numeric(1, 3), numeric(2, 5)}, {2, numeric(3, 2)}, false);
  expect_same_impact(p, {numeric(-1, 4), numeric(7, 10)}, {numeric(1, 2), 1}, false);
}

// v1 models keep their per-coordinate masses and get M = diag(m)
TEST(ReferenceMassMatrix, V1ModelsKeepTheirMasses) {
  const DoublePendulum p;
  const auto ref =
      impactgen::reference_impact(p.v1, 0, state_of(p.v1, {0, -1, 0, -3}, {1, 0, 2, 0}), kDigits);
  ASSERT_EQ(ref.status, ImpactStatus::ok);
  EXPECT_EQ(ref.masses, (NumericVector{1, 1, 3, 3}));
  EXPECT_EQ(ref.mass_matrix,
            (NumericMatrix{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 3, 0}, {0, 0, 0, 3}}));
  EXPECT_TRUE(ref.reason.empty());
}

// ---- a singular or indefinite M ----------------------------------------------------------------

// singular and indefinite M: degenerate, with the reason, for one contact and the two-phase law
TEST(ReferenceMassMatrix, SingularOrIndefiniteMassMatrixIsDegenerate) {
  for (const Model& model : {two_coordinates(1, 1, 1), two_coordinates(1, 2, 1),
                             two_coordinates(-1, 0, 1), two_coordinates(0, 0, 0)}) {
    const ExactState s = state_of(model, {0, 0}, {-1, 0});
    const auto one = impactgen::reference_impact(model, 0, s, kDigits);
    EXPECT_EQ(one.status, ImpactStatus::degenerate);
    EXPECT_EQ(one.reason, impactgen::kMassMatrixNotPositiveDefinite);
    const auto multi = impactgen::reference_multi_impact(model, {0}, s, kDigits);
    EXPECT_EQ(multi.status, ImpactStatus::degenerate);
    EXPECT_EQ(multi.reason, impactgen::kMassMatrixNotPositiveDefinite);
  }
  // positive definite: not degenerate (the test above can fail)
  const Model good = two_coordinates(2, 1, 1);
  EXPECT_EQ(impactgen::reference_impact(good, 0, state_of(good, {0, 0}, {-1, 0})).status,
            ImpactStatus::ok);
}

// M = diag(1, 0) with q2 held by a constraint: the KKT matrix is regular, M is not
TEST(ReferenceMassMatrix, SingularMassBlockIsDegenerateEvenWhenTheKktSolves) {
  V2Model m("held");
  const auto q1 = m.coordinate("q1"), q2 = m.coordinate("q2");
  m.model.mass_matrix = {{1, 0}, {0, 0}};
  m.constraint("hold", q2);
  m.contact("floor", q1);
  const auto ref = impactgen::reference_impact(m.model, 0, state_of(m.model, {0, 0}, {-1, 0}));
  EXPECT_EQ(ref.status, ImpactStatus::degenerate);
}

// M(q) = m q^2 is singular at q = 0 only
TEST(ReferenceMassMatrix, MassMatrixSingularAtTheStateOnly) {
  V2Model m("radial");
  const auto q = m.coordinate("q");
  const auto mass = m.parameter("m", 2);
  m.model.mass_matrix = {{mass * q * q}};
  m.contact("wall", 1 - q);
  EXPECT_EQ(impactgen::reference_impact(m.model, 0, state_of(m.model, {0}, {1})).status,
            ImpactStatus::degenerate);
  const auto ref = impactgen::reference_impact(m.model, 0, state_of(m.model, {1}, {1}));
  EXPECT_EQ(ref.status, ImpactStatus::ok);
  EXPECT_EQ(ref.velocities_after, NumericVector{-1});
}

// ---- v2 states ----------------------------------------------------------------------------------

// keyed by the generalized coordinates, exact decimals and fractions
TEST(ReferenceMassMatrix, V2StateIsKeyedByTheGeneralizedCoordinates) {
  const DoublePendulum p;
  std::string error;
  const auto state = impactgen::read_state(
      R"({"positions": {"th1": "1/3", "th2": "0.4"}, "velocities": {"th1": 2, "th2": "-3/2"},
          "parameters": {"m2": "5/2"}})",
      p.v2, error);
  ASSERT_TRUE(state) << error;
  EXPECT_EQ(state->positions, (NumericVector{numeric(1, 3), numeric(2, 5)}));
  EXPECT_EQ(state->velocities, (NumericVector{2, numeric(-3, 2)}));
  EXPECT_EQ(state->parameters[1], numeric(5, 2));
  EXPECT_FALSE(impactgen::read_state(
      R"({"positions": {"x1": 0, "y1": 0}, "velocities": {"th1": 0, "th2": 0}})", p.v2, error));
  EXPECT_NE(error.find("x1"), std::string::npos) << error;
}

// a body's mass must be positive, as a point's
TEST(ReferenceMassMatrix, V2BodyMassMustBePositive) {
  Model model = falling_rod(1);
  impactgen::Body rod;
  rod.name = "rod";
  rod.mass = model.parameters[0].symbol;
  model.bodies.push_back(rod);
  std::string error;
  EXPECT_TRUE(impactgen::read_state(
      R"({"positions": {"x": 0, "y": 0, "th": 0}, "velocities": {"x": 0, "y": 0, "th": 0}})", model,
      error))
      << error;
  EXPECT_FALSE(impactgen::read_state(
      R"({"positions": {"x": 0, "y": 0, "th": 0}, "velocities": {"x": 0, "y": 0, "th": 0},
          "parameters": {"m": 0}})",
      model, error));
  EXPECT_NE(error.find("body 'rod'"), std::string::npos) << error;
}

}  // namespace
