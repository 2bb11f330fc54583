// @file main.cpp: the impactgen command line (generate headers, evaluate a reference impact).
#include <Eigen/Dense>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "header_emitter.hpp"
#include "impactgen/generic_impact.hpp"
#include "model_checker.hpp"
#include "reference_impact.hpp"
#include "state_file.hpp"
#include "symbolic_impact.hpp"
#include "version.hpp"

namespace {

constexpr const char* kUsage = R"(Usage:
  impactgen generate MODEL.toml... -o DIR    compile model files into DIR/<model file stem>.hpp
  impactgen eval MODEL.toml --contact NAME --state STATE.json [--digits N]
                                             print the impact at STATE as JSON: the reference
                                             (exact or CLN, N digits, default 50) and the generic
                                             double-precision path
  impactgen --help | --version

Options:
  -o DIR, --out DIR, --out=DIR   output directory (generate); created if missing
  --contact NAME                 the contact struck (eval)
  --state FILE                   JSON: {"positions": {...}, "velocities": {...}, "parameters": {...}}
  --digits N                     significant digits of the reference (eval), 10..1000

Errors are reported as FILE:LINE:COL: error: MESSAGE; on any error nothing is written.
)";

// prints the diagnostics of a failed stage and returns the exit code for errors
int report(const impactgen::Diagnostics& diags) {
  std::cerr << diags.to_string();
  return 1;
}

// loads, checks and compiles one model to header text
bool compile_model(const std::string& path, std::string& header, impactgen::Diagnostics& diags) {
  auto model = impactgen::load_model(path, diags);
  if (!model) return false;
  try {
    const impactgen::SymbolicModel symbolic = impactgen::build_symbolic_model(*model);
    header = impactgen::emit_header(*model, symbolic);
  } catch (const std::exception& e) {
    diags.error({}, e.what());
    return false;
  }
  return true;
}

int generate(const std::vector<std::string>& models, const std::string& out_dir) {
  if (models.empty() || out_dir.empty()) {
    std::cerr << "impactgen generate: need MODEL.toml and -o DIR\n" << kUsage;
    return 2;
  }
  // compile everything first: a failure in any model writes nothing
  std::vector<std::pair<std::string, std::string>> outputs;
  bool ok = true;
  for (const std::string& path : models) {
    impactgen::Diagnostics diags(path);
    std::string header;
    if (!compile_model(path, header, diags)) {
      report(diags);
      ok = false;
      continue;
    }
    const std::string stem = std::filesystem::path(path).stem().string();
    outputs.emplace_back((std::filesystem::path(out_dir) / (stem + ".hpp")).string(), header);
  }
  if (!ok) return 1;
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << out_dir << ": error: cannot create the output directory: " << ec.message()
              << "\n";
    return 1;
  }
  for (const auto& [path, text] : outputs) {
    std::string existing, error;
    if (impactgen::read_file(path, existing) && existing == text) continue;  // keep mtime
    if (!impactgen::write_file_atomically(path, text, error)) {
      std::cerr << path << ": error: " << error << "\n";
      return 1;
    }
  }
  return 0;
}

// a JSON object keyed by coordinate names
nlohmann::ordered_json by_coordinate(const impactgen::Model& model,
                                     const std::vector<std::string>& values) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < model.coordinates.size(); ++i)
    out[model.coordinates[i].name] = values[i];
  return out;
}

int eval(const std::string& model_path, const std::string& contact_name,
         const std::string& state_path, int digits) {
  impactgen::Diagnostics diags(model_path);
  auto model = impactgen::load_model(model_path, diags);
  if (!model) return report(diags);
  std::size_t contact = model->contacts.size();
  for (std::size_t c = 0; c < model->contacts.size(); ++c)
    if (model->contacts[c].name == contact_name) contact = c;
  if (contact == model->contacts.size()) {
    std::cerr << model_path << ": error: no contact named '" << contact_name << "'\n";
    return 1;
  }
  std::string state_text, error;
  if (!impactgen::read_file(state_path, state_text)) {
    std::cerr << state_path << ": error: cannot open the state file\n";
    return 1;
  }
  auto state = impactgen::read_state(state_text, *model, error);
  if (!state) {
    std::cerr << state_path << ": error: " << error << "\n";
    return 1;
  }
  impactgen::ReferenceImpact ref;
  try {
    ref = impactgen::reference_impact(*model, contact, *state, digits);
  } catch (const std::exception& e) {
    std::cerr << state_path << ": error: " << e.what() << "\n";
    return 1;
  }
  auto text = [&](const GiNaC::numeric& x) { return impactgen::decimal_string(x, digits); };
  nlohmann::ordered_json out;
  out["model"] = model->name;
  out["contact"] = contact_name;
  out["status"] = impactgen::to_string(ref.status);
  out["digits"] = digits;
  out["exact"] = ref.exact;
  if (ref.status == impactgen::ImpactStatus::ok ||
      ref.status == impactgen::ImpactStatus::not_approaching) {
    std::vector<std::string> v;
    for (const auto& x : ref.velocities_after) v.push_back(text(x));
    out["velocities_after"] = by_coordinate(*model, v);
    out["mu"] = text(ref.mu);
    nlohmann::ordered_json multipliers = nlohmann::ordered_json::object();
    for (std::size_t a = 0; a < model->constraints.size(); ++a)
      multipliers[model->constraints[a].name] = text(ref.multipliers[a]);
    out["multipliers"] = multipliers;
    out["normal_velocity_after"] = text(ref.normal_velocity_after);
    out["kinetic_energy_after"] = text(ref.kinetic_energy_after);
  }
  out["normal_velocity_before"] = text(ref.normal_velocity_before);
  out["kinetic_energy_before"] = text(ref.kinetic_energy_before);

  // the generic double path on the same data, rounded to double
  const std::size_t n = model->coordinates.size(), k = model->constraints.size();
  Eigen::MatrixXd G(k, n);
  Eigen::VectorXd b(n), m(n), v0(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t a = 0; a < k; ++a) G(a, i) = ref.constraint_jacobian[a][i].to_double();
    b(i) = ref.contact_gradient[i].to_double();
    m(i) = ref.masses[i].to_double();
    v0(i) = state->velocities[i].to_double();
  }
  const auto generic = impactgen::generic_impact<double>(G, b, m, v0);
  nlohmann::ordered_json g;
  g["status"] = impactgen::to_string(generic.status);
  if (generic.status == impactgen::ImpactStatus::ok ||
      generic.status == impactgen::ImpactStatus::not_approaching) {
    nlohmann::ordered_json gv = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < n; ++i) gv[model->coordinates[i].name] = generic.velocities_after(i);
    g["velocities_after"] = gv;
    g["mu"] = generic.mu;
    // error of the generic path against the reference, max over coordinates, relative to |v0|
    GiNaC::numeric worst = 0, scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const GiNaC::numeric d =
          GiNaC::abs(impactgen::exact_value_of(generic.velocities_after(i)) - ref.velocities_after[i]);
      worst = std::max(worst, d);
      scale = std::max(scale, GiNaC::abs(state->velocities[i]));
    }
    if (ref.status == generic.status && !scale.is_zero())
      g["relative_error"] = (worst / scale).to_double();
  }
  g["cond_j"] = generic.cond_j;
  out["generic"] = g;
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
  std::string out_dir, contact, state;
  int digits = 50;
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
      contact = value("--contact");
    } else if (a == "--state" || a.rfind("--state=", 0) == 0) {
      state = value("--state");
    } else if (a == "--digits" || a.rfind("--digits=", 0) == 0) {
      const std::string text = value("--digits");
      char* end = nullptr;
      digits = static_cast<int>(std::strtol(text.c_str(), &end, 10));
      if (*end != '\0' || digits < 10 || digits > 1000) {
        std::cerr << "impactgen: --digits must be an integer in 10..1000\n";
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
  if (command == "generate") return generate(positional, out_dir);
  if (command == "eval") {
    if (positional.size() != 1 || contact.empty() || state.empty()) {
      std::cerr << "impactgen eval: need MODEL.toml, --contact NAME and --state STATE.json\n";
      return 2;
    }
    return eval(positional[0], contact, state, digits);
  }
  std::cerr << "impactgen: unknown command '" << command << "'\n" << kUsage;
  return 2;
}
