// @file fuzz_generate.hpp: the generate path of a fuzz input past the checker: the symbolic stage
// and the header writer on an accepted model, and the headers kept for a compiler
// (docs/reliability.md, "Fuzzing").
#pragma once

#include <string>

#include "impactgen/model/model_ir.hpp"

namespace impactgen_fuzz {

// Runs what `impactgen generate` runs after the checker (the automatic strategy choice, the
// symbolic stage, emit_header) on an accepted model no larger than the bounds of
// fuzz_generate.cpp, and aborts when it throws (the checker accepted the model, so any exception
// is a bug), or when the header is empty or differs between two writes. When the environment
// variable IMPACTGEN_FUZZ_HEADERS names a directory, the header and the model text are saved
// there as <hash>.hpp and <hash>.toml (hash: FNV-1a 64 of the header), or in a ring of
// IMPACTGEN_FUZZ_HEADERS_RING files, for fuzz/compile_headers.sh.
void check_generate_path(const impactgen::Model& model, const std::string& model_text);

}  // namespace impactgen_fuzz
