// @file main.cpp: the impactgen command line (generate headers, evaluate a reference impact).
#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "bounded_read.hpp"
#include "header_emitter.hpp"
#include "impactgen/generic_impact.hpp"
#include "impactgen/multi_contact.hpp"
#include "input_limits.hpp"
#include "model_checker.hpp"
#include "reference_impact.hpp"
#include "scene_selection.hpp"
#include "state_check.hpp"
#include "state_file.hpp"
#include "symbolic_impact.hpp"
#include "version.hpp"

namespace {

constexpr const char* kUsage = R"(Usage:
  impactgen generate MODEL.toml... -o DIR [--strategy S] [--suffix X]
                     [--contact NAME]... [--impact SET]... [--freeze PARAM[=VALUE]]...
                                             compile model files into DIR/<model file stem>X.hpp
  impactgen eval MODEL.toml (--contact NAME... | --impact SET) --state STATE.json [--digits N]
                 [--state-tolerance TOL | --no-state-check]
                                             print the impact at STATE as JSON: the reference
                                             (exact or CLN, N digits, default 50) and the generic
                                             double-precision path; several contacts use the
                                             two-phase law and report both phases
  impactgen --help | --version

Options:
  -o DIR, --out DIR, --out=DIR   output directory (generate); created if missing
  --strategy S                   how generated routines evaluate the projection (generate):
                                 auto (default: cofactor for at most one bilateral row, else
                                 the cheaper of qr and householder), cofactor (the paper's closed form, error ~ cond(J)^2 u),
                                 qr (unrolled MGS, error ~ cond(J) u) or householder
                                 (Householder QR following the sparsity, error ~ cond(J) u)
  --suffix X                     appended to the file stem and the namespace (generate), to
                                 include several strategies of one model in one program
  --contact NAME                 generate: emit only this contact's routines (repeatable);
                                 eval: a contact struck, repeat it for simultaneous contacts
  --impact SET                   generate: emit only this [impacts] set's routine and its
                                 contacts' (repeatable); eval: the contacts of that set
  --freeze PARAM[=VALUE]         generate: fold the parameter into the code as an exact
                                 constant, its default or VALUE (2, 0.1, 3/5); it leaves
                                 Parameters and the code is simplified with it
  --state-tolerance TOL          eval: the largest relative state residual accepted
                                 (constraints, velocity constraints, struck contacts' gaps;
                                 default 1e-9, see docs/generated-api.md)
  --no-state-check               eval: report the residuals but accept any state
  --state FILE                   JSON: {"positions": {...}, "velocities": {...},
                                 "parameters": {...}, "t": ...} (parameters and t optional)
  --digits N                     significant digits of the reference (eval), 10..1000

Errors are reported as FILE:LINE:COL: error: MESSAGE; on any error nothing is written.
)";

// prints the diagnostics of a failed stage and returns the exit code for errors
int report(const impactgen::Diagnostics& diags) {
  std::cerr << diags.to_string();
  return 1;
}

// what `generate` was asked for beyond the files
struct GenerateOptions {
  impactgen::StrategyChoice strategy = impactgen::StrategyChoice::automatic;
  std::string suffix;
  impactgen::SceneSelection scene;
};

// what `eval` was asked for beyond the model and the contacts
struct EvalOptions {
  std::string state_path;
  int digits = 50;
  double state_tolerance = 1e-9;
  bool check_state = true;
};

// loads, checks and compiles one model to header text
bool compile_model(const std::string& path, const GenerateOptions& options, std::string& header,
                   impactgen::Diagnostics& diags) {
  auto model = impactgen::load_model(path, diags, options.scene);
  if (!model) return false;
  try {
    const impactgen::SymbolicModel symbolic =
        impactgen::build_symbolic_model(*model, options.strategy);
    header = impactgen::emit_header(
        *model, symbolic,
        {options.suffix, options.strategy != impactgen::StrategyChoice::automatic,
         options.scene.flags()});
  } catch (const std::exception& e) {
    diags.error({}, e.what());
    return false;
  }
  return true;
}

// compiles every model, then writes all their headers or none (atomic_file.hpp)
int generate(const std::vector<std::string>& models, const std::string& out_dir,
             const GenerateOptions& options) {
  if (models.empty() || out_dir.empty()) {
    std::cerr << "impactgen generate: need MODEL.toml and -o DIR\n" << kUsage;
    return 2;
  }
  // compile everything first: a failure in any model writes nothing
  std::vector<impactgen::OutputFile> outputs;
  bool ok = true;
  for (const std::string& path : models) {
    impactgen::Diagnostics diags(path);
    std::string header;
    if (!compile_model(path, options, header, diags)) {
      report(diags);
      ok = false;
      continue;
    }
    const std::string stem = std::filesystem::path(path).stem().string();
    outputs.push_back({(std::filesystem::path(out_dir) / (stem + options.suffix + ".hpp")).string(),
                       header, path});
  }
  if (!ok) return 1;
  // every header of the run or none (atomic_file.hpp: collisions and directories are refused
  // before anything is written, a failed rename restores the headers already replaced)
  impactgen::WriteError error;
  if (!impactgen::write_files_atomically(outputs, error)) {
    std::cerr << error.path << ": error: " << error.message << "\n";
    return 1;
  }
  return 0;
}

// double copies of exact vectors and matrices, for the generic path
Eigen::VectorXd to_vector(const std::vector<GiNaC::numeric>& x) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) out(static_cast<Eigen::Index>(i)) = x[i].to_double();
  return out;
}
Eigen::MatrixXd to_matrix(const std::vector<std::vector<GiNaC::numeric>>& rows, std::size_t n) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(n));
  for (std::size_t a = 0; a < rows.size(); ++a)
    for (std::size_t i = 0; i < n; ++i)
      out(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i)) = rows[a][i].to_double();
  return out;
}

// max |generic - reference| / max |v0|, when both computed an impact
double relative_error(const Eigen::VectorXd& generic, const std::vector<GiNaC::numeric>& reference,
                      const std::vector<GiNaC::numeric>& v0) {
  GiNaC::numeric worst = 0, scale = 0;
  for (std::size_t i = 0; i < v0.size(); ++i) {
    const GiNaC::numeric d =
        GiNaC::abs(impactgen::exact_value_of(generic(static_cast<Eigen::Index>(i))) - reference[i]);
    worst = std::max(worst, d);
    scale = std::max(scale, GiNaC::abs(v0[i]));
  }
  return scale.is_zero() ? 0.0 : (worst / scale).to_double();
}

// the indices of the contacts `eval` strikes: those named, or those of the impact set; each
// once, at most kMaxSimultaneousContacts. False (after printing the error) when one is unknown.
bool struck_contacts(const impactgen::Model& model, const std::string& model_path,
                     const std::string& impact_name, std::vector<std::string>& contact_names,
                     std::vector<std::size_t>& contacts) {
  if (!impact_name.empty()) {
    auto set = std::find_if(model.impacts.begin(), model.impacts.end(),
                            [&](const impactgen::ImpactSet& s) { return s.name == impact_name; });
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
  if (contacts.size() > impactgen::limits::kMaxSimultaneousContacts) {
    std::cerr << model_path << ": error: " << contacts.size()
              << " contacts struck at once, more than the limit of "
              << impactgen::limits::kMaxSimultaneousContacts
              << " (kMaxSimultaneousContacts, see Limits in docs/model-format.md)\n";
    return false;
  }
  return true;
}

int eval(const std::string& model_path, std::vector<std::string> contact_names,
         const std::string& impact_name, const EvalOptions& options) {
  const std::string& state_path = options.state_path;
  const int digits = options.digits;
  impactgen::Diagnostics diags(model_path);
  auto model = impactgen::load_model(model_path, diags);
  if (!model) return report(diags);
  std::vector<std::size_t> contacts;
  if (!struck_contacts(*model, model_path, impact_name, contact_names, contacts)) return 1;
  std::string state_text, error;
  std::error_code size_error;  // a huge regular file is refused before it is read
  const auto state_size = std::filesystem::file_size(state_path, size_error);
  const impactgen::ReadStatus status =
      !size_error && state_size > impactgen::limits::kMaxStateFileBytes
          ? impactgen::ReadStatus::too_large
          : impactgen::read_bounded(state_path, impactgen::limits::kMaxStateFileBytes,
                                    state_text);  // /dev/zero, pipes
  if (status == impactgen::ReadStatus::too_large) {
    const std::string limit = std::to_string(impactgen::limits::kMaxStateFileBytes);
    std::cerr << state_path << ": error: the state file has "
              << (size_error
                      ? "more than the limit of " + limit + " bytes"
                      : std::to_string(state_size) + " bytes, more than the limit of " + limit)
              << " (kMaxStateFileBytes, see Limits in docs/model-format.md)\n";
    return 1;
  }
  if (status == impactgen::ReadStatus::cannot_open) {
    std::cerr << state_path << ": error: cannot open the state file\n";
    return 1;
  }
  auto state = impactgen::read_state(state_text, *model, error);
  if (!state) {
    std::cerr << state_path << ": error: " << error << "\n";
    return 1;
  }
  // an inadmissible state (constraints, velocity rows, struck gaps) is refused before the impact
  impactgen::StateResiduals residuals;
  try {
    residuals = impactgen::state_residuals(*model, contacts, *state, digits);
  } catch (const std::exception& e) {
    std::cerr << state_path << ": error: " << e.what() << "\n";
    return 1;
  }
  if (options.check_state) {
    const std::string violation = impactgen::state_check_error(residuals, options.state_tolerance);
    if (!violation.empty()) {
      std::cerr << state_path << ": error: " << violation << "\n";
      return 1;
    }
  }
  auto text = [&](const GiNaC::numeric& x) { return impactgen::decimal_string(x, digits); };
  auto by_coordinate = [&](const std::vector<GiNaC::numeric>& values) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < model->coordinates.size(); ++i)
      out[model->coordinates[i].name] = text(values[i]);
    return out;
  };
  auto by_contact = [&](const std::vector<GiNaC::numeric>& values) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (std::size_t j = 0; j < contacts.size(); ++j)
      out[model->contacts[contacts[j]].name] = text(values[j]);
    return out;
  };
  const std::size_t n = model->coordinates.size();
  const Eigen::VectorXd v0 = to_vector(state->velocities);
  nlohmann::ordered_json out;
  out["model"] = model->name;
  out["digits"] = digits;
  try {
    if (contacts.size() == 1 && impact_name.empty()) {
      const auto ref = impactgen::reference_impact(*model, contacts[0], *state, digits);
      out["contact"] = contact_names[0];
      out["status"] = impactgen::to_string(ref.status);
      out["exact"] = ref.exact;
      if (ref.status == impactgen::ImpactStatus::ok ||
          ref.status == impactgen::ImpactStatus::not_approaching) {
        out["velocities_after"] = by_coordinate(ref.velocities_after);
        out["mu"] = text(ref.mu);
        nlohmann::ordered_json multipliers = nlohmann::ordered_json::object();
        for (std::size_t a = 0; a < model->constraints.size(); ++a)
          multipliers[model->constraints[a].name] = text(ref.multipliers[a]);
        for (std::size_t a = 0; a < model->velocity_constraints.size(); ++a)
          multipliers[model->velocity_constraints[a].name] =
              text(ref.multipliers[model->constraints.size() + a]);
        out["multipliers"] = multipliers;
        out["normal_velocity_after"] = text(ref.normal_velocity_after);
        out["kinetic_energy_after"] = text(ref.kinetic_energy_after);
      }
      out["normal_velocity_before"] = text(ref.normal_velocity_before);
      out["kinetic_energy_before"] = text(ref.kinetic_energy_before);
      // the generic double path on the same data rounded to double
      const Eigen::MatrixXd C = to_matrix(ref.constraint_jacobian, n);
      const Eigen::VectorXd b = to_vector(ref.contact_gradient), m = to_vector(ref.masses);
      nlohmann::ordered_json g;
      Eigen::VectorXd velocities;
      impactgen::ImpactStatus status;
      if (ref.restitution == 1) {
        const auto generic =
            impactgen::generic_impact<double>(C, b, m, v0, ref.contact_offset.to_double());
        status = generic.status;
        velocities = generic.velocities_after;
        g["mu"] = generic.mu;
        g["cond_j"] = generic.cond_j;
      } else {
        const auto generic = impactgen::multi_contact_impact(
            C, to_vector(ref.bilateral_offsets), b.transpose(),
            Eigen::VectorXd::Constant(1, ref.contact_offset.to_double()), m, v0,
            ref.restitution.to_double());
        status = generic.status;
        velocities = generic.velocities_after;
      }
      g["status"] = impactgen::to_string(status);
      if (status == impactgen::ImpactStatus::ok ||
          status == impactgen::ImpactStatus::not_approaching) {
        nlohmann::ordered_json gv = nlohmann::ordered_json::object();
        for (std::size_t i = 0; i < n; ++i)
          gv[model->coordinates[i].name] = velocities(static_cast<Eigen::Index>(i));
        g["velocities_after"] = gv;
        if (ref.status == status)
          g["relative_error"] = relative_error(velocities, ref.velocities_after, state->velocities);
      }
      out["generic"] = g;
    } else {
      const auto ref = impactgen::reference_multi_impact(*model, contacts, *state, digits);
      out["contacts"] = contact_names;
      if (!impact_name.empty()) out["impact"] = impact_name;
      out["status"] = impactgen::to_string(ref.status);
      out["exact"] = ref.exact;
      out["normal_velocity_before"] = by_contact(ref.normal_velocity_before);
      out["kinetic_energy_before"] = text(ref.kinetic_energy_before);
      if (ref.status == impactgen::ImpactStatus::ok ||
          ref.status == impactgen::ImpactStatus::not_approaching) {
        out["velocities_after"] = by_coordinate(ref.velocities_after);
        out["phase1"] = {{"velocities", by_coordinate(ref.velocities_inelastic)},
                         {"impulses", by_contact(ref.lambda_phase1)},
                         {"kinetic_energy", text(ref.kinetic_energy_inelastic)}};
        out["release"] = {{"velocities", by_coordinate(ref.velocities_released)}};
        out["phase2"] = {{"impulses", by_contact(ref.lambda_phase2)}};
        out["impulses_total"] = by_contact(ref.lambda_total);
        out["normal_velocity_after"] = by_contact(ref.normal_velocity_after);
        out["kinetic_energy_after"] = text(ref.kinetic_energy_after);
      }
      const auto generic = impactgen::multi_contact_impact(
          to_matrix(ref.bilateral_rows, n), to_vector(ref.bilateral_offsets),
          to_matrix(ref.contact_gradients, n), to_vector(ref.contact_offsets),
          to_vector(ref.masses), v0, to_vector(ref.restitution));
      nlohmann::ordered_json g;
      g["status"] = impactgen::to_string(generic.status);
      if (!generic.message.empty()) g["message"] = generic.message;
      if (generic.status == impactgen::ImpactStatus::ok ||
          generic.status == impactgen::ImpactStatus::not_approaching) {
        nlohmann::ordered_json gv = nlohmann::ordered_json::object();
        for (std::size_t i = 0; i < n; ++i)
          gv[model->coordinates[i].name] = generic.velocities_after(static_cast<Eigen::Index>(i));
        g["velocities_after"] = gv;
        nlohmann::ordered_json impulses = nlohmann::ordered_json::object();
        for (std::size_t j = 0; j < contacts.size(); ++j)
          impulses[contact_names[j]] = generic.lambda_total(static_cast<Eigen::Index>(j));
        g["impulses_total"] = impulses;
        if (ref.status == generic.status)
          g["relative_error"] =
              relative_error(generic.velocities_after, ref.velocities_after, state->velocities);
      }
      out["generic"] = g;
    }
  } catch (const std::exception& e) {
    std::cerr << state_path << ": error: " << e.what() << "\n";
    return 1;
  }
  out["state_residuals"] = impactgen::residuals_json(residuals, digits);
  out["state_residuals"]["checked"] = options.check_state;
  out["state_residuals"]["tolerance"] = options.state_tolerance;
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "impactgen " IMPACTGEN_VERSION_STRING "\n";
    return 0;
  }
  const std::string command = args[0];
  std::vector<std::string> positional;
  std::string out_dir;
  std::vector<std::string> contacts, impacts;
  EvalOptions eval_options;
  GenerateOptions generate_options;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const std::string& flag) -> std::string {
      if (a.rfind(flag + "=", 0) == 0) return a.substr(flag.size() + 1);
      if (i + 1 >= args.size()) {
        std::cerr << "impactgen: " << flag << " needs a value\n";
        std::exit(2);
      }
      return args[++i];
    };
    if (a == "-o" || a == "--out" || a.rfind("--out=", 0) == 0) {
      out_dir = value(a == "-o" ? "-o" : "--out");
    } else if (a == "--contact" || a.rfind("--contact=", 0) == 0) {
      contacts.push_back(value("--contact"));
    } else if (a == "--impact" || a.rfind("--impact=", 0) == 0) {
      impacts.push_back(value("--impact"));
    } else if (a == "--freeze" || a.rfind("--freeze=", 0) == 0) {
      impactgen::FrozenParameter frozen;
      const std::string text = value("--freeze");
      if (!impactgen::parse_frozen_parameter(text, frozen)) {
        std::cerr << "impactgen: --freeze takes PARAM or PARAM=VALUE (got '" << text << "')\n";
        return 2;
      }
      generate_options.scene.frozen.push_back(frozen);
    } else if (a == "--state-tolerance" || a.rfind("--state-tolerance=", 0) == 0) {
      const std::string text = value("--state-tolerance");
      char* end = nullptr;
      eval_options.state_tolerance = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !(eval_options.state_tolerance > 0) ||
          !std::isfinite(eval_options.state_tolerance)) {
        std::cerr << "impactgen: --state-tolerance must be a positive number\n";
        return 2;
      }
    } else if (a == "--no-state-check") {
      eval_options.check_state = false;
    } else if (a == "--state" || a.rfind("--state=", 0) == 0) {
      eval_options.state_path = value("--state");
    } else if (a == "--digits" || a.rfind("--digits=", 0) == 0) {
      const std::string text = value("--digits");
      char* end = nullptr;
      const long digits = std::strtol(text.c_str(), &end, 10);
      eval_options.digits = static_cast<int>(std::clamp(digits, 0L, 100000L));
      if (text.empty() || *end != '\0' || digits < 10 || digits > 1000) {
        std::cerr << "impactgen: --digits must be an integer in 10..1000\n";
        return 2;
      }
    } else if (a == "--strategy" || a.rfind("--strategy=", 0) == 0) {
      const std::string text = value("--strategy");
      if (const auto choice = impactgen::parse_strategy_choice(text)) {
        generate_options.strategy = *choice;
      } else {
        std::cerr << "impactgen: --strategy must be auto, cofactor, qr or householder (got '"
                  << text << "')\n";
        return 2;
      }
    } else if (a == "--suffix" || a.rfind("--suffix=", 0) == 0) {
      generate_options.suffix = value("--suffix");
      const bool identifier = std::all_of(
          generate_options.suffix.begin(), generate_options.suffix.end(),
          [](char c) { return c == '_' || std::isalnum(static_cast<unsigned char>(c)); });
      if (!identifier) {
        std::cerr << "impactgen: --suffix must be letters, digits and '_' (it extends a C++ "
                     "namespace)\n";
        return 2;
      }
    } else if (a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "impactgen: unknown option '" << a << "'\n" << kUsage;
      return 2;
    } else {
      positional.push_back(a);
    }
  }
  if (command == "generate") {
    generate_options.scene.contacts = contacts;
    generate_options.scene.impacts = impacts;
    return generate(positional, out_dir, generate_options);
  }
  if (command == "eval") {
    if (positional.size() != 1 || (contacts.empty() && impacts.empty()) ||
        eval_options.state_path.empty() || impacts.size() > 1 ||
        (!contacts.empty() && !impacts.empty())) {
      std::cerr << "impactgen eval: need MODEL.toml, --contact NAME (repeatable) or one --impact "
                   "SET, and --state STATE.json\n";
      return 2;
    }
    return eval(positional[0], contacts, impacts.empty() ? "" : impacts[0], eval_options);
  }
  std::cerr << "impactgen: unknown command '" << command << "'\n" << kUsage;
  return 2;
}
