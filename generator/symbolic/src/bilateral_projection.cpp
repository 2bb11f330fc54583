// @file bilateral_projection.cpp: strategy names and the factory of projections.
#include "impactgen/symbolic/bilateral_projection.hpp"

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
