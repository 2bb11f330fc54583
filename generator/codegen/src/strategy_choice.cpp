// @file strategy_choice.cpp: the automatic strategy by estimated cost of the impact routines.
// It compiles the routines (expression_dag) ahead of the emitter: the choice depends on what
// CSE makes of each form, which only compiling shows.
#include "impactgen/codegen/strategy_choice.hpp"

#include "impactgen/codegen/expression_dag.hpp"

namespace impactgen {

std::size_t estimated_impact_cost(const Model& model, const SymbolicModel& symbolic) {
  InputNames inputs;  // any distinct names: only the counts matter
  for (std::size_t i = 0; i < model.coordinates.size(); ++i) {
    inputs[model.coordinates[i].position] = "q" + std::to_string(i);
    inputs[model.coordinates[i].velocity] = "v" + std::to_string(i);
  }
  for (const Parameter& p : model.parameters) inputs[p.symbol] = "p_" + p.name;
  inputs[model.time] = "t";
  std::size_t cost = 0;
  for (const SymbolicContact& contact : symbolic.contacts) {
    const ContactImpact& imp = contact.impact;
    std::vector<NamedOutput> outputs = {{"mu", imp.mu}, {"gamma", imp.normal_velocity_after}};
    for (std::size_t i = 0; i < imp.velocities_after.size(); ++i)
      outputs.push_back({"v" + std::to_string(i), imp.velocities_after[i]});
    for (std::size_t a = 0; a < imp.multipliers.size(); ++a)
      outputs.push_back({"l" + std::to_string(a), imp.multipliers[a]});
    const CompiledRoutine r = compile_routine({outputs}, inputs, symbolic.definitions.by_symbol,
                                              symbolic.definitions.grouped);
    cost += r.op_count;
    for (const auto& phase : r.phases)
      for (const Statement& s : phase)
        for (std::size_t at = s.rhs.find("sqrt("); at != std::string::npos;
             at = s.rhs.find("sqrt(", at + 1))
          cost += kSqrtCost;
  }
  return cost;
}

std::optional<StrategyChoice> parse_strategy_choice(std::string_view name) {
  if (name == "auto") return StrategyChoice::automatic;
  if (name == "cofactor") return StrategyChoice::cofactor;
  if (name == "qr") return StrategyChoice::qr;
  if (name == "householder") return StrategyChoice::householder;
  return std::nullopt;
}

SymbolicModel choose_symbolic_model(const Model& model, StrategyChoice choice) {
  switch (choice) {
    case StrategyChoice::cofactor:
      return build_symbolic_model(model, Strategy::cofactor);
    case StrategyChoice::qr:
      return build_symbolic_model(model, Strategy::qr);
    case StrategyChoice::householder:
      return build_symbolic_model(model, Strategy::householder);
    case StrategyChoice::automatic:
      break;
  }
  if (model.constraints.size() + model.velocity_constraints.size() <= 1)
    return build_symbolic_model(model, Strategy::cofactor);
  SymbolicModel qr = build_symbolic_model(model, Strategy::qr);
  SymbolicModel householder = build_symbolic_model(model, Strategy::householder);
  return estimated_impact_cost(model, householder) < estimated_impact_cost(model, qr)
             ? std::move(householder)
             : std::move(qr);
}

}  // namespace impactgen
