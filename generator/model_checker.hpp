// @file model_checker.hpp: parsed model -> checked model IR (names, expressions, masses, rank).
#pragma once

#include <optional>
#include <string>

#include "diagnostics.hpp"
#include "model_ir.hpp"
#include "model_reader.hpp"
#include "scene_selection.hpp"

namespace impactgen {

// validates everything about the model that does not need the impact formulas; collects errors
std::optional<Model> check_model(const ParsedModel& parsed, const std::string& source_name,
                                 const std::string& source_text, Diagnostics& diags);

// reads and checks a model file in one go (reader + checker), narrowed to `scene` (checked at
// the frozen values); diags carries the file name
std::optional<Model> load_model(const std::string& path, Diagnostics& diags,
                                const SceneSelection& scene = {});

// names that a user may not give to anything (C++ keywords, functions, constants, reserved)
bool is_reserved_name(const std::string& name, std::string* why = nullptr);

}  // namespace impactgen
