// @file test_scene_values.cpp: headers cut to a scene (CONTACTS, IMPACTS, FREEZE in
// tests/scene/CMakeLists.txt) against the full headers of the same models: same statuses, and
// velocities within the rounding both routines incur, n * conditioning * eps each.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "double_pendulum_wall.hpp"
#include "double_pendulum_wall_scene.hpp"
#include "newtons_cradle.hpp"
#include "newtons_cradle_scene.hpp"
#include "rod_two_supports.hpp"
#include "rod_two_supports_scene.hpp"

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// what the scene headers keep and drop
static_assert(double_pendulum_wall_scene::kNumParameters == 1, "only d is left");
static_assert(double_pendulum_wall_scene::kNumContacts == 1, "wall");
static_assert(newtons_cradle_scene::Model::kNumImpactSets == 1, "cradle");
static_assert(newtons_cradle_scene::kNumParameters == 0, "m and r are frozen");
static_assert(rod_two_supports_scene::kNumContacts == 1 &&
                  rod_two_supports_scene::Model::kNumImpactSets == 0,
              "only the contact left");

TEST(SceneValues, FrozenDoublePendulumEqualsTheFullOne) {
  namespace full = double_pendulum_wall;
  namespace scene = double_pendulum_wall_scene;
  const full::Parameters<double> params;  // m1 = 1, m2 = 3, l1 = 1, l2 = 2: the frozen values
  const scene::Parameters<double> scene_params;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-2.0, 2.0);
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // an admissible state of the two rods (the impact routine does not need the contact closed)
    const double t1 = angle(random), t2 = angle(random), w1 = rate(random), w2 = rate(random);
    const double q[4] = {std::sin(t1), -std::cos(t1), std::sin(t1) + 2 * std::sin(t2),
                         -std::cos(t1) - 2 * std::cos(t2)};
    const double v0[4] = {w1 * std::cos(t1), w1 * std::sin(t1),
                          w1 * std::cos(t1) + 2 * w2 * std::cos(t2),
                          w1 * std::sin(t1) + 2 * w2 * std::sin(t2)};
    full::ImpactResult<double> a;
    scene::ImpactResult<double> b;
    const auto status_a = full::impact_wall(q, v0, params, &a);
    const auto status_b = scene::impact_wall(q, v0, scene_params, &b);
    ASSERT_EQ(status_a, status_b) << trial;
    if (status_a != impactgen::ImpactStatus::ok) continue;
    ++compared;
    double scale = 0;
    for (double x : v0) scale = std::max(scale, std::abs(x));
    // each routine's error is about n * conditioning * eps (docs/generated-api.md); 4x margin
    const double bound = 4 * 4 * (a.conditioning() + b.conditioning()) * kEps * scale;
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(a.velocities_after[i], b.velocities_after[i], bound) << trial << " " << i;
  }
  EXPECT_GT(compared, 50);
}

TEST(SceneValues, FrozenCradleSetEqualsTheFullOne) {
  const newtons_cradle::Parameters<double> params;
  const newtons_cradle_scene::Parameters<double> scene_params;
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> speed(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const double q[5] = {0, 2, 4, 6, 8};  // r = 1: every pair touches
    double v0[5];
    for (double& v : v0) v = speed(random);
    newtons_cradle::MultiImpactResult_cradle<double> a;
    newtons_cradle_scene::ImpactSet_cradle::Result<double> b;
    const auto status_a = newtons_cradle::impact_cradle(q, v0, params, &a);
    const auto status_b = newtons_cradle_scene::ImpactSet_cradle::impact(q, v0, scene_params, &b);
    ASSERT_EQ(status_a, status_b) << trial;
    if (status_a != impactgen::ImpactStatus::ok) continue;
    // the two-phase law on the same data: errors of a few eps times the velocities' size
    const double bound = 64 * 5 * (a.conditioning() + b.conditioning()) * kEps;
    for (int i = 0; i < 5; ++i)
      EXPECT_NEAR(a.velocities_after[i], b.velocities_after[i], bound) << trial << " " << i;
  }
}

TEST(SceneValues, SelectedContactEqualsTheFullOne) {
  const rod_two_supports::Parameters<double> params;
  const rod_two_supports_scene::Parameters<double> scene_params;
  const double q[4] = {-0.75, 0.0, 0.75, 0.0};  // l = 1.5: the rod lies flat
  const double v0[4] = {0.3, -1.0, 0.3, -0.5};
  rod_two_supports::ImpactResult<double> a;
  rod_two_supports_scene::ImpactResult<double> b;
  ASSERT_EQ(rod_two_supports::impact_left(q, v0, params, &a),
            rod_two_supports_scene::impact_left(q, v0, scene_params, &b));
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a.velocities_after[i], b.velocities_after[i]);
}

}  // namespace
