// @file command_line.cpp: the impactgen command line (see the header).
#include "impactgen/cli/command_line.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>
#include <string_view>

#include "impactgen/cli/usage.hpp"
#include "impactgen/support/version.hpp"

namespace impactgen {
namespace {

// One option: its long name (and short alias), whether it takes a value, whether it may be
// given more than once, and the commands that take it.
struct OptionSpec {
  std::string_view name;
  std::string_view alias;
  bool takes_value;
  bool repeatable;
  bool for_generate;
  bool for_eval;
};

// every option of every command (usage.cpp describes them)
constexpr OptionSpec kOptions[] = {
    {"--out", "-o", true, false, true, false},
    {"--strategy", "", true, false, true, false},
    {"--suffix", "", true, false, true, false},
    {"--contact", "", true, true, true, true},
    {"--impact", "", true, true, true, true},
    {"--freeze", "", true, true, true, true},
    {"--state", "", true, false, false, true},
    {"--digits", "", true, false, false, true},
    {"--state-tolerance", "", true, false, false, true},
    {"--no-state-check", "", false, false, false, true},
};

// the option an argument spells (NAME, its alias, or NAME=VALUE for one taking a value, the
// VALUE then in `joined`), or null
const OptionSpec* find_option(const std::string& arg, std::optional<std::string>& joined) {
  for (const OptionSpec& spec : kOptions) {
    if (arg == spec.name || (!spec.alias.empty() && arg == spec.alias)) return &spec;
    if (spec.takes_value && arg.size() > spec.name.size() && arg[spec.name.size()] == '=' &&
        arg.compare(0, spec.name.size(), spec.name) == 0) {
      joined = arg.substr(spec.name.size() + 1);
      return &spec;
    }
  }
  return nullptr;
}

// Stores one option's value in cl; an exit code when the value is bad (after the message).
std::optional<int> store_option(const OptionSpec& spec, const std::string& text, CommandLine& cl) {
  const std::string_view name = spec.name;
  if (name == "--out") {
    cl.out_dir = text;
  } else if (name == "--contact") {
    cl.contacts.push_back(text);
  } else if (name == "--impact") {
    cl.impacts.push_back(text);
  } else if (name == "--freeze") {
    FrozenParameter frozen;
    if (!parse_frozen_parameter(text, frozen)) {
      std::cerr << "impactgen: --freeze takes PARAM or PARAM=VALUE (got '" << text << "')\n";
      return 2;
    }
    cl.frozen.push_back(frozen);
  } else if (name == "--state-tolerance") {
    char* end = nullptr;
    cl.eval.state_tolerance = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !(cl.eval.state_tolerance > 0) ||
        !std::isfinite(cl.eval.state_tolerance)) {
      std::cerr << "impactgen: --state-tolerance must be a positive number\n";
      return 2;
    }
  } else if (name == "--no-state-check") {
    cl.eval.check_state = false;
  } else if (name == "--state") {
    cl.eval.state_path = text;
  } else if (name == "--digits") {
    char* end = nullptr;
    const long digits = std::strtol(text.c_str(), &end, 10);
    cl.eval.digits = static_cast<int>(std::clamp(digits, 0L, 100000L));
    if (text.empty() || *end != '\0' || digits < 10 || digits > 1000) {
      std::cerr << "impactgen: --digits must be an integer in 10..1000\n";
      return 2;
    }
  } else if (name == "--strategy") {
    if (const auto choice = parse_strategy_choice(text)) {
      cl.generate.strategy = *choice;
    } else {
      std::cerr << "impactgen: --strategy must be auto, cofactor, qr or householder (got '" << text
                << "')\n";
      return 2;
    }
  } else if (name == "--suffix") {
    cl.generate.suffix = text;
    const bool identifier = std::all_of(text.begin(), text.end(), [](char c) {
      return c == '_' || std::isalnum(static_cast<unsigned char>(c));
    });
    if (!identifier) {
      std::cerr << "impactgen: --suffix must be letters, digits and '_' (it extends a C++ "
                   "namespace)\n";
      return 2;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<int> parse_command_line(const std::vector<std::string>& args, CommandLine& cl) {
  const bool generate = !args.empty() && args[0] == "generate";
  std::set<std::string_view> given;  // the single-valued options seen so far
  bool options_ended = false;        // after "--", every argument is a model file
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (options_ended || a.empty() || a[0] != '-') {
      cl.positional.push_back(a);
      continue;
    }
    if (a == "--") {
      options_ended = true;
      continue;
    }
    if (a == "--help") {
      std::cout << usage_text();
      return 0;
    }
    std::optional<std::string> value;
    const OptionSpec* spec = find_option(a, value);
    if (spec == nullptr) {
      std::cerr << "impactgen: unknown option '" << a << "'\n" << usage_text();
      return 2;
    }
    if (!(generate ? spec->for_generate : spec->for_eval)) {
      std::cerr << "impactgen " << args[0] << ": " << spec->name << " is an option of "
                << (generate ? "eval" : "generate") << ", not of " << args[0]
                << " (impactgen --help)\n";
      return 2;
    }
    if (!spec->repeatable && !given.insert(spec->name).second) {
      std::cerr << "impactgen " << args[0] << ": " << spec->name
                << " is given twice; give it once\n";
      return 2;
    }
    if (spec->takes_value && !value) {
      if (i + 1 >= args.size()) {
        std::cerr << "impactgen: " << a << " needs a value\n";
        return 2;
      }
      value = args[++i];
    }
    if (const std::optional<int> exit_code = store_option(*spec, value.value_or(""), cl))
      return exit_code;
  }
  return std::nullopt;
}

int run_command_line(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << usage_text();
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "impactgen " IMPACTGEN_VERSION_STRING "\n";
    return 0;
  }
  const std::string& command = args[0];
  if (command != "generate" && command != "eval") {
    std::cerr << "impactgen: unknown command '" << command << "'\n" << usage_text();
    return 2;
  }
  CommandLine cl;
  if (const std::optional<int> exit_code = parse_command_line(args, cl)) return *exit_code;
  if (command == "generate") {
    cl.generate.scene.contacts = cl.contacts;
    cl.generate.scene.impacts = cl.impacts;
    cl.generate.scene.frozen = cl.frozen;
    return run_generate(cl.positional, cl.out_dir, cl.generate);
  }
  if (cl.positional.size() != 1 || (cl.contacts.empty() && cl.impacts.empty()) ||
      cl.eval.state_path.empty() || cl.impacts.size() > 1 ||
      (!cl.contacts.empty() && !cl.impacts.empty())) {
    std::cerr << "impactgen eval: need MODEL.toml, --contact NAME (repeatable) or one --impact "
                 "SET, and --state STATE.json\n";
    return 2;
  }
  cl.eval.frozen = cl.frozen;
  return run_eval(cl.positional[0], cl.contacts, cl.impacts.empty() ? "" : cl.impacts[0], cl.eval);
}

}  // namespace impactgen
