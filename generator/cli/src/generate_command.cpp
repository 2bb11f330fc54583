// @file generate_command.cpp: `impactgen generate` (see the header).
#include "impactgen/cli/generate_command.hpp"

#include <filesystem>
#include <iostream>

#include "impactgen/analysis/front_end.hpp"
#include "impactgen/cli/usage.hpp"
#include "impactgen/codegen/header_emitter.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/support/atomic_file.hpp"

namespace impactgen {

// loads, checks and compiles one model to header text
bool compile_model(const std::string& path, const GenerateOptions& options, std::string& header,
                   Diagnostics& diags) {
  auto model = load_model(path, diags, options.scene);
  if (!model) return false;
  // the namespace is the model's name plus the suffix: checked as the name itself was
  const std::string name_space = model->name + options.suffix;
  std::string why;
  if (!options.suffix.empty() && is_reserved_name(name_space, &why, NameScope::model_namespace)) {
    diags.error({}, "--suffix " + options.suffix + ": the namespace '" + name_space + "' " + why);
    return false;
  }
  try {
    const SymbolicModel symbolic = choose_symbolic_model(*model, options.strategy);
    header = emit_header(
        *model, symbolic,
        {options.suffix, options.strategy != StrategyChoice::automatic, options.scene.flags()});
  } catch (const std::exception& e) {
    diags.error({}, e.what());
    return false;
  }
  return true;
}

// compiles every model, then writes all their headers or none (atomic_file.hpp)
int run_generate(const std::vector<std::string>& models, const std::string& out_dir,
                 const GenerateOptions& options) {
  if (models.empty() || out_dir.empty()) {
    std::cerr << "impactgen generate: need MODEL.toml and -o DIR\n" << usage_text();
    return 2;
  }
  // compile everything first: a failure in any model writes nothing
  std::vector<OutputFile> outputs;
  bool ok = true;
  for (const std::string& path : models) {
    Diagnostics diags(path);
    std::string header;
    const bool compiled = compile_model(path, options, header, diags);
    std::cerr << diags.warnings_text();
    if (!compiled) {
      report_diagnostics(diags);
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
  WriteError error;
  if (!write_files_atomically(outputs, error)) {
    std::cerr << error.path << ": error: " << error.message << "\n";
    return 1;
  }
  return 0;
}

}  // namespace impactgen
