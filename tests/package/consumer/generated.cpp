// An outside program using a header generated at build time: one double-pendulum impact.
#include <cstdio>

#include "double_pendulum_wall.hpp"

int main() {
  namespace model = double_pendulum_wall;
  const model::Parameters<double> params;
  const double q[model::kNumCoordinates] = {0.6, -0.8, 2.2, -2.0};
  const double v0[model::kNumCoordinates] = {0.8, 0.6, 2.0, 2.2};
  model::ImpactResult<double> out;
  const impactgen::ImpactStatus status = model::impact_wall(q, v0, params, &out);
  std::printf("generated: status %s, mu = %.17g\n", impactgen::to_string(status), out.mu);
  return status == impactgen::ImpactStatus::ok ? 0 : 1;
}
