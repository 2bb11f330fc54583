// @file bilateral_projection.cpp: strategy names, the automatic choice and the factory.
#include "bilateral_projection.hpp"

namespace impactgen {

const char* to_string(Strategy strategy) { return strategy == Strategy::qr ? "qr" : "cofactor"; }

Strategy resolve_strategy(StrategyChoice choice, std::size_t bilateral_rows) {
  switch (choice) {
    case StrategyChoice::cofactor:
      return Strategy::cofactor;
    case StrategyChoice::qr:
      return Strategy::qr;
    case StrategyChoice::automatic:
      break;
  }
  return bilateral_rows <= 1 ? Strategy::cofactor : Strategy::qr;
}

std::unique_ptr<BilateralProjection> make_projection(Strategy strategy, const ProjectionInputs& in,
                                                     Definitions& defs) {
  return strategy == Strategy::qr ? make_qr_projection(in, defs)
                                  : make_cofactor_projection(in, defs);
}

}  // namespace impactgen
