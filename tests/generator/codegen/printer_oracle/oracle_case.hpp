// @file oracle_case.hpp: the printer oracle's cases as the build-time writer
// (write_oracle_cases.cpp) emits them and the test (test_printer_oracle.cpp) reads them: a
// routine printed by compile_routine, instantiated in double and long double, and at each of its
// admissible points the 50-digit reference of every output with its error bound per precision.
#pragma once

#include <cstddef>

namespace printer_oracle {

// the inputs every case's routine reads: coordinates x, y, z as q[0..2], their velocities as
// v[0..2], the parameters k, l, m1, m2, c as params.k ...
inline constexpr std::size_t kCoordinates = 3;
inline constexpr std::size_t kParameters = 5;

template <typename Scalar>
struct Params {
  Scalar k, l, m1, m2, c;
};

template <typename Scalar>
using Routine = void (*)(const Scalar* q, const Scalar* v, const Params<Scalar>& params,
                         Scalar* out);

// an input point: exact in double (small dyadic rationals)
struct Point {
  long double q[kCoordinates];
  long double v[kCoordinates];
  long double params[kParameters];  // k, l, m1, m2, c
};

// one output at one point: the reference (50 digits, rounded to long double) and the bound on
// |computed - reference| in each precision (the stated bound of docs/reliability.md, "Printer
// oracle", the reference's own rounding included)
struct Expected {
  long double reference;
  long double bound_double;
  long double bound_long_double;
};

struct Case {
  const char* text;    // the expression as a user writes it
  const char* origin;  // "random case 12 (seed 20)" or "regressions.txt:7"
  const char* code;    // the printed routine body, for the failure message
  Routine<double> in_double;
  Routine<long double> in_long_double;
  std::size_t outputs;
  const char* const* output_names;
  std::size_t points;
  const Point* at;
  const Expected* expected;  // points * outputs, point-major
};

// one written translation unit's cases
struct CaseChunk {
  const Case* cases;
  std::size_t count;
};

// every chunk, from the written index (printer_oracle_index.cpp)
struct CaseIndex {
  const CaseChunk* chunks;
  std::size_t count;
  std::size_t random_requested;  // random cases asked for (IMPACTGEN_PRINTER_ORACLE_CASES)
  std::size_t random_written;    // of those, the ones with an admissible point
  std::size_t regressions_read;  // expressions of the regression file
  std::size_t regressions_written;
  unsigned long long seed;
};
const CaseIndex& case_index();

}  // namespace printer_oracle
