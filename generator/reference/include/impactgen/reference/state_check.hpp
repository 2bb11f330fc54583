// @file state_check.hpp: is an impact state admissible? The residuals of every constraint f_a,
// every velocity-level row (C v + c)_a and the gap phi_j of every struck contact at an exact
// state, each with a dimensionless relative size (the scales are in state_check.cpp and
// docs/generated-api.md, "The state check").
#pragma once

#include <ginac/ginac.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "impactgen/model/model_ir.hpp"
#include "impactgen/reference/state_file.hpp"

namespace impactgen {

// which equation a residual belongs to
enum class ResidualKind {
  constraint,           // f_a(q, t): position level of a bilateral constraint
  constraint_velocity,  // grad f_a . v + df_a/dt: the same constraint at velocity level
  velocity_constraint,  // C_a v + c_a of a [velocity_constraints] row
  contact_gap,          // phi_j(q, t) of a struck contact (closed: 0)
};

// One residual of the state.
struct StateResidual {
  ResidualKind kind = ResidualKind::constraint;
  std::string name;          // the constraint's, velocity constraint's or contact's name
  GiNaC::numeric value = 0;  // the residual itself (exact when the model is rational)
  GiNaC::numeric scale = 0;  // what |value| is measured against (>= 0)
  double relative = 0;       // |value| / scale: 0 when value = 0, 1 when only scale = 0
};

// Every residual of a state, in the order: constraints, velocity-level rows (the constraints'
// then the velocity constraints'), struck contacts' gaps.
struct StateResiduals {
  std::vector<StateResidual> rows;
  GiNaC::numeric length_scale = 1;  // L: the least configuration size |q| is measured at
  bool exact = true;                // every value exact (no transcendental term rounded)

  // the row with the largest relative residual (the first of equals); nullptr when none
  const StateResidual* worst() const;
};

// the residuals of `state` for a strike of `contacts` (indices into Model::contacts);
// inexact terms are evaluated with `digits` significant digits (plus guard digits)
StateResiduals state_residuals(const Model& model, const std::vector<std::size_t>& contacts,
                               const ExactState& state, int digits = 50);

// the row in words: "constraint 'rod'", "velocity constraint 'knife_edge'", ...
std::string describe(const StateResidual& row);

// the "state_residuals" object of eval's output: "constraints", "velocity_rows" and
// "contact_gaps", each {name: {"value": decimal string, "relative": number}}, then "worst"
nlohmann::ordered_json residuals_json(const StateResiduals& residuals, int digits);

// the error when the worst relative residual exceeds `tolerance` (no file name in front),
// empty when the state is admissible within it
std::string state_check_error(const StateResiduals& residuals, double tolerance);

}  // namespace impactgen
