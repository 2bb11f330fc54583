// @file main.cpp: runs every routine of impacts.cpp on its embedded states and prints each
// result through semihosting, one line per call: every float as its IEEE bit pattern (what the
// host compares bit for bit), then again as a decimal for people.
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "impactgen/impact_types.hpp"
#include "impacts.hpp"

namespace {

// the IEEE single-precision bit pattern of x
std::uint32_t bits(float x) {
  std::uint32_t u = 0;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

// the name of a status code ("ok", "not_approaching", ...)
const char* status_name(int status) {
  return impactgen::to_string(static_cast<impactgen::ImpactStatus>(status));
}

}  // namespace

// Line format (tests/embedded/embedded_compare.cpp parses it):
//   result <routine> <state> <status> <expected status> <count> <bits 0> ... <bits count-1>
//   values <routine> <state> <value 0> ... (%.9g: enough digits to identify a float)
// Returns 0 when every routine returned the status its state was built for.
int main() {
  std::printf("impactgen cortex-m4 begin\n");
  int unexpected = 0;
  for (std::size_t r = 0; r < cortex_m4::num_routines(); ++r) {
    const char* name = cortex_m4::routine_name(r);
    for (std::size_t s = 0; s < cortex_m4::num_states(r); ++s) {
      cortex_m4::Outcome out;
      cortex_m4::run_routine(r, s, &out);
      if (out.status != out.expected) ++unexpected;
      std::printf("result %s %u %s %s %u", name, static_cast<unsigned>(s), status_name(out.status),
                  status_name(out.expected), static_cast<unsigned>(out.count));
      for (std::size_t i = 0; i < out.count; ++i) std::printf(" %08" PRIx32, bits(out.values[i]));
      std::printf("\nvalues %s %u", name, static_cast<unsigned>(s));
      // printf takes doubles: the promotion is explicit (main.o may use double; impacts.o not)
      for (std::size_t i = 0; i < out.count; ++i)
        std::printf(" %.9g", static_cast<double>(out.values[i]));
      std::printf("\n");
    }
  }
  std::printf("impactgen cortex-m4 end: %d unexpected statuses\n", unexpected);
  std::fflush(stdout);
  return unexpected == 0 ? 0 : 1;
}
