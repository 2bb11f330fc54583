// @file sympy_runner.hpp: the sympy peer of one model (bench/sympy_closed_form.py) behind a plain
// interface for the error sweep (error_sweep.cpp), which runs it on the hard cases. CMake writes
// one sympy_runner_<stem>.cpp per model from sympy_runner.cpp.in (each includes its own
// <stem>_sympy.hpp, whose IMPACTGEN_SYMPY_UNAVAILABLE is per translation unit) and lists them
// in sympy_runners.inc.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace impactgen_bench {

// The peer's velocities after the impact: q, t (read only by models that use time), v0, the
// parameters in model-file order, v (n values each).
template <class S>
using SympyFunction = void (*)(const S* q, S t, const S* v0, const S* params, S* v);

struct SympyRunner {
  std::string model;        // the model file's stem
  std::string unavailable;  // why there is no peer (the header's reason); empty when there is
  std::string contact;      // the contact of the closed form
  std::size_t n = 0;        // coordinates
  std::vector<std::string> parameter_names;  // model-file order
  std::vector<double> defaults;              // the model file's defaults, rounded to double
  SympyFunction<double> run_double = nullptr;
  SympyFunction<float> run_float = nullptr;
};

}  // namespace impactgen_bench
