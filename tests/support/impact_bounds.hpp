// @file impact_bounds.hpp: the error bounds of a one-contact impact, C n kappa u, with kappa per
// method. The derivation is in the file comment of tests/models/test_model_properties.cpp (and
// docs/theory.md, "Error bounds"); the measured maxima there leave a margin of 4..10 under C.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "admissible_states.hpp"

namespace impactgen_test {

inline constexpr double kC = 16;  // see test_model_properties.cpp

// epsilon / 2 of S
template <typename S>
constexpr double unit_roundoff() {
  return static_cast<double>(std::numeric_limits<S>::epsilon()) / 2;
}

// the bounds' conditioning factors; a v2 model adds mass_factor = cond(H), H = D^-1/2 M D^-1/2:
// the factorization of M(q) (LDL^T in the generated code, Cholesky in the generic path) is
// backward stable with |dH| <= gamma_{n+1} (Higham, ASNA Thm 10.3), and the impact in the M metric
// moves by at most cond(H) times that relative perturbation of the metric
inline double kappa_cof(const Conditioning& c) {
  return (c.cond_j * c.cond_j + 1) / std::sqrt(c.normal_ratio) + c.mass_factor;
}
inline double kappa_qr(const Conditioning& c) {
  return (c.cond_j + 1) / std::sqrt(c.normal_ratio) + c.mass_factor;
}
inline double kappa_kkt(const Conditioning& c) {
  return c.cond_j * c.cond_j + 1 / c.normal_ratio + c.mass_factor;
}
// the bound of the generated routine: its strategy's (header constant kStrategy)
template <typename Model>
double kappa_gen(const Conditioning& c) {
  return Model::kQr ? kappa_qr(c) : kappa_cof(c);
}

// C n kappa u
inline double tol(double kappa, std::size_t n, double u) {
  return kC * static_cast<double>(n) * kappa * u;
}

}  // namespace impactgen_test
