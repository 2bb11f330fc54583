// @file strategy_choice.hpp: the strategy a user asks for, and the automatic choice. For two or
// more bilateral rows both orthogonal forms are built and the one whose impact routines compile
// cheaper is kept, so the choice lives here, after the symbolic stage and with the compiler.
#pragma once

#include <optional>
#include <string_view>

#include "impactgen/symbolic/symbolic_impact.hpp"

namespace impactgen {

// The strategy requested on the command line; `automatic` resolves per model.
enum class StrategyChoice { automatic, cofactor, qr, householder };

// the choice a command line names: "auto", "cofactor", "qr" or "householder"; nullopt otherwise
std::optional<StrategyChoice> parse_strategy_choice(std::string_view name);

// Estimated cost of a model's impact routines: their operation count plus kSqrtCost per
// square root (a square root and the division after it are a long dependency on the hot path;
// 40 fits the chains and the models/ of docs/benchmarks.md).
inline constexpr std::size_t kSqrtCost = 40;
std::size_t estimated_impact_cost(const Model& model, const SymbolicModel& symbolic);

// the symbolic model for `choice`: a named strategy as asked; automatic gives cofactor for at
// most one bilateral row (both forms coincide up to rounding and the closed form is cheaper),
// otherwise qr or householder, whichever estimated_impact_cost finds cheaper (ties: qr, square
// root free)
SymbolicModel choose_symbolic_model(const Model& model, StrategyChoice choice);

}  // namespace impactgen
