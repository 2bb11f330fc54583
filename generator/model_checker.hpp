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

// where a name ends up in generated code: the namespace (global scope), a member of
// Parameters<Scalar>, or scoped elsewhere (enumerators, suffixes of routine names, strings)
enum class NameScope { model_namespace, parameter_member, other };

// names that a user may not give to a thing of `scope`: C++ keywords and reserved forms, the
// expression language's words, macros of common headers; global C names for the namespace
bool is_reserved_name(const std::string& name, std::string* why = nullptr,
                      NameScope scope = NameScope::other);

}  // namespace impactgen
