// @file rank_check.hpp: detects constraints that are redundant (or contacts that cannot be
// struck) at every configuration, by high-precision sampling at random generic points.
#pragma once

#include <optional>
#include <vector>

#include "impactgen/model/diagnostics.hpp"
#include "impactgen/model/model_ir.hpp"

namespace impactgen {

struct RankReport {
  std::optional<std::size_t> first_dependent_constraint;  // index into Model::constraints
  bool vanishing_gradient = false;  // that constraint's own gradient vanishes (e.g. f = g^2)
  // index into Model::velocity_constraints: its row of dot(x) coefficients is a combination of
  // the constraint gradients and the velocity constraints before it (only when no constraint is)
  std::optional<std::size_t> first_dependent_velocity_constraint;
  bool vanishing_velocity_row = false;  // that row itself vanishes (e.g. f * dot(x) next to f)
  std::vector<std::size_t> unstrikeable_contacts;  // indices into Model::contacts
};

// Samples the bilateral rows C (the constraint gradients, then the velocity constraints'
// coefficients of dot(x)) and the contact gradients (default parameters, 40 digits, a random
// time t for moving models) at random configurations, both as drawn and after projecting them
// onto the constraint manifold {f = 0} by Gauss-Newton. A row counts as dependent when it is
// dependent on the rows before it at every sample that could be evaluated, in either set:
// dependence everywhere catches f_b = 2 f_a, dependence on the manifold also catches
// f_b = (x + 2) f_a and f_a = g^2, whose Gram matrix is singular wherever the constraints hold,
// and a velocity constraint x dot(x) + y dot(y) next to x^2 + y^2 - 1 (the derivative of a
// constraint). A contact is unstrikeable when its gradient lies in the span of all of C.
RankReport generic_rank(const Model& model);

// reports each finding of generic_rank as an error at the row or contact it names (a
// redundant or degenerate constraint or velocity constraint, a contact that can never be
// struck); false when there was one
bool check_generic_rank(const Model& model, Diagnostics& diags);

}  // namespace impactgen
