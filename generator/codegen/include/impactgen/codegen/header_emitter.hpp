// @file header_emitter.hpp: the C++ printer. Model IR + symbolic formulas -> one C++17 header.
#pragma once

#include <string>

#include "impactgen/model/model_ir.hpp"
#include "impactgen/symbolic/symbolic_impact.hpp"

namespace impactgen {

// How a header is named and what the banner records of the command line.
struct EmitOptions {
  std::string suffix;               // appended to the namespace (and, by the caller, the file)
  bool strategy_requested = false;  // --strategy given (else the automatic choice)
  std::string scene_flags;          // --contact/--impact/--freeze as given, for the banner
};

// Writes the whole header text; deterministic bytes for the same model file and generator.
std::string emit_header(const Model& model, const SymbolicModel& symbolic,
                        const EmitOptions& options = {});

}  // namespace impactgen
