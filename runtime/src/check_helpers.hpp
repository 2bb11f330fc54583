// @file check_helpers.hpp: what the residual checks of impact_checks.cpp and
// mass_matrix_checks.cpp share (private to the runtime's sources).
#pragma once

#include <limits>
#include <stdexcept>

namespace impactgen::checks {

// returns num / den, 0 when both are 0 (nothing to compare), +inf when only den is 0
template <typename Scalar>
Scalar ratio(Scalar num, Scalar den) {
  if (den > Scalar(0)) return num / den;
  return num == Scalar(0) ? Scalar(0) : std::numeric_limits<Scalar>::infinity();
}

// throws std::invalid_argument with the message what unless ok
inline void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace impactgen::checks
