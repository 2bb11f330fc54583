// @file test_generic_impact.cpp: tests of generic_impact, two_phase_impact and kkt_impact.
// Long on purpose (~780 lines): three routines of one law (generic, two-phase, KKT) held against
// each other over the same scenes and random states, which they share.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "fixture.hpp"
#include "impactgen/generic_impact.hpp"
#include "impactgen/impact_checks.hpp"

namespace impactgen {
namespace {

using impactgen_test::rows;
using impactgen_test::vec;

template <typename S>
using VecX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <typename S>
using MatX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

// ---------------------------------------------------------------------------------------------
// Exact scenes. Every expected value below was derived by hand from the scene's numbers (the
// derivation is sketched in each comment) and cross-checked in exact rational arithmetic; the
// inputs are rounded to the working precision, so results carry an error ~ kappa eps with
// kappa = cond(J) / sin(angle between M^-1/2 b and range(J^T)), computed by hand per scene.

template <typename S>
struct Scene {
  std::string name;
  MatX<S> G;
  VecX<S> b, m, v0;
  S offset = S(0);
  VecX<S> v;          // expected velocities after
  VecX<S> lambda;     // expected bilateral multipliers (paper's sign)
  S mu = S(0);        // expected impulse multiplier
  double cond_j = 1;  // cond(J), J = G M^-1/2, by hand
  double sin2 = 1;    // sin^2 of the angle between M^-1/2 b and range(J^T), by hand
  double kappa() const { return cond_j / std::sqrt(sin2); }
};

// ball m = 2 on the floor phi = y: v = (3, 4); M (v - v0) + mu b = 0 -> 2 * 8 + mu = 0.
template <typename S>
Scene<S> ball() {
  Scene<S> s;
  s.name = "ball";
  s.G = MatX<S>(0, 2);
  s.b = vec<S>({0, 1});
  s.m = vec<S>({2, 2});
  s.v0 = vec<S>({3, -4});
  s.v = vec<S>({3, 4});
  s.lambda = VecX<S>(0);
  s.mu = S(-16);
  return s;
}

// ball on a floor rising at speed 1: phi = y - t, offset -1, gamma0 = -4 - 1 = -5, after
// v_y - 1 = 5 -> v = (3, 6); 2 * 10 + mu = 0 -> mu = -20.
template <typename S>
Scene<S> rising_floor() {
  Scene<S> s = ball<S>();
  s.name = "rising_floor";
  s.offset = S(-1);
  s.v = vec<S>({3, 6});
  s.mu = S(-20);
  return s;
}

// pendulum bob m = 2 at (3/5, -4/5), f = x^2 + y^2 - 1: G = (6/5, -8/5);
// phi = -12x/13 + 5y/13 + 56/65: b = (-12/13, 5/13); v0 = (4, 3) tangent. The 1-D tangent
// space gives v = -v0; sum m R^2 = 2 (tangential part of b / 2)^2 with b.t = -33/65 (t the unit
// tangent (4, 3)/5): R = (33/130) t, sum m R^2 = 2 (33/130)^2, mu = 2 (-33/13) / that =
// -1300/33; lambda = -mu a^-1 G M^-1 b = (1300/33) (1/2 * 4)^-1 (1/2)(-72/65 - 40/65)
// = -560/33. cos of the angle between G and b: -56/65, so sin = 33/65.
template <typename S>
Scene<S> pendulum() {
  Scene<S> s;
  s.name = "pendulum";
  s.G = rows<S>(2, {{S(6) / 5, S(-8) / 5}});
  s.b = vec<S>({S(-12) / 13, S(5) / 13});
  s.m = vec<S>({2, 2});
  s.v0 = vec<S>({4, 3});
  s.v = vec<S>({-4, -3});
  s.lambda = vec<S>({S(-560) / 33});
  s.mu = S(-1300) / 33;
  s.sin2 = (33.0 / 65) * (33.0 / 65);
  return s;
}

// dumbbell: q = (x1, y1, x2, y2), m = (1, 1, 3, 3), P1 = (0, 0), P2 = (4/5, 3/5), f = |P2 -
// P1|^2 - 1: G = (-8/5, -6/5, 8/5, 6/5); phi = y1: b = (0, 1, 0, 0); v0 = (1, -2, 2/5, -6/5).
// Solving M dv + G^T lambda + mu b = 0, G dv = 0, dv_2 = 4 gives v = (-71/73, 2, 386/365,
// -258/365), mu = -400/73, lambda = -90/73. J = G M^-1/2: |J|^2 = 16/3, J.c = -6/5, so
// cos^2 = 27/100.
template <typename S>
Scene<S> dumbbell() {
  Scene<S> s;
  s.name = "dumbbell";
  s.G = rows<S>(4, {{S(-8) / 5, S(-6) / 5, S(8) / 5, S(6) / 5}});
  s.b = vec<S>({0, 1, 0, 0});
  s.m = vec<S>({1, 1, 3, 3});
  s.v0 = vec<S>({1, -2, S(2) / 5, S(-6) / 5});
  s.v = vec<S>({S(-71) / 73, 2, S(386) / 365, S(-258) / 365});
  s.lambda = vec<S>({S(-90) / 73});
  s.mu = S(-400) / 73;
  s.cond_j = 1;
  s.sin2 = 0.73;
  return s;
}

// point m = 2 on the sphere |x|^2 = 25 at (3, 0, 4): G = (6, 0, 8); phi = x + 2z - 11:
// b = (1, 0, 2); v0 = (4, 1, -3). v = (-4, 1, 3), mu = -50, lambda = 11
// (a = 50, G M^-1 b = 11, lambda = 50 * 11 / 50). cos^2(G, b) = 22^2 / (100 * 5).
template <typename S>
Scene<S> sphere() {
  Scene<S> s;
  s.name = "sphere";
  s.G = rows<S>(3, {{6, 0, 8}});
  s.b = vec<S>({1, 0, 2});
  s.m = vec<S>({2, 2, 2});
  s.v0 = vec<S>({4, 1, -3});
  s.v = vec<S>({-4, 1, 3});
  s.lambda = vec<S>({11});
  s.mu = S(-50);
  s.sin2 = 1.0 - 484.0 / 500.0;
  return s;
}

// the same point also held on the plane y = 0 (a circle): G = [(6, 0, 8); (0, 1, 0)],
// v0 = (4, 0, -3) spans the 1-D tangent space, so v = -v0 = (-4, 0, 3); R = (4, 0, -3)/25,
// sum m R^2 = 2/25, mu = -50; lambda = -mu a^-1 G M^-1 b with a = diag(50, 1/2),
// G M^-1 b = (11, 0): lambda = (11, 0). cond(J) = 10; sin^2 = (b.t)^2 / |b|^2 = (4/25) / 5.
template <typename S>
Scene<S> circle() {
  Scene<S> s;
  s.name = "circle";
  s.G = rows<S>(3, {{6, 0, 8}, {0, 1, 0}});
  s.b = vec<S>({1, 0, 2});
  s.m = vec<S>({2, 2, 2});
  s.v0 = vec<S>({4, 0, -3});
  s.v = vec<S>({-4, 0, 3});
  s.lambda = vec<S>({11, 0});
  s.mu = S(-50);
  s.cond_j = 10;
  s.sin2 = 4.0 / 125.0;
  return s;
}

// two sliders, q = (x, y, z, w), m = 2 each, constraints x + y = 0 and z = w; phi with
// b = (1, 0, 1, 0); v0 = (1, -1, -3, -3), gamma0 = -2. Tangential part of b:
// b_t = (1/2, -1/2, 1/2, 1/2), |b_t|^2 = 1, so v = v0 - 2 (b_t.v0 / |b_t|^2) b_t = v0 + 4 b_t
// = (3, -3, -1, -1); R = -b_t / 2, sum m R^2 = 1/2, mu = -8; a = I, G M^-1 b = (1/2, 1/2),
// lambda = (4, 4). cond(J) = 1, sin^2 = |b_t|^2 / |b|^2 = 1/2.
template <typename S>
Scene<S> sliders() {
  Scene<S> s;
  s.name = "sliders";
  s.G = rows<S>(4, {{1, 1, 0, 0}, {0, 0, 1, -1}});
  s.b = vec<S>({1, 0, 1, 0});
  s.m = vec<S>({2, 2, 2, 2});
  s.v0 = vec<S>({1, -1, -3, -3});
  s.v = vec<S>({3, -3, -1, -1});
  s.lambda = vec<S>({4, 4});
  s.mu = S(-8);
  s.sin2 = 0.5;
  return s;
}

template <typename S>
std::vector<Scene<S>> all_scenes() {
  return {ball<S>(),   rising_floor<S>(), pendulum<S>(), dumbbell<S>(),
          sphere<S>(), circle<S>(),       sliders<S>()};
}

// Scene tolerance: kSceneUlps * kappa * eps relative to the size of each expected quantity.
// Measured errors are below 4 kappa eps; 16 leaves room for other compilers and flags.
constexpr double kSceneUlps = 16;

template <typename S>
S scene_tol(const Scene<S>& s) {
  return S(kSceneUlps * s.kappa()) * std::numeric_limits<S>::epsilon();
}

template <typename S>
S max_abs(const VecX<S>& x) {
  return x.size() == 0 ? S(0) : x.cwiseAbs().maxCoeff();
}

// expects (v, lambda, mu, b.v + off) to match the scene's hand values
template <typename S>
void expect_scene(const Scene<S>& s, const VecX<S>& v, const VecX<S>& lambda, S mu, S normal_after,
                  const std::string& label) {
  SCOPED_TRACE(s.name + " / " + label);
  const S tol = scene_tol(s);
  ASSERT_EQ(v.size(), s.v.size());
  ASSERT_EQ(lambda.size(), s.lambda.size());
  EXPECT_LE(max_abs<S>(v - s.v), tol * max_abs(s.v)) << "v = " << v.transpose();
  EXPECT_LE(std::abs(mu - s.mu), tol * std::abs(s.mu)) << "mu = " << mu;
  if (s.lambda.size() > 0) {
    EXPECT_LE(max_abs<S>(lambda - s.lambda), tol * max_abs(s.lambda))
        << "lambda = " << lambda.transpose();
  }
  const S gamma0 = s.b.dot(s.v0) + s.offset;
  EXPECT_LE(std::abs(normal_after + gamma0), tol * s.b.norm() * (s.v0.norm() + s.v.norm()));
}

template <typename S>
class SceneTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(SceneTest, Scalars);

TYPED_TEST(SceneTest, GenericImpactMatchesHandValues) {
  using S = TypeParam;
  for (const Scene<S>& s : all_scenes<S>()) {
    const auto r = generic_impact(s.G, s.b, s.m, s.v0, s.offset);
    ASSERT_EQ(r.status, ImpactStatus::ok) << s.name;
    expect_scene(s, r.velocities_after, r.multipliers, r.mu, r.normal_velocity_after, "qr");
    EXPECT_EQ(r.normal_velocity_before, s.b.dot(s.v0) + s.offset);
    // the reported conditioning agrees with the hand values (cond_j is an estimate within a
    // factor sqrt(k) for the pivoted QR; tangent_ratio is exact up to rounding)
    EXPECT_GE(double(r.cond_j), s.cond_j / std::sqrt(double(s.G.rows()) + 1) * (1 - 1e-5));
    EXPECT_LE(double(r.cond_j), s.cond_j * std::sqrt(double(s.G.rows()) + 1) * (1 + 1e-5));
    EXPECT_NEAR(double(r.tangent_ratio), s.sin2, 1e-5 * s.sin2 + 64 * double(scene_tol(s)));
  }
}

TYPED_TEST(SceneTest, TwoPhaseWithUnitRestitutionMatchesHandValues) {
  using S = TypeParam;
  for (const Scene<S>& s : all_scenes<S>()) {
    const auto r = two_phase_impact(s.G, s.b, s.m, s.v0, S(1), s.offset);
    ASSERT_EQ(r.status, ImpactStatus::ok) << s.name;
    expect_scene(s, r.velocities_after, r.multipliers, r.mu, r.normal_velocity_after, "two-phase");
    // phase 1 ends half way (Section 2: v - v0 = 2 (u - v0)) with b.u + off = 0
    const VecX<S> u = (s.v0 + s.v) / S(2);
    const S tol = scene_tol(s);
    EXPECT_LE(max_abs<S>(r.velocities_inelastic - u), tol * max_abs(s.v)) << s.name;
    EXPECT_LE(std::abs(r.normal_velocity_inelastic), tol * s.b.norm() * s.v0.norm()) << s.name;
    EXPECT_LE(std::abs(r.phase1_mu - s.mu / 2), tol * std::abs(s.mu)) << s.name;
    EXPECT_EQ(r.restitution, S(1));
  }
}

TYPED_TEST(SceneTest, KktImpactMatchesHandValues) {
  using S = TypeParam;
  for (const Scene<S>& s : all_scenes<S>()) {
    const auto r = kkt_impact(s.G, s.b, s.m, s.v0, s.offset);
    ASSERT_EQ(r.status, ImpactStatus::ok) << s.name;
    expect_scene(s, r.velocities_after, r.multipliers, r.mu, r.normal_velocity_after, "kkt");
    EXPECT_NEAR(double(r.tangent_ratio), s.sin2, 1e-5 * s.sin2 + 64 * double(scene_tol(s)));
  }
}

// runs the three routines on fixed-size copies of the scene
template <int N, int K, typename S>
void expect_fixed(const Scene<S>& s) {
  const Eigen::Matrix<S, K, N> G = s.G;
  const Eigen::Matrix<S, N, 1> b = s.b, m = s.m, v0 = s.v0;
  const GenericImpact<S, N, K> qr = generic_impact(G, b, m, v0, s.offset);
  ASSERT_EQ(qr.status, ImpactStatus::ok) << s.name;
  expect_scene<S>(s, qr.velocities_after, qr.multipliers, qr.mu, qr.normal_velocity_after,
                  "fixed qr");
  const TwoPhaseImpact<S, N, K> tp = two_phase_impact(G, b, m, v0, S(1), s.offset);
  ASSERT_EQ(tp.status, ImpactStatus::ok) << s.name;
  expect_scene<S>(s, tp.velocities_after, tp.multipliers, tp.mu, tp.normal_velocity_after,
                  "fixed two-phase");
  const GenericImpact<S, N, K> kkt = kkt_impact(G, b, m, v0, s.offset);
  ASSERT_EQ(kkt.status, ImpactStatus::ok) << s.name;
  expect_scene<S>(s, kkt.velocities_after, kkt.multipliers, kkt.mu, kkt.normal_velocity_after,
                  "fixed kkt");
}

// Every fixed-size instantiation costs seconds of compile time, so all scenes run fixed in
// double, and float and long double run the two scenes with k = 0 and k = 2.
TEST(FixedSizes, AllScenesInDouble) {
  expect_fixed<2, 0>(ball<double>());
  expect_fixed<2, 0>(rising_floor<double>());
  expect_fixed<2, 1>(pendulum<double>());
  expect_fixed<4, 1>(dumbbell<double>());
  expect_fixed<3, 1>(sphere<double>());
  expect_fixed<3, 2>(circle<double>());
  expect_fixed<4, 2>(sliders<double>());
}

TEST(FixedSizes, FloatAndLongDouble) {
  expect_fixed<2, 0>(ball<float>());
  expect_fixed<4, 2>(sliders<float>());
  expect_fixed<2, 0>(ball<long double>());
  expect_fixed<4, 2>(sliders<long double>());
}

TYPED_TEST(SceneTest, ChecksPassOnScenes) {
  using S = TypeParam;
  for (const Scene<S>& s : all_scenes<S>()) {
    SCOPED_TRACE(s.name);
    const auto r = generic_impact(s.G, s.b, s.m, s.v0, s.offset);
    ASSERT_EQ(r.status, ImpactStatus::ok);
    const S tol = scene_tol(s);
    const VecX<S> v = r.velocities_after;
    EXPECT_LE(normal_reversal_residual<S>(s.b, s.v0, v, s.offset), tol);
    EXPECT_LE(bilateral_velocity_residual<S>(s.G, s.v0, v), tol);
    EXPECT_LE(bilateral_velocity_residual<S>(s.G, s.m, s.v0, v), tol);
    EXPECT_LE(kkt_residual<S>(s.G, s.b, s.m, s.v0, v, r.multipliers, r.mu), tol);
    if (s.offset == S(0)) {  // scleronomic: energy conserved
      EXPECT_LE(energy_residual<S>(s.m, s.v0, v), tol);
    }
  }
}

// restitution e scales the release: v(e) - v0 = (1 + e)/2 (v(1) - v0); e = 0 stops on the
// contact (dumbbell: b.u = u_y1 = 0 with u = (v0 + v)/2 = (1/73, 0, 266/365, -348/365)).
TYPED_TEST(SceneTest, RestitutionScalesTheRelease) {
  using S = TypeParam;
  const Scene<S> s = dumbbell<S>();
  const S tol = scene_tol(s);
  for (S e : {S(0), S(0.25), S(0.5), S(1)}) {
    const auto r = two_phase_impact(s.G, s.b, s.m, s.v0, e);
    ASSERT_EQ(r.status, ImpactStatus::ok);
    const VecX<S> expected = s.v0 + (S(1) + e) / S(2) * (s.v - s.v0);
    EXPECT_LE(max_abs<S>(r.velocities_after - expected), tol * max_abs(s.v)) << "e = " << e;
    EXPECT_LE(std::abs(r.normal_velocity_after - e * S(2)), tol * S(2)) << "e = " << e;
    EXPECT_LE(std::abs(r.mu - (S(1) + e) * s.mu / S(2)), tol * std::abs(s.mu)) << "e = " << e;
  }
  const auto inelastic = two_phase_impact(s.G, s.b, s.m, s.v0, S(0));
  EXPECT_LE(
      max_abs<S>(inelastic.velocities_after - vec<S>({S(1) / 73, 0, S(266) / 365, S(-348) / 365})),
      tol);
}

// ---------------------------------------------------------------------------------------------
// Degenerate and invalid inputs, for the three routines.

using Routine = std::function<GenericImpact<double>(
    const MatX<double>&, const VecX<double>&, const VecX<double>&, const VecX<double>&, double)>;

std::vector<std::pair<std::string, Routine>> routines() {
  return {
      {"qr", [](const auto& G, const auto& b, const auto& m, const auto& v0,
                double off) { return generic_impact(G, b, m, v0, off); }},
      {"two-phase",
       [](const auto& G, const auto& b, const auto& m, const auto& v0, double off) {
         const auto t = two_phase_impact(G, b, m, v0, 1.0, off);
         GenericImpact<double> r;
         r.status = t.status;
         r.velocities_after = t.velocities_after;
         r.multipliers = t.multipliers;
         r.mu = t.mu;
         return r;
       }},
      {"kkt", [](const auto& G, const auto& b, const auto& m, const auto& v0,
                 double off) { return kkt_impact(G, b, m, v0, off); }},
  };
}

// expects status and, for a status other than ok, the "no impact" outputs
void expect_status(const Scene<double>& s, ImpactStatus expected, const std::string& what) {
  for (const auto& [name, routine] : routines()) {
    SCOPED_TRACE(what + " / " + name);
    const auto r = routine(s.G, s.b, s.m, s.v0, s.offset);
    EXPECT_EQ(r.status, expected) << to_string(r.status);
    if (expected == ImpactStatus::non_finite_input) continue;  // outputs not meaningful
    EXPECT_TRUE(r.velocities_after.allFinite());
    EXPECT_TRUE(r.multipliers.allFinite());
    EXPECT_TRUE(std::isfinite(r.mu));
    if (expected != ImpactStatus::ok) {
      EXPECT_EQ(r.velocities_after, s.v0);
      EXPECT_EQ(r.mu, 0.0);
      EXPECT_EQ(r.multipliers, VecX<double>::Zero(s.G.rows()));
    }
  }
}

TEST(Degenerate, DuplicatedBilateralRow) {
  Scene<double> s = dumbbell<double>();
  s.G.conservativeResize(2, 4);
  s.G.row(1) = s.G.row(0);
  expect_status(s, ImpactStatus::degenerate, "duplicate");
  s.G.row(1) = -3.0 * s.G.row(0);  // a multiple of a row (the same constraint)
  expect_status(s, ImpactStatus::degenerate, "multiple");
  Scene<double> c = circle<double>();  // a row that is a combination of the others
  c.G.conservativeResize(3, 3);
  c.G.row(2) = 0.3 * c.G.row(0) - 7.0 * c.G.row(1);
  expect_status(c, ImpactStatus::degenerate, "combination");
  Scene<double> z = sphere<double>();  // a zero row
  z.G.conservativeResize(2, 3);
  z.G.row(1).setZero();
  expect_status(z, ImpactStatus::degenerate, "zero row");
}

TEST(Degenerate, MoreConstraintsThanCoordinates) {
  Scene<double> s = pendulum<double>();
  s.G = rows<double>(2, {{1.2, -1.6}, {1, 0}, {0, 1}});
  expect_status(s, ImpactStatus::degenerate, "k > n");
  EXPECT_EQ(generic_impact(s.G, s.b, s.m, s.v0).cond_j, std::numeric_limits<double>::infinity());
}

TEST(Degenerate, ContactNormalInBilateralSpan) {
  Scene<double> s = sphere<double>();
  s.b = s.G.row(0).transpose();    // b equal to a bilateral row
  s.v0 = vec<double>({-5, 1, 3});  // b.v0 = -6: approaching
  expect_status(s, ImpactStatus::degenerate, "b = G_0");
  Scene<double> c = sliders<double>();
  c.b = 2.0 * c.G.row(0).transpose() - 0.5 * c.G.row(1).transpose();
  c.v0 = vec<double>({-1, 0, 0, 0});  // b.v0 = -2
  expect_status(c, ImpactStatus::degenerate, "b in span(G)");
  Scene<double> zero = ball<double>();
  zero.b.setZero();
  zero.offset = -1;  // approaching only through the offset
  expect_status(zero, ImpactStatus::degenerate, "b = 0");
  const auto r = generic_impact(s.G, s.b, s.m, s.v0);
  EXPECT_LE(r.tangent_ratio, tangent_threshold<double>(3, 1));
}

TEST(Degenerate, NonPositiveMass) {
  for (double bad : {0.0, -1.0, -0.0}) {
    Scene<double> s = dumbbell<double>();
    s.m(2) = bad;
    expect_status(s, ImpactStatus::degenerate, "mass " + std::to_string(bad));
  }
}

TEST(Degenerate, NonFiniteInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {nan, inf, -inf}) {
    const Scene<double> base = dumbbell<double>();
    Scene<double> s = base;
    s.G(0, 1) = bad;
    expect_status(s, ImpactStatus::non_finite_input, "G");
    s = base;
    s.b(3) = bad;
    expect_status(s, ImpactStatus::non_finite_input, "b");
    s = base;
    s.m(0) = bad;
    expect_status(s, ImpactStatus::non_finite_input, "m");
    s = base;
    s.v0(2) = bad;
    expect_status(s, ImpactStatus::non_finite_input, "v0");
    s = base;
    s.offset = bad;
    expect_status(s, ImpactStatus::non_finite_input, "offset");
  }
  const Scene<double> s = dumbbell<double>();
  EXPECT_EQ(two_phase_impact(s.G, s.b, s.m, s.v0, std::nan("")).status,
            ImpactStatus::non_finite_input);
}

TEST(Degenerate, NotApproachingLeavesVelocities) {
  for (Scene<double> s : all_scenes<double>()) {
    s.v0 = -s.v0;  // reversed: separating, gamma0 > 0
    expect_status(s, ImpactStatus::not_approaching, s.name + " separating");
    const auto r = generic_impact(s.G, s.b, s.m, s.v0);
    EXPECT_GT(r.normal_velocity_before, 0.0);
    EXPECT_EQ(r.normal_velocity_after, r.normal_velocity_before);
  }
  Scene<double> grazing = pendulum<double>();
  grazing.b = vec<double>({0, 1});
  grazing.v0 = vec<double>({1, 0});  // b.v0 = 0 exactly: no impact
  expect_status(grazing, ImpactStatus::not_approaching, "gamma0 = 0");
  Scene<double> receding = rising_floor<double>();
  receding.offset = 5;  // the floor falls away faster than the ball: gamma0 = -4 + 5 > 0
  expect_status(receding, ImpactStatus::not_approaching, "receding floor");
  // not_approaching takes precedence over a degenerate geometry (no impact needs no solve)
  Scene<double> dup = dumbbell<double>();
  dup.G.conservativeResize(2, 4);
  dup.G.row(1) = dup.G.row(0);
  dup.v0 = -dup.v0;
  expect_status(dup, ImpactStatus::not_approaching, "separating, redundant");
}

TEST(Degenerate, NoBilateralConstraints) {
  // k = 0: the bare reflection v = v0 - 2 (b.v0 / b^T M^-1 b) M^-1 b; with m = (1, 4),
  // b = (1, 1), v0 = (-1, -1): b.v0 = -2, b^T M^-1 b = 5/4, M^-1 b = (1, 1/4),
  // v = (-1, -1) + (16/5) (1, 1/4) = (11/5, -1/5); b.v = 2 and T = T0 = 5/2.
  const MatX<double> G(0, 2);
  const VecX<double> b = vec<double>({1, 1}), m = vec<double>({1, 4}), v0 = vec<double>({-1, -1});
  for (const auto& [name, routine] : routines()) {
    const auto r = routine(G, b, m, v0, 0.0);
    ASSERT_EQ(r.status, ImpactStatus::ok) << name;
    EXPECT_NEAR(r.velocities_after(0), 2.2, 2e-15) << name;
    EXPECT_NEAR(r.velocities_after(1), -0.2, 2e-15) << name;
    EXPECT_NEAR(r.mu, -3.2, 2e-15) << name;
    EXPECT_EQ(r.multipliers.size(), 0) << name;
  }
  const auto r = generic_impact(G, b, m, v0);
  EXPECT_EQ(r.cond_j, 1.0);
  EXPECT_EQ(r.tangent_ratio, 1.0);
}

TEST(Degenerate, InvalidArgumentsThrow) {
  const Scene<double> s = dumbbell<double>();
  const VecX<double> short_v0 = s.v0.head(3);
  EXPECT_THROW(generic_impact(s.G, s.b, s.m, short_v0), std::invalid_argument);
  EXPECT_THROW(kkt_impact(s.G, s.b, s.m, short_v0), std::invalid_argument);
  EXPECT_THROW(two_phase_impact(s.G, s.b, s.m, short_v0), std::invalid_argument);
  const MatX<double> wide_G = MatX<double>::Ones(1, 5);
  EXPECT_THROW(generic_impact(wide_G, s.b, s.m, s.v0), std::invalid_argument);
  EXPECT_THROW(two_phase_impact(s.G, s.b, s.m, s.v0, 1.5), std::invalid_argument);
  EXPECT_THROW(two_phase_impact(s.G, s.b, s.m, s.v0, -0.1), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Random properties. Problems: n in 2..9, k in 0..n-2, masses log-uniform in [1e-3, 1e3],
// G with N(0, 1) entries kept if cond(J) <= 1e3, b N(0, 1) kept if sin^2(b, span) >= 1e-2,
// v0 tangent (G v0 = 0 up to rounding) and approaching with |gamma0| >= 1e-3 |c| |v0|_M.
// Tolerance: kRandomC * cond(J)^2 * n * eps with kRandomC = 1000: the KKT routines err by up to
// ~cond([J^T c])^2 eps, and the sampling allows a factor 1/sin^2 <= 100 over cond(J)^2; the
// remaining factor 10 is margin. The worst ratios observed are printed (at the time of writing
// 0.04 for the agreement of the three routines, 0.006 for the QR path's own residuals).

constexpr double kRandomC = 1000;
constexpr int kTrials = 3000;

struct RandomProblem {
  MatX<double> G;
  VecX<double> b, m, v0;
  double cond_j = 1;
  double tol = 0;
  MatX<double> competitors;  // columns: a basis of {w : G w = 0, b.w = 0}
};

class RandomProblems {
 public:
  explicit RandomProblems(std::uint64_t seed) : rng_(seed) {}

  RandomProblem next() {
    for (;;) {
      RandomProblem p;
      const int n = 2 + int(rng_() % 8);
      const int k = int(rng_() % (n - 1));
      p.m.resize(n);
      for (auto& x : p.m) x = std::pow(10.0, uniform_(rng_));
      p.G.resize(k, n);
      for (auto& x : p.G.reshaped()) x = normal_(rng_);
      p.b.resize(n);
      for (auto& x : p.b) x = normal_(rng_);
      const VecX<double> inv_sqrt_m = p.m.cwiseSqrt().cwiseInverse();
      const MatX<double> J = p.G * inv_sqrt_m.asDiagonal();
      // an independent reference geometry: the SVD of J
      MatX<double> null_j = MatX<double>::Identity(n, n);  // orthonormal basis of null(J)
      if (k > 0) {
        Eigen::JacobiSVD<MatX<double>> svd(J, Eigen::ComputeFullV);
        null_j = svd.matrixV().rightCols(n - k);
        p.cond_j = svd.singularValues()(0) / svd.singularValues()(k - 1);
        if (!(p.cond_j <= 1e3)) continue;
      }
      const VecX<double> c = p.b.cwiseProduct(inv_sqrt_m);
      const VecX<double> t = null_j * (null_j.transpose() * c);
      if (t.squaredNorm() < 1e-2 * c.squaredNorm()) continue;
      VecX<double> z(n - k);
      for (auto& x : z) x = normal_(rng_);
      p.v0 = inv_sqrt_m.cwiseProduct(null_j * z);  // M^1/2 v0 in null(J): G v0 = 0
      double gamma0 = p.b.dot(p.v0);
      if (std::abs(gamma0) < 1e-3 * c.norm() * p.m.cwiseSqrt().cwiseProduct(p.v0).norm()) {
        continue;
      }
      if (gamma0 > 0) p.v0 = -p.v0;
      p.tol = kRandomC * p.cond_j * p.cond_j * n * std::numeric_limits<double>::epsilon();
      MatX<double> gb(n, k + 1);
      gb << p.G.transpose(), p.b;
      Eigen::HouseholderQR<MatX<double>> qr(gb);
      p.competitors = MatX<double>(qr.householderQ()).rightCols(n - k - 1);
      return p;
    }
  }

  double normal() { return normal_(rng_); }

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
  std::uniform_real_distribution<double> uniform_{-3.0, 3.0};
};

double m_norm(const VecX<double>& m, const VecX<double>& w) {
  return std::sqrt((m.array() * w.array().square()).sum());
}

TEST(RandomProperties, ChecksBelowTolerance) {
  RandomProblems problems(20240611);
  double worst = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const RandomProblem p = problems.next();
    const auto r = generic_impact(p.G, p.b, p.m, p.v0);
    ASSERT_EQ(r.status, ImpactStatus::ok) << "trial " << trial;
    const VecX<double> v = r.velocities_after;
    const double residuals[] = {
        normal_reversal_residual(p.b, p.v0, v), bilateral_velocity_residual(p.G, p.m, p.v0, v),
        energy_residual(p.m, p.v0, v), kkt_residual(p.G, p.b, p.m, p.v0, v, r.multipliers, r.mu)};
    for (double res : residuals) {
      EXPECT_LE(res, p.tol) << "trial " << trial;
      worst = std::max(worst, res / p.tol);
    }
    // the Euclidean bilateral check is not invariant to the masses: sqrt(mass ratio) more
    EXPECT_LE(bilateral_velocity_residual(p.G, p.v0, v),
              p.tol * std::sqrt(p.m.maxCoeff() / p.m.minCoeff()))
        << "trial " << trial;
    if (p.G.rows() > 0) {
      EXPECT_LE(r.cond_j, p.cond_j * (1 + 1e-12));                        // a lower estimate ...
      EXPECT_GE(r.cond_j, p.cond_j / std::sqrt(double(p.G.rows())) / 2);  // ... within sqrt(k)
    } else {
      EXPECT_EQ(r.cond_j, 1.0);
    }
  }
  std::cout << "[ info ] worst residual / tolerance: " << worst << "\n";
}

TEST(RandomProperties, TwoPhaseAndKktAgreeWithQr) {
  RandomProblems problems(7);
  double worst = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const RandomProblem p = problems.next();
    const auto qr = generic_impact(p.G, p.b, p.m, p.v0);
    ASSERT_EQ(qr.status, ImpactStatus::ok);
    const auto tp = two_phase_impact(p.G, p.b, p.m, p.v0, 1.0);
    const auto kkt = kkt_impact(p.G, p.b, p.m, p.v0);
    ASSERT_EQ(tp.status, ImpactStatus::ok);
    ASSERT_EQ(kkt.status, ImpactStatus::ok);
    const double v0_norm = m_norm(p.m, p.v0);
    // impulses compared in the kinetic metric: |J^T dlambda| against |mu| |c|
    const MatX<double> J = p.G * p.m.cwiseSqrt().cwiseInverse().asDiagonal();
    const double impulse = std::abs(qr.mu) * p.b.cwiseQuotient(p.m.cwiseSqrt()).norm();
    for (const auto& [v, lambda, mu] :
         {std::tuple{tp.velocities_after, tp.multipliers, tp.mu},
          std::tuple{kkt.velocities_after, kkt.multipliers, kkt.mu}}) {
      const double dv = m_norm(p.m, v - qr.velocities_after) / v0_norm;
      const double dmu = std::abs(mu - qr.mu) / std::abs(qr.mu);
      const double dl = (J.transpose() * (lambda - qr.multipliers)).norm() / impulse;
      EXPECT_LE(dv, p.tol) << "trial " << trial;
      EXPECT_LE(dmu, p.tol) << "trial " << trial;
      EXPECT_LE(dl, p.tol) << "trial " << trial;
      worst = std::max({worst, dv / p.tol, dmu / p.tol, dl / p.tol});
    }
  }
  std::cout << "[ info ] worst disagreement / tolerance: " << worst << "\n";
}

TEST(RandomProperties, InelasticPhaseStopsOnTheContact) {
  RandomProblems problems(99);
  for (int trial = 0; trial < kTrials; ++trial) {
    const RandomProblem p = problems.next();
    const auto r = two_phase_impact(p.G, p.b, p.m, p.v0, 0.0);
    ASSERT_EQ(r.status, ImpactStatus::ok);
    const VecX<double> u = r.velocities_inelastic;
    EXPECT_EQ(r.velocities_after, u);  // e = 0: nothing is released
    EXPECT_LE(std::abs(p.b.dot(u)), p.tol * p.b.norm() * p.v0.norm()) << "trial " << trial;
    EXPECT_LE(bilateral_velocity_residual(p.G, p.m, p.v0, u), p.tol) << "trial " << trial;
    EXPECT_LT(kinetic_energy(p.m, u), kinetic_energy(p.m, p.v0)) << "trial " << trial;
    // the kinetic energy lost is the energy of the velocity jump: T0 - T(u) = D(u)
    const double lost = kinetic_energy(p.m, p.v0) - kinetic_energy(p.m, u);
    const double jump = kinetic_energy(p.m, VecX<double>(u - p.v0));
    EXPECT_NEAR(lost, jump, p.tol * kinetic_energy(p.m, p.v0)) << "trial " << trial;
  }
}

TEST(RandomProperties, MinimumPropertyAgainstAdmissibleCompetitors) {
  RandomProblems problems(12345);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  int strict = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const RandomProblem p = problems.next();
    const auto r = generic_impact(p.G, p.b, p.m, p.v0);
    ASSERT_EQ(r.status, ImpactStatus::ok);
    const VecX<double> v = r.velocities_after;
    const double scale = (v - p.v0).norm();
    const Eigen::Index dim = p.competitors.cols();
    if (dim == 0) continue;  // k = n - 1... not generated (k <= n - 2), kept for safety
    for (double size : {1e-8, 1e-4, 1e-2, 1.0}) {
      VecX<double> z(dim);
      for (auto& x : z) x = normal(rng);
      const VecX<double> w = size * scale * (p.competitors * z).normalized();
      for (double sign : {1.0, -1.0}) {
        const VecX<double> v_star = v + sign * w;
        double violation = -1;
        const double gap = minimum_property_gap(p.G, p.b, p.m, p.v0, v, v_star, 0.0, &violation);
        EXPECT_LE(violation, p.tol) << "trial " << trial;  // the competitor is admissible
        EXPECT_GE(gap, -p.tol) << "trial " << trial << " size " << size;
        if (size >= 1e-2) {
          EXPECT_GT(gap, 0.0) << "trial " << trial << " size " << size;  // a strict minimum
          ++strict;
        }
      }
    }
  }
  EXPECT_GT(strict, kTrials);  // most problems have competitors
}

// Backward stability: on nearly redundant constraints (cond(J) = 1e4 .. 1e8) the QR path in
// double stays within kStableC * cond(J) * n * eps of a long double reference computed from
// the same (exactly converted) inputs, an error linear in cond(J), not quadratic. The long
// double reference errs by ~cond(J) * 1e-19, negligible here.
TEST(RandomProperties, QrErrorIsLinearInCondJ) {
  constexpr double kStableC = 10;
  std::mt19937_64 rng(31);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-3.0, 3.0);
  double worst = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const int n = 4 + int(rng() % 6);
    const int k = 2 + int(rng() % (n - 3));
    const double target = std::pow(10.0, 4 + 4 * (trial % 5) / 4.0);
    VecX<double> m(n);
    for (auto& x : m) x = std::pow(10.0, uniform(rng));
    // G = U S V^T M^1/2 with singular values of J log-spaced from 1 to 1/target
    MatX<double> a(n, n);
    for (auto& x : a.reshaped()) x = normal(rng);
    const Eigen::HouseholderQR<MatX<double>> qa(a);
    const MatX<double> vmat = MatX<double>(qa.householderQ()).leftCols(k);
    MatX<double> bmat(k, k);
    for (auto& x : bmat.reshaped()) x = normal(rng);
    const Eigen::HouseholderQR<MatX<double>> qb(bmat);
    const MatX<double> umat = qb.householderQ();
    VecX<double> s(k);
    for (int i = 0; i < k; ++i) s(i) = std::pow(target, -double(i) / (k - 1));
    const MatX<double> G = umat * s.asDiagonal() * vmat.transpose() * m.cwiseSqrt().asDiagonal();
    VecX<double> b(n);
    for (auto& x : b) x = normal(rng);
    // v0: tangent to the (numerically) admissible set, computed in long double
    const MatX<long double> Gl = G.cast<long double>();
    const VecX<long double> ml = m.cast<long double>();
    const MatX<long double> jt_l = ml.cwiseSqrt().cwiseInverse().asDiagonal() * Gl.transpose();
    const Eigen::HouseholderQR<MatX<long double>> qr_l(jt_l);
    const MatX<long double> null_j = MatX<long double>(qr_l.householderQ()).rightCols(n - k);
    VecX<long double> z(n - k);
    for (auto& x : z) x = normal(rng);
    VecX<double> v0 = (ml.cwiseSqrt().cwiseInverse().cwiseProduct(null_j * z)).cast<double>();
    if (b.dot(v0) > 0) v0 = -v0;
    const auto rd = generic_impact(G, b, m, v0);
    const VecX<long double> bl = b.cast<long double>(), v0l = v0.cast<long double>();
    const auto rl = generic_impact(Gl, bl, ml, v0l);
    ASSERT_EQ(rl.status, ImpactStatus::ok);
    ASSERT_EQ(rd.status, ImpactStatus::ok) << "cond " << target;
    const double cond = double(rl.cond_j);
    const double err =
        m_norm(m, rd.velocities_after - rl.velocities_after.cast<double>()) / m_norm(m, v0);
    // 1/sin of the contact angle also amplifies; measured from the reference
    const double tol = kStableC * cond * n * std::numeric_limits<double>::epsilon() /
                       std::sqrt(double(rl.tangent_ratio));
    EXPECT_LE(err, tol) << "trial " << trial << " cond " << cond;
    worst = std::max(worst, err / tol);
  }
  std::cout << "[ info ] worst error / (C cond n eps / sin): " << worst << "\n";
}

// Finite input never gives NaN, whatever the status (random magnitudes from 1e-150 to 1e150,
// random rank-deficient rows, random signs).
TEST(RandomProperties, FiniteInputNeverGivesNaN) {
  std::mt19937_64 rng(77);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> exponent(-150.0, 150.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + int(rng() % 8);
    const int k = int(rng() % (n + 2));
    const double sg = std::pow(10.0, exponent(rng)), sb = std::pow(10.0, exponent(rng));
    const double sm = std::pow(10.0, exponent(rng)), sv = std::pow(10.0, exponent(rng));
    MatX<double> G(k, n);
    for (auto& x : G.reshaped()) x = sg * normal(rng);
    if (k >= 2 && trial % 3 == 0) G.row(1) = G.row(0);
    VecX<double> b(n), m(n), v0(n);
    for (auto& x : b) x = sb * normal(rng);
    for (auto& x : m) x = sm * std::abs(normal(rng));
    for (auto& x : v0) x = sv * normal(rng);
    if (trial % 5 == 0) m(0) = 0;
    for (const auto& [name, routine] : routines()) {
      const auto r = routine(G, b, m, v0, 0.0);
      EXPECT_TRUE(r.velocities_after.allFinite()) << name << " trial " << trial;
      EXPECT_TRUE(r.multipliers.allFinite()) << name << " trial " << trial;
      EXPECT_FALSE(std::isnan(r.mu)) << name << " trial " << trial;
    }
    const auto r = generic_impact(G, b, m, v0);
    EXPECT_FALSE(std::isnan(r.cond_j) || std::isnan(r.tangent_ratio) ||
                 std::isnan(r.normal_velocity_after))
        << "trial " << trial;
  }
}

}  // namespace
}  // namespace impactgen
