// @file parameters.hpp: a generated model's Parameters<Scalar> without knowing their names. It is
// an aggregate of kNumParameters scalars in model-file order, visited with structured bindings.
#pragma once

#include <cstddef>

namespace impactgen_test {

// calls f(value) for every member of the aggregate `params` (P of them, <= 12), in declaration
// order
template <std::size_t P, typename Params, typename F>
void for_each_parameter(Params& params, F&& f) {
  static_assert(P <= 12, "for_each_parameter: extend the structured bindings");
  if constexpr (P == 0) {
    (void)params;
    (void)f;
  } else if constexpr (P == 1) {
    auto& [p0] = params;
    f(p0);
  } else if constexpr (P == 2) {
    auto& [p0, p1] = params;
    f(p0), f(p1);
  } else if constexpr (P == 3) {
    auto& [p0, p1, p2] = params;
    f(p0), f(p1), f(p2);
  } else if constexpr (P == 4) {
    auto& [p0, p1, p2, p3] = params;
    f(p0), f(p1), f(p2), f(p3);
  } else if constexpr (P == 5) {
    auto& [p0, p1, p2, p3, p4] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4);
  } else if constexpr (P == 6) {
    auto& [p0, p1, p2, p3, p4, p5] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4), f(p5);
  } else if constexpr (P == 7) {
    auto& [p0, p1, p2, p3, p4, p5, p6] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4), f(p5), f(p6);
  } else if constexpr (P == 8) {
    auto& [p0, p1, p2, p3, p4, p5, p6, p7] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4), f(p5), f(p6), f(p7);
  } else if constexpr (P == 9) {
    auto& [p0, p1, p2, p3, p4, p5, p6, p7, p8] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4), f(p5), f(p6), f(p7), f(p8);
  } else if constexpr (P == 10) {
    auto& [p0, p1, p2, p3, p4, p5, p6, p7, p8, p9] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4), f(p5), f(p6), f(p7), f(p8), f(p9);
  } else if constexpr (P == 11) {
    auto& [p0, p1, p2, p3, p4, p5, p6, p7, p8, p9, p10] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4), f(p5), f(p6), f(p7), f(p8), f(p9), f(p10);
  } else {  // rabbit_biped: 12
    auto& [p0, p1, p2, p3, p4, p5, p6, p7, p8, p9, p10, p11] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4), f(p5), f(p6), f(p7), f(p8), f(p9), f(p10), f(p11);
  }
}

}  // namespace impactgen_test
