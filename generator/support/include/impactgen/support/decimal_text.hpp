// @file decimal_text.hpp: exact rationals as text: "-3/5", or correctly rounded decimal
// scientific notation ("3.33e-1"), for generated literals and the reference's output.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace impactgen {

// exact text of a rational ("-3/5")
std::string rational_text(const GiNaC::numeric& value);

// correctly rounded (half up) decimal scientific text of a rational, `digits` significant digits
std::string decimal_literal(const GiNaC::numeric& value, int digits);

}  // namespace impactgen
