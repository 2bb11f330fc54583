// @file version.hpp: the generator's version; generated headers require the matching runtime.
#pragma once

#define IMPACTGEN_VERSION_STRING "0.4.0"
// must equal IMPACTGEN_RUNTIME_VERSION in runtime/include/impactgen/impact_types.hpp
#define IMPACTGEN_GENERATOR_RUNTIME_VERSION 400
