// @file mass_matrix_check.hpp: refuses a format v2 model whose mass matrix M(q) is singular at
// every sampled configuration (a coordinate that moves no mass independently of the others).
#pragma once

#include <optional>

#include "impactgen/model/diagnostics.hpp"
#include "impactgen/model/model_ir.hpp"

namespace impactgen {

// The first coordinate whose LDL^T pivot of M vanishes (relative to M_jj) at every one of
// several random configurations (default parameters, 40 digits): coordinate j then moves no
// mass that coordinates 0..j-1 do not already move. nullopt when M is regular somewhere (or
// the model is v1, whose M is the positive diagonal of masses).
std::optional<std::size_t> singular_mass_coordinate(const Model& model);

// reports singular_mass_coordinate as an error at that coordinate; false when there was one
bool check_mass_matrix(const Model& model, Diagnostics& diags);

}  // namespace impactgen
