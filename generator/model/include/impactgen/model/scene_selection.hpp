// @file scene_selection.hpp: narrows a model to what one scene needs: the routines of the named
// contacts and impact sets only, and frozen parameters folded into the code as exact constants.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "impactgen/model/diagnostics.hpp"
#include "impactgen/model/model_ir.hpp"
#include "impactgen/model/model_reader.hpp"

namespace impactgen {

// `--freeze NAME` (at its default) or `--freeze NAME=VALUE` (an exact number: 2, 0.1, 3/5)
struct FrozenParameter {
  std::string name;
  std::optional<std::string> value;
};

// What `generate --contact/--impact/--freeze` asked for; empty means the whole model.
struct SceneSelection {
  std::vector<std::string> contacts;  // keep these contacts' routines
  std::vector<std::string> impacts;   // keep these impact sets (and their contacts)
  std::vector<FrozenParameter> frozen;

  bool empty() const { return contacts.empty() && impacts.empty() && frozen.empty(); }
  // the options as command-line flags, for the banner (" --contact wall --freeze m=1")
  std::string flags() const;
};

// parses the argument of --freeze (NAME or NAME=VALUE); false when it is not of that form
bool parse_frozen_parameter(const std::string& argument, FrozenParameter& out);

// Sets the default of every parameter frozen at a given value to that value, so that the
// checker validates masses, restitutions and ranks at the values the code will have. Errors
// (unknown parameter, a value that is not an exact number) name the option.
bool apply_frozen_values(ParsedModel& parsed, const SceneSelection& scene, Diagnostics& diags);

// Keeps the named contacts and impact sets (with the contacts of those sets; with no names, all
// of them) and substitutes every frozen parameter by its exact value, removing it from the
// parameters. Errors name the option and list what the model has.
bool select_scene(Model& model, const SceneSelection& scene, Diagnostics& diags);

}  // namespace impactgen
