// @file usage.hpp: the command line's help text and the way its errors end a run.
#pragma once

#include "impactgen/model/diagnostics.hpp"

namespace impactgen {

// the text of `impactgen --help`
const char* usage_text();

// prints the diagnostics of a failed stage and returns the exit code for errors (1)
int report_diagnostics(const Diagnostics& diags);

}  // namespace impactgen
