// @file template_printer.cpp: $variable$ substitution.
#include "impactgen/codegen/template_printer.hpp"

#include <stdexcept>

namespace impactgen {

std::string substitute(std::string_view text, const TemplateVariables& variables) {
  std::string out;
  out.reserve(text.size());
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t open = text.find('$', at);
    if (open == std::string_view::npos) {
      out.append(text.substr(at));
      break;
    }
    out.append(text.substr(at, open - at));
    const std::size_t close = text.find('$', open + 1);
    if (close == std::string_view::npos)
      throw std::logic_error("template: unclosed $ in \"" + std::string(text) + "\"");
    const std::string_view name = text.substr(open + 1, close - open - 1);
    if (name.empty()) {
      out += '$';
    } else {
      const auto found = variables.find(name);
      if (found == variables.end())
        throw std::logic_error("template: no variable $" + std::string(name) + "$");
      out += found->second;
    }
    at = close + 1;
  }
  return out;
}

}  // namespace impactgen
