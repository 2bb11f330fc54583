// @file impacts.hpp: what main.cpp sees of the impact code (impacts.cpp, the only translation
// unit that includes generated headers): plain float results, no templates.
#pragma once

#include <cstddef>

namespace cortex_m4 {

constexpr std::size_t kMaxValues = 48;  // the most floats one routine writes (the cradle: 37)

// The outcome of one routine on one embedded state: its status, the status the state was built
// for, and every float the routine wrote, in the order of impact_cases.hpp's record().
struct Outcome {
  int status = -1;
  int expected = -1;
  std::size_t count = 0;
  float values[kMaxValues] = {};
};

// the number of routines exercised
std::size_t num_routines() noexcept;

// "<model>.<contact or impact set>" of routine `routine`
const char* routine_name(std::size_t routine) noexcept;

// the number of embedded states of routine `routine`
std::size_t num_states(std::size_t routine) noexcept;

// runs routine `routine` on its state `state` (Scalar = float)
void run_routine(std::size_t routine, std::size_t state, Outcome* out) noexcept;

}  // namespace cortex_m4
