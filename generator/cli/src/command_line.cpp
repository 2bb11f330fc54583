// @file command_line.cpp: the impactgen command line (see the header).
#include "impactgen/cli/command_line.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>

#include "impactgen/cli/usage.hpp"
#include "impactgen/support/version.hpp"

namespace impactgen {

std::optional<int> parse_command_line(const std::vector<std::string>& args, CommandLine& cl) {
  // the options that take a value, as the next argument or after '='
  static const std::set<std::string> kValueOptions = {
      "-o",      "--out",    "--contact",  "--impact", "--freeze", "--state-tolerance",
      "--state", "--digits", "--strategy", "--suffix"};
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (kValueOptions.count(a) != 0 && i + 1 >= args.size()) {
      std::cerr << "impactgen: " << a << " needs a value\n";
      return 2;
    }
    auto value = [&](const std::string& flag) -> std::string {
      if (a.rfind(flag + "=", 0) == 0) return a.substr(flag.size() + 1);
      return args[++i];
    };
    if (a == "-o" || a == "--out" || a.rfind("--out=", 0) == 0) {
      cl.out_dir = value(a == "-o" ? "-o" : "--out");
    } else if (a == "--contact" || a.rfind("--contact=", 0) == 0) {
      cl.contacts.push_back(value("--contact"));
    } else if (a == "--impact" || a.rfind("--impact=", 0) == 0) {
      cl.impacts.push_back(value("--impact"));
    } else if (a == "--freeze" || a.rfind("--freeze=", 0) == 0) {
      FrozenParameter frozen;
      const std::string text = value("--freeze");
      if (!parse_frozen_parameter(text, frozen)) {
        std::cerr << "impactgen: --freeze takes PARAM or PARAM=VALUE (got '" << text << "')\n";
        return 2;
      }
      cl.generate.scene.frozen.push_back(frozen);
    } else if (a == "--state-tolerance" || a.rfind("--state-tolerance=", 0) == 0) {
      const std::string text = value("--state-tolerance");
      char* end = nullptr;
      cl.eval.state_tolerance = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !(cl.eval.state_tolerance > 0) ||
          !std::isfinite(cl.eval.state_tolerance)) {
        std::cerr << "impactgen: --state-tolerance must be a positive number\n";
        return 2;
      }
    } else if (a == "--no-state-check") {
      cl.eval.check_state = false;
    } else if (a == "--state" || a.rfind("--state=", 0) == 0) {
      cl.eval.state_path = value("--state");
    } else if (a == "--digits" || a.rfind("--digits=", 0) == 0) {
      const std::string text = value("--digits");
      char* end = nullptr;
      const long digits = std::strtol(text.c_str(), &end, 10);
      cl.eval.digits = static_cast<int>(std::clamp(digits, 0L, 100000L));
      if (text.empty() || *end != '\0' || digits < 10 || digits > 1000) {
        std::cerr << "impactgen: --digits must be an integer in 10..1000\n";
        return 2;
      }
    } else if (a == "--strategy" || a.rfind("--strategy=", 0) == 0) {
      const std::string text = value("--strategy");
      if (const auto choice = parse_strategy_choice(text)) {
        cl.generate.strategy = *choice;
      } else {
        std::cerr << "impactgen: --strategy must be auto, cofactor, qr or householder (got '"
                  << text << "')\n";
        return 2;
      }
    } else if (a == "--suffix" || a.rfind("--suffix=", 0) == 0) {
      cl.generate.suffix = value("--suffix");
      const bool identifier = std::all_of(
          cl.generate.suffix.begin(), cl.generate.suffix.end(),
          [](char c) { return c == '_' || std::isalnum(static_cast<unsigned char>(c)); });
      if (!identifier) {
        std::cerr << "impactgen: --suffix must be letters, digits and '_' (it extends a C++ "
                     "namespace)\n";
        return 2;
      }
    } else if (a == "--help") {
      std::cout << usage_text();
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "impactgen: unknown option '" << a << "'\n" << usage_text();
      return 2;
    } else {
      cl.positional.push_back(a);
    }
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
  CommandLine cl;
  if (const std::optional<int> exit_code = parse_command_line(args, cl)) return *exit_code;
  if (command == "generate") {
    cl.generate.scene.contacts = cl.contacts;
    cl.generate.scene.impacts = cl.impacts;
    return run_generate(cl.positional, cl.out_dir, cl.generate);
  }
  if (command == "eval") {
    if (cl.positional.size() != 1 || (cl.contacts.empty() && cl.impacts.empty()) ||
        cl.eval.state_path.empty() || cl.impacts.size() > 1 ||
        (!cl.contacts.empty() && !cl.impacts.empty())) {
      std::cerr << "impactgen eval: need MODEL.toml, --contact NAME (repeatable) or one --impact "
                   "SET, and --state STATE.json\n";
      return 2;
    }
    return run_eval(cl.positional[0], cl.contacts, cl.impacts.empty() ? "" : cl.impacts[0],
                    cl.eval);
  }
  std::cerr << "impactgen: unknown command '" << command << "'\n" << usage_text();
  return 2;
}

}  // namespace impactgen
