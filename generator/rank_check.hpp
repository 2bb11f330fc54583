// @file rank_check.hpp: detects constraints that are redundant (or contacts that cannot be
// struck) at every configuration, by high-precision sampling at random generic points.
#pragma once

#include <optional>
#include <vector>

#include "model_ir.hpp"

namespace impactgen {

struct RankReport {
  std::optional<std::size_t> first_dependent_constraint;  // index into Model::constraints
  bool vanishing_gradient = false;  // that constraint's own gradient vanishes (e.g. f = g^2)
  std::vector<std::size_t> unstrikeable_contacts;  // indices into Model::contacts
};

// Samples the gradients (default parameters, 40 digits) at random configurations, both as drawn
// and after projecting them onto the constraint manifold {f = 0} by Gauss-Newton. A row counts
// as dependent when it is dependent at every sample that could be evaluated, in either set:
// dependence everywhere catches f_b = 2 f_a, dependence on the manifold also catches
// f_b = (x + 2) f_a and f_a = g^2, whose Gram matrix is singular wherever the constraints hold.
RankReport generic_rank(const Model& model);

}  // namespace impactgen
