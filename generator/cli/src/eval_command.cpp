// @file eval_command.cpp: `impactgen eval` (see the header): the model, the struck contacts,
// the state and its check; the JSON itself is eval_report.cpp's.
#include "impactgen/cli/eval_command.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

#include "impactgen/analysis/front_end.hpp"
#include "impactgen/cli/eval_report.hpp"
#include "impactgen/cli/usage.hpp"
#include "impactgen/reference/state_check.hpp"
#include "impactgen/reference/state_file.hpp"
#include "impactgen/support/bounded_read.hpp"
#include "impactgen/support/decimal_text.hpp"
#include "impactgen/support/input_limits.hpp"

namespace impactgen {
namespace {

// the indices of the contacts `eval` strikes: those named, or those of the impact set; each
// once, at most kMaxSimultaneousContacts. False (after printing the error) when one is unknown.
bool struck_contacts(const Model& model, const std::string& model_path,
                     const std::string& impact_name, std::vector<std::string>& contact_names,
                     std::vector<std::size_t>& contacts) {
  if (!impact_name.empty()) {
    auto set = std::find_if(model.impacts.begin(), model.impacts.end(),
                            [&](const ImpactSet& s) { return s.name == impact_name; });
    if (set == model.impacts.end()) {
      std::cerr << model_path << ": error: no impact set named '" << impact_name << "'\n";
      return false;
    }
    for (std::size_t c : set->contacts) contact_names.push_back(model.contacts[c].name);
  }
  for (const std::string& name : contact_names) {
    std::size_t c = 0;
    while (c < model.contacts.size() && model.contacts[c].name != name) ++c;
    if (c == model.contacts.size()) {
      std::string known;
      for (const auto& k : model.contacts) known += (known.empty() ? "" : ", ") + k.name;
      std::cerr << model_path << ": error: no contact named '" << name << "' (contacts: " << known
                << ")\n";
      return false;
    }
    if (std::find(contacts.begin(), contacts.end(), c) != contacts.end()) {
      std::cerr << model_path << ": error: contact '" << name
                << "' is given twice: name each struck contact once\n";
      return false;
    }
    contacts.push_back(c);
  }
  if (contacts.size() > limits::kMaxSimultaneousContacts) {
    std::cerr << model_path << ": error: " << contacts.size()
              << " contacts struck at once, more than the limit of "
              << limits::kMaxSimultaneousContacts
              << " (kMaxSimultaneousContacts, see Limits in docs/model-format.md)\n";
    return false;
  }
  return true;
}

// reads and parses the state file with its size limit; nullopt after printing the error
std::optional<ExactState> read_state_file(const std::string& state_path, const Model& model) {
  std::string state_text, error;
  std::error_code size_error;  // a huge regular file is refused before it is read
  const auto state_size = std::filesystem::file_size(state_path, size_error);
  const ReadStatus status = !size_error && state_size > limits::kMaxStateFileBytes
                                ? ReadStatus::too_large
                                : read_bounded(state_path, limits::kMaxStateFileBytes,
                                               state_text);  // a file that grows
  if (status == ReadStatus::too_large) {
    const std::string limit = std::to_string(limits::kMaxStateFileBytes);
    std::cerr << state_path << ":1:1: error: the state file has "
              << (size_error
                      ? "more than the limit of " + limit + " bytes"
                      : std::to_string(state_size) + " bytes, more than the limit of " + limit)
              << " (kMaxStateFileBytes, see Limits in docs/model-format.md)\n";
    return std::nullopt;
  }
  if (status == ReadStatus::cannot_open) {
    std::cerr << state_path << ": error: cannot open the state file\n";
    return std::nullopt;
  }
  if (status == ReadStatus::not_regular) {
    std::cerr << state_path << ": error: " << not_regular_message("the state file") << "\n";
    return std::nullopt;
  }
  SourcePos at;
  auto state = read_state(state_text, model, error, &at);
  if (!state)
    std::cerr << state_path << ":" << at.line << ":" << at.column << ": error: " << error << "\n";
  return state;
}

}  // namespace

int run_eval(const std::string& model_path, std::vector<std::string> contact_names,
             const std::string& impact_name, const EvalOptions& options) {
  const std::string& state_path = options.state_path;
  const int digits = options.digits;
  Diagnostics diags(model_path);
  SceneSelection frozen_only;  // the contacts struck are chosen below, not by the scene
  frozen_only.frozen = options.frozen;
  auto model = load_model(model_path, diags, frozen_only);
  std::cerr << diags.warnings_text();
  if (!model) return report_diagnostics(diags);
  std::vector<std::size_t> contacts;
  if (!struck_contacts(*model, model_path, impact_name, contact_names, contacts)) return 1;
  const std::optional<ExactState> state = read_state_file(state_path, *model);
  if (!state) return 1;
  // an inadmissible state (constraints, velocity rows, struck gaps) is refused before the impact
  StateResiduals residuals;
  try {
    residuals = state_residuals(*model, contacts, *state, digits);
  } catch (const std::exception& e) {
    std::cerr << state_path << ": error: " << e.what() << "\n";
    return 1;
  }
  if (options.check_state) {
    const std::string violation = state_check_error(residuals, options.state_tolerance);
    if (!violation.empty()) {
      std::cerr << state_path << ": error: " << violation << "\n";
      return 1;
    }
  }
  nlohmann::ordered_json out;
  out["model"] = model->name;
  out["digits"] = digits;
  if (!model->frozen.empty()) {  // --freeze: the values the whole evaluation used
    nlohmann::ordered_json frozen = nlohmann::ordered_json::object();
    for (const FrozenValue& f : model->frozen) frozen[f.name] = rational_text(f.value);
    out["frozen"] = frozen;
  }
  const EvalInputs inputs{&*model, contacts, contact_names, impact_name, &*state, digits};
  try {
    if (contacts.size() == 1 && impact_name.empty())
      add_single_contact_impact(inputs, out);
    else
      add_simultaneous_impact(inputs, out);
  } catch (const std::exception& e) {
    std::cerr << state_path << ": error: " << e.what() << "\n";
    return 1;
  }
  out["state_residuals"] = residuals_json(residuals, digits);
  out["state_residuals"]["checked"] = options.check_state;
  out["state_residuals"]["tolerance"] = options.state_tolerance;
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace impactgen
