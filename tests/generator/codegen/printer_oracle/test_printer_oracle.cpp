// @file test_printer_oracle.cpp: the printer oracle (docs/reliability.md, "Printer oracle"):
// every routine write_oracle_cases printed with compile_routine, run in double and long double at
// each admissible point, against the 50-digit reference within the stated error bound. A random
// case that fails is appended to the regression file, which every run replays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "oracle_case.hpp"

namespace {

using printer_oracle::Case;
using printer_oracle::kCoordinates;
using printer_oracle::kParameters;

// the outputs of one case's routine in one precision at one point
template <typename Scalar>
std::vector<Scalar> run(const Case& c, std::size_t point, printer_oracle::Routine<Scalar> routine) {
  const printer_oracle::Point& at = c.at[point];
  Scalar q[kCoordinates], v[kCoordinates], p[kParameters];
  for (std::size_t i = 0; i < kCoordinates; ++i) {
    q[i] = static_cast<Scalar>(at.q[i]);
    v[i] = static_cast<Scalar>(at.v[i]);
  }
  for (std::size_t i = 0; i < kParameters; ++i) p[i] = static_cast<Scalar>(at.params[i]);
  const printer_oracle::Params<Scalar> params{p[0], p[1], p[2], p[3], p[4]};
  std::vector<Scalar> out(c.outputs, Scalar(0));
  routine(q, v, params, out.data());
  return out;
}

// the point's inputs for a message
std::string point_text(const printer_oracle::Point& at) {
  std::ostringstream s;
  s.precision(6);
  s << "x, y, z = " << at.q[0] << ", " << at.q[1] << ", " << at.q[2] << "; v = " << at.v[0] << ", "
    << at.v[1] << ", " << at.v[2] << "; k, l, m1, m2, c = " << at.params[0] << ", " << at.params[1]
    << ", " << at.params[2] << ", " << at.params[3] << ", " << at.params[4];
  return s.str();
}

// the largest |difference| / bound met, per precision (how sharp the bound is; printed)
struct Sharpness {
  long double largest[2] = {0, 0};
};

// every output of a case outside its bound, as messages (NaN fails: !(diff <= bound))
std::vector<std::string> failures_of(const Case& c, Sharpness& sharpness) {
  std::vector<std::string> failures;
  for (std::size_t p = 0; p < c.points; ++p) {
    const std::vector<double> in_double = run(c, p, c.in_double);
    const std::vector<long double> in_long_double = run(c, p, c.in_long_double);
    for (std::size_t o = 0; o < c.outputs; ++o) {
      const printer_oracle::Expected& e = c.expected[p * c.outputs + o];
      const long double computed[] = {in_double[o], in_long_double[o]};
      const long double bounds[] = {e.bound_double, e.bound_long_double};
      const char* const precisions[] = {"double", "long double"};
      for (std::size_t k = 0; k < 2; ++k) {
        const long double difference = std::abs(computed[k] - e.reference);
        if (bounds[k] > 0)
          sharpness.largest[k] = std::max(sharpness.largest[k], difference / bounds[k]);
        if (difference <= bounds[k]) continue;
        std::ostringstream s;
        s.precision(21);
        s << c.origin << ": \"" << c.text << "\", output " << c.output_names[o] << " in "
          << precisions[k] << " at " << point_text(c.at[p]) << ": computed " << computed[k]
          << ", reference " << e.reference << ", |difference| " << difference << " > bound "
          << bounds[k] << "\nprinted routine:\n"
          << c.code;
        failures.push_back(s.str());
      }
    }
  }
  return failures;
}

// appends the failing random case's expression to the regression file, once
void save_regression(const Case& c) {
  std::set<std::string> known;
  {
    std::ifstream in(IMPACTGEN_PRINTER_ORACLE_REGRESSIONS);
    for (std::string line; std::getline(in, line);) known.insert(line);
  }
  if (known.count(c.text)) return;
  std::ofstream out(IMPACTGEN_PRINTER_ORACLE_REGRESSIONS, std::ios::app);
  out << "# found by the printer oracle: " << c.origin << "\n" << c.text << "\n";
}

// runs every case whose origin is (or is not) a random one; fails with the first messages
void check_cases(bool random) {
  constexpr std::size_t kShown = 10, kSaved = 20;
  std::size_t cases = 0, checks = 0, saved = 0;
  Sharpness sharpness;
  std::vector<std::string> failures;
  const printer_oracle::CaseIndex& index = printer_oracle::case_index();
  for (std::size_t k = 0; k < index.count; ++k) {
    for (std::size_t i = 0; i < index.chunks[k].count; ++i) {
      const Case& c = index.chunks[k].cases[i];
      if ((std::string(c.origin).rfind("random", 0) == 0) != random) continue;
      ++cases;
      if (c.points == 0) {
        failures.push_back(std::string(c.origin) + ": \"" + c.text +
                           "\": no admissible point found: change or remove the line");
        continue;
      }
      checks += 2 * c.points * c.outputs;
      const std::vector<std::string> found = failures_of(c, sharpness);
      failures.insert(failures.end(), found.begin(), found.end());
      if (random && !found.empty() && saved++ < kSaved) save_regression(c);
    }
  }
  std::cout << cases << " cases, " << checks
            << " comparisons (outputs x points x 2 precisions); largest |difference| / bound: "
            << static_cast<double>(sharpness.largest[0]) << " in double, "
            << static_cast<double>(sharpness.largest[1]) << " in long double\n";
  std::string shown;
  for (std::size_t i = 0; i < failures.size() && i < kShown; ++i) shown += failures[i] + "\n";
  EXPECT_TRUE(failures.empty())
      << failures.size() << " outputs outside their bound"
      << (random ? " (the expressions were appended to " IMPACTGEN_PRINTER_ORACLE_REGRESSIONS ")"
                 : "")
      << ", the first:\n"
      << shown;
}

// the writer found an admissible point for every random case asked for, and read every
// regression (the oracle cannot shrink silently)
TEST(PrinterOracle, EveryCaseWritten) {
  const printer_oracle::CaseIndex& index = printer_oracle::case_index();
  EXPECT_EQ(index.random_written, index.random_requested) << "seed " << index.seed;
  EXPECT_EQ(index.regressions_written, index.regressions_read);
  EXPECT_GT(index.regressions_read, 0u);
}

TEST(PrinterOracle, RandomExpressionsMatchTheReference) { check_cases(/*random=*/true); }

TEST(PrinterOracle, RegressionExpressionsMatchTheReference) { check_cases(/*random=*/false); }

}  // namespace
