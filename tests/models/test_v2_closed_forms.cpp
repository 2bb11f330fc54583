// @file test_v2_closed_forms.cpp: format v2 models (issue 12) against textbook answers. A
// uniform rod whose end strikes the floor (elastic and inelastic, in closed form), a box's corner
// against the Newton-Euler impulse of a rigid body (models/box_corner.toml: the 3-D angular
// velocity of M(q)), the rimless wheel's plastic strike (w+ = w- (I + m l^2 cos 2 alpha) /
// (I + m l^2)), the compass gait with a floating base whose swing heel is held by a plastic impact
// set (Goswami, Thuilot, Espiau 1996: the walker's angular momentum about the heel and the
// trailing leg's about the hip are conserved) and RABBIT's heel strike (the angular momenta no
// impulse reaches are conserved). Bounds: tests/support/kinetic_metric.hpp.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "box_corner.hpp"
#include "compass_gait_floating.hpp"
#include "impactgen/impact_types.hpp"
#include "kinetic_metric.hpp"
#include "rabbit_biped.hpp"
#include "rimless_wheel.hpp"
#include "rod_floor.hpp"

namespace {

using impactgen::ImpactStatus;
using namespace impactgen_test::kinetic;

// ---------------------------------------------------------------------------------------------
// The box's corner (models/box_corner.toml) against the Newton-Euler impulse of a rigid body.

// the elementary rotations of box_corner.toml's "z:yaw", "y:pitch", "x:roll"
Eigen::Matrix3d rotation_about(int axis, double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

// the world angular velocity is E(yaw, pitch) (yaw', pitch', roll'): R = Rz Ry Rx gives
// dR/dt R^T = [yaw' z + pitch' Rz y + roll' Rz Ry x]x
Eigen::Matrix3d euler_rate_map(double yaw, double pitch) {
  const Eigen::Matrix3d rz = rotation_about(2, yaw), rzy = rz * rotation_about(1, pitch);
  Eigen::Matrix3d e;
  e << Eigen::Vector3d::UnitZ(), rz.col(1), rzy.col(0);
  return e;
}

// A rigid body (mass m, inertia I_w = R I_b R^T about its centre) whose point r (from the
// centre, world axes) strikes the frictionless floor z = 0: the impulse P z at r gives
// m dv = P z, I_w dw = (r x z) P, and the point's normal velocity u = z . (v + w x r) goes from
// u0 to -e u0: P = -(1 + e) u0 / (1/m + (r x z) . I_w^-1 (r x z)).
TEST(V2ClosedForm, BoxCornerMatchesTheNewtonEulerImpulse) {
  namespace box = box_corner;
  int compared = 0;
  for (double e : {0.0, 0.5, 1.0}) {
    box::Parameters<double> params;
    params.e = e;
    const double m = params.m, a = params.a, b = params.b, c = params.c;
    const Eigen::Vector3d inertia_body(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12,
                                       m * (a * a + b * b) / 12);
    for (const auto& angles :
         {std::array{0.3, 0.2, -0.4}, std::array{-1.1, 0.7, 0.5}, std::array{2.0, -0.3, 1.2}}) {
      for (const auto& rates : {std::array{0.2, -0.1, -1.0, 0.5, -0.3, 0.8},
                                std::array{-0.4, 0.6, -0.3, -1.5, 1.0, 0.2}}) {
        SCOPED_TRACE("e " + std::to_string(e) + ", yaw " + std::to_string(angles[0]));
        const Eigen::Matrix3d rot = rotation_about(2, angles[0]) * rotation_about(1, angles[1]) *
                                    rotation_about(0, angles[2]);
        const Eigen::Vector3d corner = rot * Eigen::Vector3d(-a / 2, -b / 2, -c / 2);
        const std::array<double, 6> q{0.1, -0.2, -corner.z(), angles[0], angles[1], angles[2]};
        const Eigen::Matrix3d e_map = euler_rate_map(angles[0], angles[1]);
        const Eigen::Vector3d v_centre(rates[0], rates[1], rates[2]);
        const Eigen::Vector3d omega = e_map * Eigen::Vector3d(rates[3], rates[4], rates[5]);
        const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
        const double u0 = z.dot(v_centre + omega.cross(corner));
        if (!(u0 < 0)) continue;  // this velocity separates
        const Eigen::Matrix3d inertia_world = rot * inertia_body.asDiagonal() * rot.transpose();
        const Eigen::Vector3d arm = corner.cross(z);
        const Eigen::Vector3d turn = inertia_world.ldlt().solve(arm);
        const double impulse = -(1 + e) * u0 / (1 / m + arm.dot(turn));
        const Eigen::Vector3d v_expected = v_centre + impulse / m * z;
        const Eigen::Vector3d omega_expected = omega + impulse * turn;

        box::ImpactResult<double> out{};
        ASSERT_EQ(box::impact_corner(q.data(), rates.data(), params, &out), ImpactStatus::ok);
        const Vec after = to_vec(out.velocities_after);
        // the generated result as the centre's velocity and the world angular velocity
        const Eigen::Vector3d dv = after.head<3>() - v_expected;
        const Eigen::Vector3d dw = e_map * after.tail<3>() - omega_expected;
        const double error = std::sqrt(m * dv.squaredNorm() + dw.dot(inertia_world * dw));
        const double scale =
            std::sqrt(m * v_centre.squaredNorm() + omega.dot(inertia_world * omega));

        const Mat mass = mass_matrix_at<6>(box::mass_matrix<double>, q, params);
        // the same kinetic energy: M(q) is the body's 1/2 m |v|^2 + 1/2 w . I_w w
        EXPECT_NEAR(m_norm(mass, Eigen::Map<const Vec>(rates.data(), 6)), scale,
                    mapping_bound(6) * scale);
        std::array<double, 6> normal{};
        box::contact_jacobian_corner(q.data(), params, normal.data());
        // the closed form's own rounding: its solve with I_w adds cond(I_w) u
        const double closed_form = kC * 9 * (1 + condition_of(inertia_world)) * kU;
        const double bound = v2_bound(box::kStrategy, mass, Mat(0, 6), to_vec(normal)) +
                             mapping_bound(6) + closed_form;
        EXPECT_LE(error, bound * scale)
            << "generated: " << after.transpose() << "\nNewton-Euler: " << v_expected.transpose()
            << " " << omega_expected.transpose();
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 6);  // at least one of the two velocities approaches at each orientation
}

// A uniform rod (mass m, length l, I = m l^2 / 12) at angle th falls with centre velocity
// (0, -V) and no rotation; its lower end, at r = -l/2 (cos th, sin th) from the centre, hits the
// frictionless floor. The impulse (0, P) gives m dvx = 0, m dvy = P, I dw = r_x P = -l/2 cos(th) P;
// the end's normal velocity vy - l/2 cos(th) w goes from -V to e V:
//   -V + P (1/m + l^2 cos^2(th) / (4 I)) = e V, so P = (1 + e) m V / (1 + 3 cos^2(th)),
//   vx+ = 0, vy+ = -V + (1 + e) V / (1 + 3 cos^2(th)), w+ = -6 (1 + e) V cos(th) / (l (1 + 3 cos^2
//   th)).
TEST(V2ClosedForm, RodEndStrikingTheFloor) {
  int compared = 0;
  for (double e : {0.0, 1.0}) {
    for (const auto& [m, l] : {std::array{1.0, 1.0}, std::array{2.0, 1.5}}) {
      rod_floor::Parameters<double> params;
      params.m = m;
      params.l = l;
      params.e = e;
      for (double th : {0.2, 0.7, 1.2, 1.5, 2.0}) {
        for (double speed : {1.0, 3.0}) {
          SCOPED_TRACE("e " + std::to_string(e) + ", m " + std::to_string(m) + ", th " +
                       std::to_string(th) + ", V " + std::to_string(speed));
          const std::array<double, 3> q{0.0, l / 2 * std::sin(th), th};
          const std::array<double, 3> v0{0.0, -speed, 0.0};
          rod_floor::ImpactResult<double> out{};
          ASSERT_EQ(rod_floor::impact_lower_end(q.data(), v0.data(), params, &out),
                    ImpactStatus::ok);
          const double c = std::cos(th), k = 1 + 3 * c * c;
          const Vec expected =
              (Vec(3) << 0.0, -speed + (1 + e) * speed / k, -6 * (1 + e) * speed * c / (l * k))
                  .finished();
          const Mat mass = mass_matrix_at<3>(rod_floor::mass_matrix<double>, q, params);
          // the mass matrix of a planar body: diag(m, m, I)
          EXPECT_NEAR(mass(2, 2), m * l * l / 12, 4 * kU * m * l * l);
          std::array<double, 3> b{};
          rod_floor::contact_jacobian_lower_end(q.data(), params, b.data());
          // the closed form's own rounding (a few operations) is within mapping_bound(3)
          const double bound =
              v2_bound(rod_floor::kStrategy, mass, Mat(0, 3), to_vec(b)) + mapping_bound(3);
          const double scale = m_norm(mass, to_vec(v0));
          EXPECT_LE(m_norm(mass, to_vec(out.velocities_after) - expected), bound * scale)
              << "generated: " << to_vec(out.velocities_after).transpose()
              << "\nclosed form: " << expected.transpose();
          // the end leaves at e V: |b . dv| <= |b|_{M^-1} |dv|_M, plus the rounding of b . v
          EXPECT_NEAR(out.normal_velocity_after, e * speed,
                      dual_norm(mass, to_vec(b)) * bound * scale +
                          dot_rounding(to_vec(b), to_vec(out.velocities_after)));
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 40);
}

// The rimless wheel (a hub body of mass m, inertia I, spokes of length l, 2 alpha = 2 pi / n
// apart) pivots about its stance spoke's tip at angular velocity w (w < 0: rolling towards +x).
// The next spoke's tip strikes and sticks (plastic, no slip); the trailing tip is free. The
// impulse acts at the new tip, so the angular momentum about it is conserved:
//   before: I w + m (hub - new tip) x v_hub = (I + m l^2 cos 2 alpha) w,
//   after:  (I + m l^2) w+   (pivoting about the new tip),
// w+ = w (I + m l^2 cos 2 alpha) / (I + m l^2), the hub's velocity w+ z x (hub - new tip), and the
// trailing tip rises at -2 w+ l sin(alpha).
TEST(V2ClosedForm, RimlessWheelPlasticStrike) {
  namespace wheel = rimless_wheel;
  wheel::Parameters<double> params;
  const double m = params.m, l = params.l, inertia = params.m * params.r_gyr * params.r_gyr;
  const double alpha = std::numbers::pi / params.n;
  // the stance tip at the origin: the stance spoke at th = -alpha, the hub at l (sin, cos) alpha
  const std::array<double, 3> q{l * std::sin(alpha), l * std::cos(alpha), -alpha};
  params.x_contact = 2 * l * std::sin(alpha);  // the new tip's x
  int compared = 0;
  for (double w : {-1.0, -0.3, -2.5}) {
    SCOPED_TRACE("w " + std::to_string(w));
    const std::array<double, 3> v0{-w * l * std::cos(alpha), w * l * std::sin(alpha), w};
    wheel::MultiImpactResult_strike<double> out{};
    ASSERT_EQ(wheel::impact_strike(q.data(), v0.data(), params, &out), ImpactStatus::ok);
    ASSERT_TRUE(out.carried_impulse[0] && out.carried_impulse[1]) << "the tip must stick";
    const double w_after = w * (inertia + m * l * l * std::cos(2 * alpha)) / (inertia + m * l * l);
    const Vec expected =
        (Vec(3) << -w_after * l * std::cos(alpha), -w_after * l * std::sin(alpha), w_after)
            .finished();
    const Mat mass = mass_matrix_at<3>(wheel::mass_matrix<double>, q, params);
    Mat normals(2, 3);
    std::array<double, 3> row{};
    wheel::contact_jacobian_spoke(q.data(), params, row.data());
    normals.row(0) = to_vec(row).transpose();
    wheel::contact_jacobian_spoke_slip(q.data(), params, row.data());
    normals.row(1) = to_vec(row).transpose();
    const double bound = set_bound(mass, normals) + mapping_bound(3);
    const double scale = m_norm(mass, to_vec(v0));
    EXPECT_LE(m_norm(mass, to_vec(out.velocities_after) - expected), bound * scale)
        << "generated: " << to_vec(out.velocities_after).transpose()
        << "\nclosed form: " << expected.transpose();
    // the trailing tip, at hub + l (sin, -cos)(-alpha), leaves the ground
    const Vec v = to_vec(out.velocities_after);
    EXPECT_GT(v(1) + l * std::sin(-alpha) * v(2), 0);
    ++compared;
  }
  EXPECT_EQ(compared, 3);
}

// The floating-base compass gait's angular momenta as covectors h (H = h . v) at q =
// (xh, yh, th_st, th_sw): masses at the hip and l - a from it on each leg.
struct CompassMomenta {
  Vec about_heel = Vec::Zero(4);          // the whole walker about the heel point
  Vec trailing_about_hip = Vec::Zero(4);  // the trailing leg's mass about the hip
};
CompassMomenta compass_momenta(const std::array<double, 4>& q, double heel_x,
                               const compass_gait_floating::Parameters<double>& p) {
  const double d = p.l - p.a;
  // position relative to the heel and the 2 x 4 velocity Jacobian of each mass
  struct Mass {
    double m;
    Eigen::Vector2d r;
    Mat j;
  };
  auto leg_mass = [&](double th, int column) {
    Mat j = Mat::Zero(2, 4);
    j << 1, 0, 0, 0, 0, 1, 0, 0;
    j(0, column) = d * std::cos(th);
    j(1, column) = d * std::sin(th);
    return Mass{p.m, Eigen::Vector2d(q[0] + d * std::sin(th) - heel_x, q[1] - d * std::cos(th)), j};
  };
  Mat hip_j = Mat::Zero(2, 4);
  hip_j << 1, 0, 0, 0, 0, 1, 0, 0;
  const Mass masses[] = {
      {p.mh, Eigen::Vector2d(q[0] - heel_x, q[1]), hip_j}, leg_mass(q[2], 2), leg_mass(q[3], 3)};
  CompassMomenta h;
  for (const Mass& mass : masses)  // m (r x J v) = m (r_x J_y - r_y J_x) v
    h.about_heel += mass.m * (mass.r(0) * mass.j.row(1) - mass.r(1) * mass.j.row(0)).transpose();
  // the trailing leg's mass relative to the hip, its absolute velocity
  const Mass& trailing = masses[1];
  const Eigen::Vector2d from_hip = trailing.r - masses[0].r;
  h.trailing_about_hip =
      trailing.m * (from_hip(0) * trailing.j.row(1) - from_hip(1) * trailing.j.row(0)).transpose();
  return h;
}

// Goswami, Thuilot and Espiau (1996): at the heel strike of the compass gait (the trailing foot
// leaving the ground), the impulse acts at the heel and, on the trailing leg, only at the hip, so
// the walker's angular momentum about the heel and the trailing leg's about the hip are conserved.
TEST(V2ClosedForm, FloatingCompassGaitConservesGoswamiMomenta) {
  namespace walker = compass_gait_floating;
  int compared = 0;
  for (double alpha : {0.2, 0.3, 0.4}) {
    for (const auto& rates :
         {std::array{-1.2, 0.4}, std::array{-1.0, -0.2}, std::array{-0.6, 0.1}}) {
      SCOPED_TRACE("alpha " + std::to_string(alpha) + ", rates " + std::to_string(rates[0]) + " " +
                   std::to_string(rates[1]));
      walker::Parameters<double> params;
      const double l = params.l;
      // the trailing foot at the origin, the legs at -alpha and alpha, the heel on the ground
      const std::array<double, 4> q{l * std::sin(alpha), l * std::cos(alpha), -alpha, alpha};
      params.x_contact = 2 * l * std::sin(alpha);
      // before the strike the trailing foot is at rest: the hip turns about it
      const double w_st = rates[0], w_sw = rates[1];
      const std::array<double, 4> v0{-l * std::cos(-alpha) * w_st, -l * std::sin(-alpha) * w_st,
                                     w_st, w_sw};
      walker::MultiImpactResult_strike<double> out{};
      ASSERT_EQ(walker::impact_strike(q.data(), v0.data(), params, &out), ImpactStatus::ok);
      ASSERT_TRUE(out.carried_impulse[0] && out.carried_impulse[1]) << "the heel must stick";

      const Mat mass = mass_matrix_at<4>(walker::mass_matrix<double>, q, params);
      Mat normals(2, 4);
      std::array<double, 4> row{};
      walker::contact_jacobian_heel(q.data(), params, row.data());
      normals.row(0) = to_vec(row).transpose();
      walker::contact_jacobian_heel_slip(q.data(), params, row.data());
      normals.row(1) = to_vec(row).transpose();
      const double velocity_bound = set_bound(mass, normals) * m_norm(mass, to_vec(v0));
      const Vec before = to_vec(v0), after = to_vec(out.velocities_after);
      const CompassMomenta h = compass_momenta(q, params.x_contact, params);
      for (const Vec* covector : {&h.about_heel, &h.trailing_about_hip}) {
        const double bound = dual_norm(mass, *covector) * velocity_bound +
                             dot_rounding(*covector, before) + dot_rounding(*covector, after);
        EXPECT_NEAR(covector->dot(after), covector->dot(before), bound)
            << (covector == &h.about_heel ? "about the heel" : "trailing leg about the hip");
      }
      // the heel is held: it stops (both gaps' rates 0)
      for (std::size_t j = 0; j < 2; ++j)
        EXPECT_NEAR(out.normal_velocity_after[j], 0,
                    dual_norm(mass, normals.row(static_cast<Eigen::Index>(j)).transpose()) *
                            velocity_bound +
                        dot_rounding(normals.row(static_cast<Eigen::Index>(j)).transpose(), after));
      // the trailing foot, at hip + l (sin, -cos)(th_st), leaves the ground
      EXPECT_GT(after(1) + l * std::sin(-alpha) * after(2), 0);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 9);
}

// ---------------------------------------------------------------------------------------------
// RABBIT's heel strike (models/rabbit_biped.toml): the angular momenta that no impulse reaches.

// a planar body of rabbit_biped.toml at q: its centre's position and 2 x 7 velocity Jacobian
struct PlanarBody {
  double mass = 0, inertia = 0;
  Eigen::Vector2d centre;
  Mat jacobian = Mat::Zero(2, 7);
  Eigen::Index angle = 0;  // the coordinate of its angle
};

// the unit vector of a leg link at angle s, (sin s, -cos s), and its derivative (cos s, sin s)
Eigen::Vector2d leg_direction(double s) { return {std::sin(s), -std::cos(s)}; }
Eigen::Vector2d leg_direction_rate(double s) { return {std::cos(s), std::sin(s)}; }

// a body whose centre moves with the hip: the first two columns of its Jacobian are the identity
PlanarBody hip_mounted(double mass, double inertia, const Eigen::Vector2d& centre,
                       Eigen::Index angle) {
  PlanarBody body{mass, inertia, centre, Mat::Zero(2, 7), angle};
  body.jacobian.leftCols(2).setIdentity();
  return body;
}

// the five links at q (x_hip, y_hip, th_torso, th_femur1, th_tibia1, th_femur2, th_tibia2)
std::array<PlanarBody, 5> rabbit_bodies(const std::array<double, 7>& q,
                                        const rabbit_biped::Parameters<double>& p) {
  const Eigen::Vector2d hip(q[0], q[1]);
  std::array<PlanarBody, 5> bodies;
  // the torso points up: minus a leg link's direction
  bodies[0] = hip_mounted(p.m_torso, p.I_torso, hip - p.c_torso * leg_direction(q[2]), 2);
  bodies[0].jacobian.col(2) = -p.c_torso * leg_direction_rate(q[2]);
  for (std::size_t leg = 0; leg < 2; ++leg) {
    const std::size_t femur = 3 + 2 * leg, tibia = femur + 1;
    const double f = q[femur], t = q[tibia];
    const auto femur_column = static_cast<Eigen::Index>(femur);
    const auto tibia_column = static_cast<Eigen::Index>(tibia);
    PlanarBody& thigh = bodies[1 + 2 * leg];
    thigh = hip_mounted(p.m_femur, p.I_femur, hip + p.c_femur * leg_direction(f), femur_column);
    thigh.jacobian.col(femur_column) = p.c_femur * leg_direction_rate(f);
    PlanarBody& shin = bodies[2 + 2 * leg];
    shin = hip_mounted(p.m_tibia, p.I_tibia,
                       hip + p.l_femur * leg_direction(f) + p.c_tibia * leg_direction(t),
                       tibia_column);
    shin.jacobian.col(femur_column) = p.l_femur * leg_direction_rate(f);
    shin.jacobian.col(tibia_column) = p.c_tibia * leg_direction_rate(t);
  }
  return bodies;
}

// the covector h (H = h . v) of the bodies' angular momentum about a point (taken at rest, or
// moving: the point's own velocity does not enter): sum of I w + m (c - point) x (absolute dc/dt)
Vec angular_momentum(const std::vector<const PlanarBody*>& bodies, const Eigen::Vector2d& point) {
  Vec h = Vec::Zero(7);
  for (const PlanarBody* body : bodies) {
    const Eigen::Vector2d r = body->centre - point;
    h(body->angle) += body->inertia;
    h += body->mass * (r(0) * body->jacobian.row(1) - r(1) * body->jacobian.row(0)).transpose();
  }
  return h;
}

// At the heel strike with the stance foot free, the impulses act at the heel, on the stance leg
// only at the hip and on its tibia only at the knee: the biped's angular momentum about the heel,
// the stance leg's about the hip and the stance tibia's about the knee are conserved.
TEST(V2ClosedForm, RabbitHeelStrikeConservesTheUnreachedMomenta) {
  namespace biped = rabbit_biped;
  int compared = 0;
  for (const auto& rates :
       {std::array{0.1, -1.0, -1.0, 0.5, -0.8}, std::array{-0.2, -0.6, -0.9, 0.3, -1.0}}) {
    SCOPED_TRACE("rates " + std::to_string(rates[1]) + " " + std::to_string(rates[3]));
    biped::Parameters<double> params;
    // the stance foot at the origin, the swing foot on the ground ahead
    const double f1 = -0.3, t1 = -0.25, f2 = 0.35;
    const Eigen::Vector2d hip =
        -(params.l_femur * leg_direction(f1) + params.l_tibia * leg_direction(t1));
    const double t2 = std::acos((hip.y() - params.l_femur * std::cos(f2)) / params.l_tibia);
    const std::array<double, 7> q{hip.x(), hip.y(), 0.05, f1, t1, f2, t2};
    params.x_contact = hip.x() + params.l_femur * std::sin(f2) + params.l_tibia * std::sin(t2);
    // the stance foot at rest before the strike
    const Eigen::Vector2d hip_rate = -(params.l_femur * leg_direction_rate(f1) * rates[1] +
                                       params.l_tibia * leg_direction_rate(t1) * rates[2]);
    const std::array<double, 7> v0{hip_rate.x(), hip_rate.y(), rates[0], rates[1],
                                   rates[2],     rates[3],     rates[4]};
    biped::MultiImpactResult_strike<double> out{};
    ASSERT_EQ(biped::impact_strike(q.data(), v0.data(), params, &out), ImpactStatus::ok);

    const Mat mass = mass_matrix_at<7>(biped::mass_matrix<double>, q, params);
    Mat normals(2, 7);
    std::array<double, 7> row{};
    biped::contact_jacobian_heel(q.data(), params, row.data());
    normals.row(0) = to_vec(row).transpose();
    biped::contact_jacobian_heel_slip(q.data(), params, row.data());
    normals.row(1) = to_vec(row).transpose();
    ASSERT_LT(normals.row(0).dot(to_vec(v0)), 0) << "the heel approaches";
    const double velocity_bound = set_bound(mass, normals) * m_norm(mass, to_vec(v0));

    const std::array<PlanarBody, 5> bodies = rabbit_bodies(q, params);
    const Eigen::Vector2d heel(params.x_contact, 0);
    const Eigen::Vector2d knee = hip + params.l_femur * leg_direction(f1);
    const std::array<std::pair<const char*, Vec>, 3> momenta{{
        {"biped about the heel",
         angular_momentum({&bodies[0], &bodies[1], &bodies[2], &bodies[3], &bodies[4]}, heel)},
        {"stance leg about the hip", angular_momentum({&bodies[1], &bodies[2]}, hip)},
        {"stance tibia about the knee", angular_momentum({&bodies[2]}, knee)},
    }};
    const Vec before = to_vec(v0), after = to_vec(out.velocities_after);
    for (const auto& [what, h] : momenta) {
      const double bound =
          dual_norm(mass, h) * velocity_bound + dot_rounding(h, before) + dot_rounding(h, after);
      EXPECT_NEAR(h.dot(after), h.dot(before), bound) << what;
      EXPECT_GT(std::abs(h.dot(before)), 100 * bound) << what << ": not a trivial zero";
    }
    ++compared;
  }
  EXPECT_EQ(compared, 2);
}

}  // namespace
