// @file routine_table.cpp: look-ups in the routine table.
#include "impactgen/codegen/routine_table.hpp"

#include <stdexcept>

namespace impactgen {

// the table's entry for `name` (the emitter only asks for names it lists)
const RoutineSpec& routine_spec(std::string_view name, ModelFormat format) {
  for (const RoutineSpec& r : kRoutines)
    if (name == r.name && (r.formats & format)) return r;
  throw std::logic_error("internal: no routine '" + std::string(name) + "' in kRoutines");
}

// the name of a routine's output parameter ("m" of "Scalar* m")
std::string output_name(const RoutineSpec& r) {
  const std::string output = r.output;
  return output.substr(output.rfind(' ') + 1);
}

}  // namespace impactgen
