// @file worst_ratio.hpp: the largest observed / bound of a property over many states, with the
// state it came from, for the property tests (a test file describes its states).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

namespace impactgen_test {

class WorstRatio {
 public:
  explicit WorstRatio(std::string what) : what_(std::move(what)) {}

  // records observed against bound (a NaN counts as infinitely bad, observed <= 0 as 0); where()
  // describes the state, and is called only for a new worst ratio above 1
  template <typename Where>
  void record(double observed, double bound, const Where& where) {
    double r = observed <= 0 ? 0.0 : observed / bound;
    if (std::isnan(r)) r = std::numeric_limits<double>::infinity();
    ++count_;
    if (r > ratio_) {
      ratio_ = r;
      if (r > 1) {
        std::ostringstream o;
        o.precision(6);
        o << "observed " << observed << " > bound " << bound << " at " << where();
        detail_ = o.str();
      }
    }
  }

  // expects every recorded ratio <= 1 (and at least `min_count` recorded); prints the worst ratio
  // with IMPACTGEN_TEST_VERBOSE set
  void expect_ok(int min_count = 1) const {
    EXPECT_GE(count_, min_count) << what_ << ": too few checks";
    EXPECT_LE(ratio_, 1.0) << what_ << ": " << detail_;
    if (std::getenv("IMPACTGEN_TEST_VERBOSE") != nullptr)
      std::printf("  %-66s worst observed/bound %.3g over %d\n", what_.c_str(), ratio_, count_);
  }

 private:
  std::string what_;
  double ratio_ = 0;
  int count_ = 0;
  std::string detail_;
};

}  // namespace impactgen_test
