// @file command_line.hpp: the impactgen command line: options parsed, then one command run.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "impactgen/cli/eval_command.hpp"
#include "impactgen/cli/generate_command.hpp"

namespace impactgen {

// the options after the command word, as given
struct CommandLine {
  std::vector<std::string> positional;  // model files
  std::string out_dir;
  std::vector<std::string> contacts, impacts;
  std::vector<FrozenParameter> frozen;  // generate folds them into the code, eval evaluates at them
  GenerateOptions generate;
  EvalOptions eval;
};

// reads args[1..] for the command args[0] (options it does not take, and single-valued options
// given twice, are errors; "--" ends the options); an exit code when the run ends here (--help, a
// bad option), else nullopt
std::optional<int> parse_command_line(const std::vector<std::string>& args, CommandLine& cl);

// the whole tool: args without the program name; the process exit code
int run_command_line(const std::vector<std::string>& args);

}  // namespace impactgen
