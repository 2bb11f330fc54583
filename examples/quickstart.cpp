// The README's usage example: one impact of the double pendulum on the wall, with a generated
// header.
#include <cstdio>

#include "double_pendulum_wall.hpp"  // impactgen generate models/double_pendulum_wall.toml -o generated

int main() {
  namespace model = double_pendulum_wall;
  const model::Parameters<double>
      params;  // m1 = 1, m2 = 3, l1 = 1, l2 = 2, d = 2.2 (model defaults)
  // both rods at rest length, the lower bob on the wall x2 = d = 2.2
  const double q[model::kNumCoordinates] = {0.6, -0.8, 2.2, -2.0};
  // the upper bob turning, the lower one moving towards the wall (tangent to both rods)
  const double v0[model::kNumCoordinates] = {0.8, 0.6, 2.0, 2.2};
  model::ImpactResult<double> out;
  const impactgen::ImpactStatus status = model::impact_wall(q, v0, params, &out);
  std::printf("status %s, mu = %.6f\n", impactgen::to_string(status), out.mu);
  for (std::size_t i = 0; i < model::kNumCoordinates; ++i)
    std::printf("%s: %+.6f -> %+.6f\n", model::kCoordinateNames[i], v0[i], out.velocities_after[i]);
  std::printf("normal velocity %+.6f -> %+.6f\n", out.normal_velocity_before,
              out.normal_velocity_after);
  return status == impactgen::ImpactStatus::ok ? 0 : 1;
}
