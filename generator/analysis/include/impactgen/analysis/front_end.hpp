// @file front_end.hpp: the front end in one call: the file read with its limits, the TOML reader
// (model/), the checker (model/), the generic rank analysis (rank_check) and the scene.
#pragma once

#include <optional>
#include <string>

#include "impactgen/model/diagnostics.hpp"
#include "impactgen/model/model_ir.hpp"
#include "impactgen/model/model_reader.hpp"
#include "impactgen/model/scene_selection.hpp"

namespace impactgen {

// check_model, then check_generic_rank: every check a model gets before the symbolic stage
std::optional<Model> check_and_analyse_model(const ParsedModel& parsed,
                                             const std::string& source_name,
                                             const std::string& source_text, Diagnostics& diags);

// reads and checks a model file in one go, narrowed to `scene` (checked at the frozen values);
// diags carries the file name
std::optional<Model> load_model(const std::string& path, Diagnostics& diags,
                                const SceneSelection& scene = {});

}  // namespace impactgen
