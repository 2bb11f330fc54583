// @file impact_types.hpp: types shared by generated impact headers and the generic runtime path.
// C++17, no Eigen, no heap: generated headers include only this file.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

// The status contract (non_finite_input, degenerate) rests on NaN and inf checks, which
// -ffast-math and -ffinite-math-only remove (docs/generated-api.md).
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error \
    "impactgen: compiled with -ffast-math or -ffinite-math-only, under which NaN and inf checks are removed and the status contract does not hold: compile without them (docs/generated-api.md)"
#endif

// The generator stamps this number into every header it writes; a mismatch fails the build.
#define IMPACTGEN_RUNTIME_VERSION 400  // 0.4.0 -> 400

namespace impactgen {

// Outcome of an impact routine.
enum class ImpactStatus : int {
  ok = 0,                // impact computed
  not_approaching = 1,   // normal velocity >= 0: no impact, velocities unchanged
  degenerate = 2,        // redundant constraints or unstrikeable contact: outputs untouched
  non_finite_input = 3,  // NaN or Inf among the inputs: outputs untouched
};

// returns a short lowercase name of the status ("ok", "not_approaching", ...)
constexpr const char* to_string(ImpactStatus status) noexcept {
  switch (status) {
    case ImpactStatus::ok:
      return "ok";
    case ImpactStatus::not_approaching:
      return "not_approaching";
    case ImpactStatus::degenerate:
      return "degenerate";
    case ImpactStatus::non_finite_input:
      return "non_finite_input";
  }
  return "unknown";
}

// Result of a one-contact impact on a model with N coordinates and K bilateral constraints.
template <typename Scalar, std::size_t N, std::size_t K>
struct ImpactResult {
  std::array<Scalar, N> velocities_after{};  // v = v0 + mu R (paper (1.3))
  std::array<Scalar, K> multipliers{};       // bilateral multipliers lambda_a (paper (1.12))
  Scalar mu{};                               // impulse multiplier (paper (1.4))
  Scalar normal_velocity_before{};           // gamma0 = b . v0
  Scalar normal_velocity_after{};            // gamma = b . v (= -gamma0 by (1.8))
  // 1 / conditioning^2, kept squared so that the routine takes no square root: the caller who
  // wants the conditioning asks conditioning()
  Scalar inverse_conditioning_squared{};

  // the strategy's error amplification estimate: the relative error of v is about
  // N * conditioning() * epsilon
  Scalar conditioning() const noexcept {
    using std::sqrt;
    return Scalar(1) / sqrt(inverse_conditioning_squared);
  }
};

// true when the error bound N * conditioning * epsilon of a routine's result stays below 1,
// without a square root: inverse_conditioning_squared > (N epsilon)^2
template <typename Scalar, std::size_t N>
inline bool conditioning_within_precision(const Scalar& inverse_conditioning_squared) noexcept {
  const Scalar tolerance = Scalar(N) * std::numeric_limits<Scalar>::epsilon();
  return inverse_conditioning_squared > tolerance * tolerance;
}

// true when every pivot D_i of M = L D L^T (the masses when M is diagonal) is positive and
// finite, i.e. M is positive definite at the state, as the reference requires: comparisons
// only, a NaN fails
template <typename Scalar, typename... Rest>
inline bool pivots_positive_finite(const Scalar& first, const Rest&... rest) noexcept {
  const Scalar largest = std::numeric_limits<Scalar>::max();
  return first > Scalar(0) && first <= largest && ((rest > Scalar(0) && rest <= largest) && ...);
}

// A list of types, as generated headers list their impact sets (Model::ImpactSets).
template <typename... Types>
struct TypeList {
  static constexpr std::size_t size = sizeof...(Types);
};

}  // namespace impactgen
