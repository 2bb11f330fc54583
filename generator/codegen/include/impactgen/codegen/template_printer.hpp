// @file template_printer.hpp: text templates with $variable$ substitutions (after protobuf's
// io::Printer), so the emitter writes a routine's shape once and fills it per routine.
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace impactgen {

using TemplateVariables = std::map<std::string, std::string, std::less<>>;

// `text` with every $name$ replaced by variables[name] and $$ by $; throws std::logic_error on
// a name it does not know or an unclosed $ (a bug in the emitter, not in a model)
std::string substitute(std::string_view text, const TemplateVariables& variables);

}  // namespace impactgen
