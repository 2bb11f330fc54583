// Compiles and calls a header whose model uses the generated code's own words as names
// (tests/names/Model.toml), after the C, C++ and POSIX headers a controller includes
// (tests/names/headers.txt, as controller_headers.hpp).
#include "Model.hpp"
#include "controller_headers.hpp"

// the impact of the pendulum on 'Model' and of the set 'status' through struct Model
int main() {
  using M = Model::Model;
  const M::Parameters<double> params;
  static_assert(M::kNumImpactSets == 1, "the set 'status'");
  const double q[M::kNumCoordinates] = {2.0, 0.0, 0.0, 0.0};  // gamma0 = v0: on 'Model'
  const double v0[M::kNumCoordinates] = {0.0, 1.0, 0.0, 0.0};
  M::ImpactResult<double> out;
  const impactgen::ImpactStatus status = M::impact(M::Contact::Model, q, v0, params, &out);
  double r[M::kNumStateResiduals];
  M::state_residuals(q, v0, params, r);
  Model::ImpactSet_status::Result<double> set_out;
  const impactgen::ImpactStatus set_status =
      Model::ImpactSet_status::impact(q, v0, params, &set_out);
  std::printf("Model: %s, set: %s\n", impactgen::to_string(status),
              impactgen::to_string(set_status));
  return 0;
}
