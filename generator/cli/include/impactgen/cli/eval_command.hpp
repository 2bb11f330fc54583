// @file eval_command.hpp: `impactgen eval`: the reference impact (exact or CLN) and the generic
// double path at one state, printed as JSON.
#pragma once

#include <string>
#include <vector>

#include "impactgen/model/scene_selection.hpp"

namespace impactgen {

// what `eval` was asked for beyond the model and the contacts
struct EvalOptions {
  std::string state_path;
  int digits = 50;
  double state_tolerance = 1e-9;
  bool check_state = true;
  std::vector<FrozenParameter> frozen;  // evaluated at these values, as the frozen header is
};

// evaluates the impact of the named contacts (or of the impact set) of the model at the state
// of options.state_path and prints it; the exit code
int run_eval(const std::string& model_path, std::vector<std::string> contact_names,
             const std::string& impact_name, const EvalOptions& options);

}  // namespace impactgen
