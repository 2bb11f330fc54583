// @file bilateral_projection.cpp: strategy names, the automatic choice and the factory.
#include "bilateral_projection.hpp"

namespace impactgen {

const char* to_string(Strategy strategy) {
  switch (strategy) {
    case Strategy::cofactor:
      return "cofactor";
    case Strategy::qr:
      return "qr";
    case Strategy::householder:
      return "householder";
  }
  return "cofactor";
}

std::optional<StrategyChoice> parse_strategy_choice(std::string_view name) {
  if (name == "auto") return StrategyChoice::automatic;
  if (name == "cofactor") return StrategyChoice::cofactor;
  if (name == "qr") return StrategyChoice::qr;
  if (name == "householder") return StrategyChoice::householder;
  return std::nullopt;
}

Strategy resolve_strategy(StrategyChoice choice, std::size_t bilateral_rows) {
  switch (choice) {
    case StrategyChoice::cofactor:
      return Strategy::cofactor;
    case StrategyChoice::qr:
      return Strategy::qr;
    case StrategyChoice::householder:
      return Strategy::householder;
    case StrategyChoice::automatic:
      break;
  }
  // several rows: build_symbolic_model (strategy_choice.cpp) picks qr or householder by
  // estimated cost before it gets here; qr is the square-root free fallback
  return bilateral_rows <= 1 ? Strategy::cofactor : Strategy::qr;
}

std::unique_ptr<BilateralProjection> make_projection(Strategy strategy, const ProjectionInputs& in,
                                                     Definitions& defs) {
  switch (strategy) {
    case Strategy::qr:
      return make_qr_projection(in, defs);
    case Strategy::householder:
      return make_householder_projection(in, defs);
    case Strategy::cofactor:
      break;
  }
  return make_cofactor_projection(in, defs);
}

}  // namespace impactgen
