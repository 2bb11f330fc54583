// @file mass_matrix_impact.cpp: explicit instantiations of the dynamic-size impact routines with
// a dense mass matrix (mass_matrix_impact.hpp).
#include "impactgen/mass_matrix_impact.hpp"

namespace impactgen {

IMPACTGEN_MASS_MATRIX_IMPACT_INSTANTIATION(, float)
IMPACTGEN_MASS_MATRIX_IMPACT_INSTANTIATION(, double)
IMPACTGEN_MASS_MATRIX_IMPACT_INSTANTIATION(, long double)

}  // namespace impactgen
