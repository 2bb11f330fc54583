// @file model_checker.hpp: parsed model -> checked model IR (names, expressions, masses, rank).
#pragma once

#include <optional>
#include <string>

#include "impactgen/model/diagnostics.hpp"
#include "impactgen/model/model_ir.hpp"
#include "impactgen/model/model_reader.hpp"
#include "impactgen/model/scene_selection.hpp"

namespace impactgen {

// validates everything about the model that needs neither sampling nor the impact formulas
// (the rank checks are analysis/); collects errors
std::optional<Model> check_model(const ParsedModel& parsed, const std::string& source_name,
                                 const std::string& source_text, Diagnostics& diags);

// where a name ends up in generated code: the namespace (global scope), a member of
// Parameters<Scalar>, or scoped elsewhere (enumerators, suffixes of routine names, strings)
enum class NameScope { model_namespace, parameter_member, other };

// names that a user may not give to a thing of `scope`: C++ keywords and reserved forms, the
// expression language's words, macros of common headers; global C names for the namespace
bool is_reserved_name(const std::string& name, std::string* why = nullptr,
                      NameScope scope = NameScope::other);

}  // namespace impactgen
