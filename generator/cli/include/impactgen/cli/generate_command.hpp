// @file generate_command.hpp: `impactgen generate`: model files -> headers, all or none.
#pragma once

#include <string>
#include <vector>

#include "impactgen/codegen/strategy_choice.hpp"
#include "impactgen/model/diagnostics.hpp"
#include "impactgen/model/scene_selection.hpp"

namespace impactgen {

// what `generate` was asked for beyond the files
struct GenerateOptions {
  StrategyChoice strategy = StrategyChoice::automatic;
  std::string suffix;
  SceneSelection scene;
};

// loads, checks and compiles one model to header text; false with the errors in diags
bool compile_model(const std::string& path, const GenerateOptions& options, std::string& header,
                   Diagnostics& diags);

// compiles every model, then writes all their headers into out_dir or none; the exit code
int run_generate(const std::vector<std::string>& models, const std::string& out_dir,
                 const GenerateOptions& options);

}  // namespace impactgen
