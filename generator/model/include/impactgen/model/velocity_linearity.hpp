// @file velocity_linearity.hpp: whether a velocity constraint is exactly affine in the rates
// dot(x), decided from its structure (never by sampling or by derivatives of nonsmooth
// functions, which abs(dot(x)) or sqrt(dot(x)^2) would fool: their second derivatives vanish
// wherever they are defined).
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace impactgen {

// True when `e` is provably c(q, t) + sum_i a_i(q, t) v_i for the symbols `rates` (v_i): a
// polynomial in them (sums, products, powers with nonnegative integer exponents; every function,
// quotient or other power free of them) whose second derivatives in them vanish identically
// (polynomial arithmetic, exact). False for anything else, linear or not, which the checker
// refuses: the generated code needs the coefficients a_i and the offset c exactly.
bool is_affine_in(const GiNaC::ex& e, const std::vector<GiNaC::ex>& rates);

}  // namespace impactgen
