// @file symbolic_functions.hpp: GiNaC functions the symbolic stage builds that model files cannot
// name: they exist for the generated arithmetic (printed by expression_dag.cpp).
#pragma once

#include <ginac/ginac.h>

namespace impactgen {

// copysign(magnitude, sign): |magnitude| with the sign of `sign` (+ for +0), as std::copysign;
// a Householder reflector picks its sign with it so that x_p - alpha never cancels
DECLARE_FUNCTION_2P(copysign)

}  // namespace impactgen
