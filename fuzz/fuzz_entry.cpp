// @file fuzz_entry.cpp: one fuzz input through the model reader, the checker, the generate path
// (fuzz_generate.cpp) and eval's state reader, with the contracts the project promises checked
// after each stage (docs/reliability.md, "Fuzzing"): nothing crashes or throws where the command
// line would not catch it, a refusal carries at least one `FILE:LINE:COL: error:`, an acceptance
// carries none, an accepted model is consistent (indices in range, masses positive and
// restitutions in [0, 1] at the defaults) and gives a header, and a read state fits its model
// with no NaN among its relative residuals, its refusal with a LINE:COL.
#include "fuzz_entry.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_generate.hpp"
#include "impactgen/analysis/front_end.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/model/model_reader.hpp"
#include "impactgen/reference/state_check.hpp"
#include "impactgen/reference/state_file.hpp"

namespace {

using impactgen::Diagnostics;

constexpr const char* kFileName = "fuzz.toml";
constexpr int kEvalDigits = 50;  // eval's default --digits

// reports a broken contract and aborts, so that libFuzzer keeps the input as a crash
[[noreturn]] void contract_broken(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "impactgen fuzz: contract broken: %s\n%s\n", what.c_str(), detail.c_str());
  std::fflush(stderr);
  std::abort();
}

// a stage's verdict agrees with its diagnostics: refused with errors, each with a position and a
// message; accepted without any
void check_diagnostics(const char* stage, bool accepted, const Diagnostics& diags) {
  if (accepted && diags.has_errors())
    contract_broken(std::string(stage) + " accepted the input but reported errors",
                    diags.to_string());
  if (!accepted && !diags.has_errors())
    contract_broken(std::string(stage) + " refused the input without an error", diags.to_string());
  for (const impactgen::Diagnostic& d : diags.items()) {
    if (d.pos.line == 0 || d.pos.column == 0)
      contract_broken(std::string(stage) + " reported an error without LINE:COL",
                      Diagnostics::format(d));
    if (d.message.empty())
      contract_broken(std::string(stage) + " reported an empty error", Diagnostics::format(d));
  }
}

// a number as GiNaC prints it, for the messages
std::string text_of(const GiNaC::numeric& x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

// the value of a parameter expression at the defaults, at high precision; nullopt when it is not
// a real number there (the checker's business, not this oracle's)
std::optional<GiNaC::numeric> value_at_defaults(const impactgen::Model& model, const GiNaC::ex& e) {
  GiNaC::exmap defaults;
  for (const impactgen::Parameter& p : model.parameters) defaults[p.symbol] = p.default_value;
  const long saved = GiNaC::Digits;
  GiNaC::Digits = 2L * kEvalDigits;
  std::optional<GiNaC::numeric> out;
  try {
    const GiNaC::ex v = e.subs(defaults).evalf();
    if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real())
      out = GiNaC::ex_to<GiNaC::numeric>(v);
  } catch (const std::exception&) {
  }
  GiNaC::Digits = saved;
  return out;
}

// an accepted model is what later stages may rely on: indices in range, masses > 0 and
// restitutions in [0, 1] at the defaults
void check_model_ir(const impactgen::Model& model, const std::string& text) {
  for (const impactgen::Point& p : model.points) {
    for (std::size_t c : p.coordinates)
      if (c >= model.coordinates.size()) contract_broken("a point's coordinate out of range", text);
    const auto mass = value_at_defaults(model, p.mass);
    if (mass && !mass->is_positive())
      contract_broken("accepted a mass that is not positive at the defaults: point '" + p.name +
                          "', mass " + text_of(*mass),
                      text);
  }
  for (const impactgen::Coordinate& c : model.coordinates)
    if (!model.generalized && c.point >= model.points.size())
      contract_broken("a coordinate's point out of range", text);
  for (const impactgen::Body& b : model.bodies) {
    const auto mass = value_at_defaults(model, b.mass);
    if (mass && !mass->is_positive())
      contract_broken("accepted a mass that is not positive at the defaults: body '" + b.name +
                          "', mass " + text_of(*mass),
                      text);
  }
  const std::size_t n = model.coordinates.size();
  bool square = model.mass_matrix.size() == n;
  for (const auto& row : model.mass_matrix) square = square && row.size() == n;
  if (!square) contract_broken("the mass matrix is not n x n", text);
  for (const impactgen::ConstraintExpr& contact : model.contacts) {
    const auto e = value_at_defaults(model, contact.restitution);
    if (e && (e->is_negative() || *e > 1))
      contract_broken("accepted a restitution outside [0, 1] at the defaults: contact '" +
                          contact.name + "', e = " + text_of(*e),
                      text);
  }
  for (const impactgen::ImpactSet& set : model.impacts)
    for (std::size_t c : set.contacts)
      if (c >= model.contacts.size()) contract_broken("an impact set's contact out of range", text);
}

// the contacts eval would strike in a fuzz run: the first impact set's, else the first contact
std::vector<std::size_t> struck_contacts(const impactgen::Model& model) {
  if (!model.impacts.empty()) return model.impacts.front().contacts;
  if (!model.contacts.empty()) return {0};
  return {};
}

// eval's state stage on an accepted model: read_state, then the residuals (whose exceptions eval
// reports as errors), the JSON of the residuals and the state check (which eval does not guard)
void run_state(const impactgen::Model& model, const std::string& state_text) {
  std::string error;
  impactgen::SourcePos at;
  const std::optional<impactgen::ExactState> state =
      impactgen::read_state(state_text, model, error, &at);
  if (!state) {
    if (error.empty()) contract_broken("read_state refused the state without an error", state_text);
    if (at.line == 0 || at.column == 0)
      contract_broken("read_state refused the state without LINE:COL: " + error, state_text);
    return;
  }
  if (!error.empty()) contract_broken("read_state accepted the state with an error: " + error, "");
  if (state->positions.size() != model.coordinates.size() ||
      state->velocities.size() != model.coordinates.size() ||
      state->parameters.size() != model.parameters.size())
    contract_broken("read_state returned a state of the wrong size", state_text);
  const std::vector<std::size_t> contacts = struck_contacts(model);
  if (contacts.empty()) return;
  impactgen::StateResiduals residuals;
  try {
    residuals = impactgen::state_residuals(model, contacts, *state, kEvalDigits);
  } catch (const std::exception&) {
    return;  // eval reports it as STATE: error: ... (the message is eval's business)
  }
  for (const impactgen::StateResidual& row : residuals.rows)
    if (!(row.relative >= 0))
      contract_broken("a relative residual that is NaN or negative: " + impactgen::describe(row),
                      state_text);
  (void)impactgen::residuals_json(residuals, kEvalDigits).dump(2);
  (void)impactgen::state_check_error(residuals, 1e-9);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t split = input.find(impactgen_fuzz::kStateSeparator);
  const std::string model_text = input.substr(0, split);
  Diagnostics diags(kFileName);
  const std::optional<impactgen::ParsedModel> parsed = impactgen::read_model(model_text, diags);
  check_diagnostics("read_model", parsed.has_value(), diags);
  if (!parsed) return 0;
  const std::optional<impactgen::Model> model =
      impactgen::check_and_analyse_model(*parsed, kFileName, model_text, diags);
  check_diagnostics("check_model", model.has_value(), diags);
  if (!model) return 0;
  check_model_ir(*model, model_text);
  impactgen_fuzz::check_generate_path(*model, model_text);
  if (split != std::string::npos)
    run_state(*model, input.substr(split + impactgen_fuzz::kStateSeparator.size()));
  return 0;
}
