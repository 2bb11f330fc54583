// @file cxx_names.hpp: C++ facts about identifiers that decide which model names generated code
// can use: keywords, object-like macros of common C/C++ headers, global C names.
#pragma once

#include <string>
#include <string_view>

namespace impactgen {

// a C++20 keyword or alternative token (and, or, ...), or final/override/import/module
bool is_cxx_keyword(std::string_view name);

// an object-like macro that the C/C++ headers of a host or Cortex-M build define (M_PI, NULL,
// HUGE_VAL, linux under gnu++17, ...): it would be replaced wherever the name appears
bool is_header_macro(std::string_view name);

// a name those headers declare at global scope (floor, y0, size_t, exit, ...): a namespace of
// that name would clash with it
bool is_global_c_name(std::string_view name);

}  // namespace impactgen
