// @file rank_check.hpp: detects constraints that are redundant (or contacts that cannot be
// struck) at every configuration, by exact-rational sampling at random generic points.
#pragma once

#include <optional>
#include <vector>

#include "model_ir.hpp"

namespace impactgen {

struct RankReport {
  std::optional<std::size_t> first_dependent_constraint;  // index into Model::constraints
  std::vector<std::size_t> unstrikeable_contacts;         // indices into Model::contacts
};

// samples the gradients at random configurations (default parameters, 40 digits); a row counts
// as dependent only when it is dependent at every sample that could be evaluated
RankReport generic_rank(const Model& model);

}  // namespace impactgen
