// @file test_v2_equivalence.cpp: format v2 (generalized coordinates, M(q)) against format v1
// (issue 12): the same system written both ways gives the same impact. The compass gait in leg
// angles (models/compass_gait_angles.toml) against models/compass_gait.toml, the double pendulum in
// joint angles (models/double_pendulum_angles.toml) against models/double_pendulum_wall.toml, and
// the rod of models/rod_floor.toml against two point masses with its mass, centre and inertia
// (tests/models/scenes/rod_two_masses.toml). The v2 state is mapped to the v1 one by the
// kinematics (positions p(q), velocities J_p(q) v), and the results are compared as Cartesian
// velocities in the v1 kinetic metric, within the sum of both routines' bounds and the mapping's
// (tests/support/kinetic_metric.hpp states them).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>

#include "compass_gait.hpp"
#include "compass_gait_angles.hpp"
#include "double_pendulum_angles.hpp"
#include "double_pendulum_wall.hpp"
#include "impactgen/impact_types.hpp"
#include "kinetic_metric.hpp"
#include "rod_floor.hpp"
#include "rod_two_masses.hpp"

namespace {

using impactgen::ImpactStatus;
using namespace impactgen_test::kinetic;

// ---------------------------------------------------------------------------------------------
// Compass gait: leg angles (v2) against Cartesian points pinned by constraints (v1).

// compass_gait.toml's coordinates (xh, yh, xs, ys, xw, yw) at the leg angles, and their
// Jacobian with respect to (th_st, th_sw) (compass_gait_angles.toml's positions)
struct CompassCartesian {
  std::array<double, 6> q{};
  Mat jacobian = Mat::Zero(6, 2);
};
CompassCartesian compass_cartesian(double th_st, double th_sw, double l, double a) {
  const double s1 = std::sin(th_st), c1 = std::cos(th_st);
  const double s2 = std::sin(th_sw), c2 = std::cos(th_sw);
  CompassCartesian k;
  k.q = {-l * s1, l * c1, -a * s1, a * c1, -l * s1 + (l - a) * s2, l * c1 - (l - a) * c2};
  k.jacobian << -l * c1, 0, -l * s1, 0, -a * c1, 0, -a * s1, 0, -l * c1, (l - a) * c2, -l * s1,
      (l - a) * s2;
  return k;
}

// the v1 constraint Jacobian of compass_gait at q, as an Eigen matrix
Mat compass_constraint_rows(const std::array<double, 6>& q,
                            const compass_gait::Parameters<double>& params) {
  std::array<double, compass_gait::kNumConstraints * 6> g{};
  compass_gait::constraint_jacobian(q.data(), params, g.data());
  return Eigen::Map<const RowMajor>(g.data(), compass_gait::kNumConstraints, 6);
}

TEST(V2Equivalence, CompassGaitInLegAnglesMatchesPinnedCartesianPoints) {
  const compass_gait_angles::Parameters<double> p2;
  const compass_gait::Parameters<double> p1;
  ASSERT_EQ(p1.l, p2.l);  // the same walker
  ASSERT_EQ(p1.a, p2.a);
  ASSERT_EQ(p1.m, p2.m);
  ASSERT_EQ(p1.mh, p2.mh);
  const Mat m1 = diagonal_mass_matrix<6>(compass_gait::masses<double>, p1);
  int compared = 0;
  for (double alpha : {0.15, 0.3, 0.45}) {
    for (const auto& rates :
         {std::array{-1.2, 0.4}, std::array{-0.5, -0.9}, std::array{-2.0, 1.5}}) {
      SCOPED_TRACE("alpha " + std::to_string(alpha) + ", rates " + std::to_string(rates[0]) + " " +
                   std::to_string(rates[1]));
      // heel strike: the legs symmetric about the vertical, the swing foot ahead (+x)
      const std::array<double, 2> q2{-alpha, alpha};
      const CompassCartesian k = compass_cartesian(q2[0], q2[1], p2.l, p2.a);
      const Vec v2 = Eigen::Map<const Vec>(rates.data(), 2);
      const Vec v1 = k.jacobian * v2;
      std::array<double, 6> v1_array{};
      Eigen::Map<Vec>(v1_array.data(), 6) = v1;

      compass_gait_angles::ImpactResult<double> out2{};
      compass_gait::ImpactResult<double> out1{};
      ASSERT_EQ(compass_gait_angles::impact_heel(q2.data(), rates.data(), p2, &out2),
                ImpactStatus::ok);
      ASSERT_EQ(compass_gait::impact_heel(k.q.data(), v1_array.data(), p1, &out1),
                ImpactStatus::ok);

      const Mat m2 = mass_matrix_at<2>(compass_gait_angles::mass_matrix<double>, q2, p2);
      std::array<double, 2> b2{};
      compass_gait_angles::contact_jacobian_heel(q2.data(), p2, b2.data());
      std::array<double, 6> b1{};
      compass_gait::contact_jacobian_heel(k.q.data(), p1, b1.data());
      const double bound =
          v2_bound(compass_gait_angles::kStrategy, m2, Mat(0, 2), to_vec(b2)) +
          one_contact_bound(6, kappa_of(compass_gait::kStrategy, m1,
                                        compass_constraint_rows(k.q, p1), to_vec(b1))) +
          mapping_bound(2);
      const double scale = m_norm(m1, v1);
      // the same kinetic energy before: v1's T of the mapped velocities is v2's T
      EXPECT_NEAR(m_norm(m2, v2), scale, bound * scale);
      const Vec mapped = k.jacobian * to_vec(out2.velocities_after);
      EXPECT_LE(m_norm(m1, mapped - to_vec(out1.velocities_after)), bound * scale)
          << "v2 mapped: " << mapped.transpose()
          << "\nv1: " << to_vec(out1.velocities_after).transpose();
      // the same foot: phi_v1(p(q)) = phi_v2(q), so both normal velocities agree
      EXPECT_NEAR(out2.normal_velocity_before, out1.normal_velocity_before,
                  bound * scale * std::sqrt(to_vec(b2).dot(m2.ldlt().solve(to_vec(b2)))));
      ++compared;
    }
  }
  EXPECT_EQ(compared, 9);
}

// ---------------------------------------------------------------------------------------------
// Double pendulum: joint angles (v2) against Cartesian bobs on two rods (v1).

// double_pendulum_wall's (x1, y1, x2, y2) at the angles and their Jacobian in (th1, th2)
struct PendulumCartesian {
  std::array<double, 4> q{};
  Mat jacobian = Mat::Zero(4, 2);
};
PendulumCartesian pendulum_cartesian(double th1, double th2, double l1, double l2) {
  const double s1 = std::sin(th1), c1 = std::cos(th1), s2 = std::sin(th2), c2 = std::cos(th2);
  PendulumCartesian k;
  k.q = {l1 * s1, -l1 * c1, l1 * s1 + l2 * s2, -l1 * c1 - l2 * c2};
  k.jacobian << l1 * c1, 0, l1 * s1, 0, l1 * c1, l2 * c2, l1 * s1, l2 * s2;
  return k;
}

TEST(V2Equivalence, DoublePendulumInJointAnglesMatchesCartesianBobs) {
  const double_pendulum_angles::Parameters<double> p2;
  const double_pendulum_wall::Parameters<double> p1;
  ASSERT_EQ(p1.l1, p2.l1);
  ASSERT_EQ(p1.l2, p2.l2);
  ASSERT_EQ(p1.m1, p2.m1);
  ASSERT_EQ(p1.m2, p2.m2);
  ASSERT_EQ(p1.d, p2.d);
  const Mat m1 = diagonal_mass_matrix<4>(double_pendulum_wall::masses<double>, p1);
  int compared = 0;
  for (double th1 : {0.3, 0.6, 0.9, 1.2}) {
    // the lower bob on the wall: l1 sin(th1) + l2 sin(th2) = d, both branches of th2
    const double s2 = (p2.d - p2.l1 * std::sin(th1)) / p2.l2;
    for (double th2 : {std::asin(s2), std::numbers::pi - std::asin(s2)}) {
      for (const auto& raw : {std::array{0.7, 1.1}, std::array{-1.3, 0.4}}) {
        SCOPED_TRACE("th1 " + std::to_string(th1) + ", th2 " + std::to_string(th2));
        const PendulumCartesian k = pendulum_cartesian(th1, th2, p2.l1, p2.l2);
        // towards the wall: x2 increasing (flip the rates otherwise)
        const double approach = k.jacobian.row(2).dot(Eigen::Map<const Vec>(raw.data(), 2));
        ASSERT_NE(approach, 0);
        const std::array<double, 2> rates =
            approach > 0 ? raw : std::array<double, 2>{-raw[0], -raw[1]};
        const std::array<double, 2> q2{th1, th2};
        const Vec v2 = Eigen::Map<const Vec>(rates.data(), 2);
        std::array<double, 4> v1{};
        Eigen::Map<Vec>(v1.data(), 4) = k.jacobian * v2;

        double_pendulum_angles::ImpactResult<double> out2{};
        double_pendulum_wall::ImpactResult<double> out1{};
        ASSERT_EQ(double_pendulum_angles::impact_wall(q2.data(), rates.data(), p2, &out2),
                  ImpactStatus::ok);
        ASSERT_EQ(double_pendulum_wall::impact_wall(k.q.data(), v1.data(), p1, &out1),
                  ImpactStatus::ok);

        const Mat m2 = mass_matrix_at<2>(double_pendulum_angles::mass_matrix<double>, q2, p2);
        std::array<double, 2> b2{};
        double_pendulum_angles::contact_jacobian_wall(q2.data(), p2, b2.data());
        std::array<double, 4> b1{};
        double_pendulum_wall::contact_jacobian_wall(k.q.data(), p1, b1.data());
        std::array<double, std::size_t{2} * 4> g{};
        double_pendulum_wall::constraint_jacobian(k.q.data(), p1, g.data());
        const Mat rows1 = Eigen::Map<const RowMajor>(g.data(), 2, 4);
        const double bound =
            v2_bound(double_pendulum_angles::kStrategy, m2, Mat(0, 2), to_vec(b2)) +
            one_contact_bound(4, kappa_of(double_pendulum_wall::kStrategy, m1, rows1, to_vec(b1))) +
            mapping_bound(2);
        const double scale = m_norm(m2, v2);
        const Vec mapped = k.jacobian * to_vec(out2.velocities_after);
        EXPECT_LE(m_norm(m1, mapped - to_vec(out1.velocities_after)), bound * scale)
            << "v2 mapped: " << mapped.transpose()
            << "\nv1: " << to_vec(out1.velocities_after).transpose();
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 16);
}

// ---------------------------------------------------------------------------------------------
// Rod: one planar body (v2) against two point masses with its mass, centre and inertia (v1).

// rod_two_masses' (x1, y1, x2, y2) at the rod's (x, y, th) and their Jacobian: the masses at
// h = l / (2 sqrt 3) either side of the centre along (cos th, sin th)
struct RodCartesian {
  std::array<double, 4> q{};
  Mat jacobian = Mat::Zero(4, 3);
};
RodCartesian rod_cartesian(const std::array<double, 3>& q, double l) {
  const double h = l / (2 * std::sqrt(3.0));
  const double s = std::sin(q[2]), c = std::cos(q[2]);
  RodCartesian k;
  k.q = {q[0] - h * c, q[1] - h * s, q[0] + h * c, q[1] + h * s};
  k.jacobian << 1, 0, h * s, 0, 1, -h * c, 1, 0, -h * s, 0, 1, h * c;
  return k;
}

TEST(V2Equivalence, RodBodyMatchesTwoPointMassesOfItsInertia) {
  int compared = 0;
  for (double e : {1.0, 0.5, 0.0}) {
    rod_floor::Parameters<double> p2;
    rod_two_masses::Parameters<double> p1;
    ASSERT_EQ(p1.m, p2.m);
    ASSERT_EQ(p1.l, p2.l);
    p1.e = p2.e = e;
    const Mat m1 = diagonal_mass_matrix<4>(rod_two_masses::masses<double>, p1);
    for (double th : {0.3, 0.8, 1.3, 2.2}) {
      for (const auto& v :
           {std::array{0.4, -1.0, 0.3}, std::array{-0.2, -0.5, -2.0}, std::array{1.5, 0.2, 3.0}}) {
        SCOPED_TRACE("e " + std::to_string(e) + ", th " + std::to_string(th));
        const std::array<double, 3> q2{0.2, p2.l / 2 * std::sin(th), th};  // end on the floor
        std::array<double, 3> b2{};
        rod_floor::contact_jacobian_lower_end(q2.data(), p2, b2.data());
        const Vec v2 = Eigen::Map<const Vec>(v.data(), 3);
        const double gamma0 = to_vec(b2).dot(v2);
        if (!(gamma0 < 0)) continue;  // this velocity separates at this angle
        const RodCartesian k = rod_cartesian(q2, p2.l);
        std::array<double, 4> v1{};
        Eigen::Map<Vec>(v1.data(), 4) = k.jacobian * v2;

        rod_floor::ImpactResult<double> out2{};
        rod_two_masses::ImpactResult<double> out1{};
        ASSERT_EQ(rod_floor::impact_lower_end(q2.data(), v.data(), p2, &out2), ImpactStatus::ok);
        ASSERT_EQ(rod_two_masses::impact_lower_end(k.q.data(), v1.data(), p1, &out1),
                  ImpactStatus::ok);

        const Mat m2 = mass_matrix_at<3>(rod_floor::mass_matrix<double>, q2, p2);
        std::array<double, 4> b1{}, g{};
        rod_two_masses::contact_jacobian_lower_end(k.q.data(), p1, b1.data());
        rod_two_masses::constraint_jacobian(k.q.data(), p1, g.data());
        const Mat rows1 = Eigen::Map<const RowMajor>(g.data(), 1, 4);
        const double bound =
            v2_bound(rod_floor::kStrategy, m2, Mat(0, 3), to_vec(b2)) +
            one_contact_bound(4, kappa_of(rod_two_masses::kStrategy, m1, rows1, to_vec(b1))) +
            mapping_bound(3);
        const double scale = m_norm(m2, v2);
        // the same kinetic energy: mass, centre and inertia agree
        EXPECT_NEAR(m_norm(m1, k.jacobian * v2), scale, bound * scale);
        const Vec mapped = k.jacobian * to_vec(out2.velocities_after);
        EXPECT_LE(m_norm(m1, mapped - to_vec(out1.velocities_after)), bound * scale)
            << "v2 mapped: " << mapped.transpose()
            << "\nv1: " << to_vec(out1.velocities_after).transpose();
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 24);  // most of the 36 combinations approach
}

}  // namespace
