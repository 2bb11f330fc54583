// @file model_files.hpp: loading a model file of the source tree (models/, tests/models/scenes/)
// in a test, through the generator's front end (impactgen::analysis), so that the tests that
// read models need no loader of their own.
#pragma once

#include <stdexcept>
#include <string>

#include "impactgen/analysis/front_end.hpp"
#include "impactgen/model/diagnostics.hpp"

namespace impactgen_test {

// The model file at IMPACTGEN_SOURCE_DIR/<relative> (e.g. "models/ball_floor.toml"), loaded and
// checked; a file that does not load throws its diagnostics, so the test fails with them.
inline impactgen::Model load_source_model(const std::string& relative) {
  impactgen::Diagnostics diags(relative);
  auto model = impactgen::load_model(std::string(IMPACTGEN_SOURCE_DIR) + "/" + relative, diags);
  if (!model) throw std::runtime_error(diags.to_string());
  return *model;
}

// models/<stem>.toml, an example model
inline impactgen::Model load_example_model(const std::string& stem) {
  return load_source_model("models/" + stem + ".toml");
}

}  // namespace impactgen_test
