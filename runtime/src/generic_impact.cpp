// @file generic_impact.cpp: explicit instantiations of the dynamic-size generic impact routines.
#include "impactgen/generic_impact.hpp"

namespace impactgen {

IMPACTGEN_GENERIC_IMPACT_INSTANTIATION(, float)
IMPACTGEN_GENERIC_IMPACT_INSTANTIATION(, double)
IMPACTGEN_GENERIC_IMPACT_INSTANTIATION(, long double)

}  // namespace impactgen
