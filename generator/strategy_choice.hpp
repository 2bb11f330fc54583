// @file strategy_choice.hpp: the automatic strategy. For two or more bilateral rows both
// orthogonal forms are built and the one whose impact routines are estimated cheaper is kept.
#pragma once

#include "symbolic_impact.hpp"

namespace impactgen {

// Estimated cost of a model's impact routines: their operation count plus kSqrtCost per
// square root (a square root and the division after it are a long dependency on the hot path;
// 40 fits the chains and the models/ of docs/benchmarks.md).
inline constexpr std::size_t kSqrtCost = 40;
std::size_t estimated_impact_cost(const Model& model, const SymbolicModel& symbolic);

// cofactor for at most one bilateral row; otherwise qr or householder, whichever
// estimated_impact_cost finds cheaper (ties: qr, square-root free)
SymbolicModel build_automatic_symbolic_model(const Model& model);

}  // namespace impactgen
