// @file impacts.cpp: every impact routine of the firmware, instantiated with Scalar = float. The
// build checks this object (arm-none-eabi-nm -u) for heap, exception and double-precision
// references: see check_impact_symbols.cmake.
#include "impacts.hpp"

#include "impact_cases.hpp"

namespace cortex_m4 {

static_assert(kMaxValues >= kMaxRecorded, "Outcome must hold every value a routine records");

// the number of routines in impact_cases.hpp
std::size_t num_routines() noexcept { return kNumRoutines; }

// the routine's name, from its case
const char* routine_name(std::size_t routine) noexcept { return routine_case<float>(routine).name; }

// the routine's number of embedded states
std::size_t num_states(std::size_t routine) noexcept {
  return routine_case<float>(routine).num_states;
}

// runs the routine in float and copies what it wrote into the plain outcome
void run_routine(std::size_t routine, std::size_t state, Outcome* out) noexcept {
  const RoutineCase<float> c = routine_case<float>(routine);
  Values<float> values;
  out->status = c.run(c.states[state], &values);
  out->expected = c.states[state].expected;
  out->count = values.count < kMaxValues ? values.count : kMaxValues;
  for (std::size_t i = 0; i < out->count; ++i) out->values[i] = values.value[i];
}

}  // namespace cortex_m4
