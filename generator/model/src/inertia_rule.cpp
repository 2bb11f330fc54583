// @file inertia_rule.cpp: the physical inertia of a rigid body (see the header).
#include "impactgen/model/inertia_rule.hpp"

#include "impactgen/support/exact_sign.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using Matrix3 = std::vector<std::vector<ex>>;

// true when every principal minor of the symmetric 3x3 m is >= 0 at `at` (or not decided):
// the test of positive semidefiniteness (the leading minors alone would not do)
bool positive_semidefinite(const Matrix3& m, const GiNaC::exmap& at) {
  std::vector<ex> minors;
  for (std::size_t i = 0; i < 3; ++i) minors.push_back(m[i][i]);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j) minors.push_back(m[i][i] * m[j][j] - m[i][j] * m[j][i]);
  minors.push_back(m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                   m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                   m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]));
  for (const ex& minor : minors) {
    const SignDecision sign = decide_sign(minor.expand(), at);
    if (!sign.real || (sign.decided && sign.sign < 0)) return false;
  }
  return true;
}

}  // namespace

std::string inertia_violation(const Matrix3& inertia, const GiNaC::exmap& at) {
  if (inertia.size() == 1) {
    const SignDecision sign = decide_sign(inertia[0][0], at);
    if (!sign.real || (sign.decided && sign.sign < 0))
      return "its moment is " + sign.shown + ": a moment of inertia must be nonnegative";
    return {};
  }
  if (inertia.size() != 3) return {};
  if (!positive_semidefinite(inertia, at))
    return "it is not positive semidefinite (some rotation would have a negative kinetic "
           "energy)";
  const ex half_trace = (inertia[0][0] + inertia[1][1] + inertia[2][2]) / 2;
  Matrix3 second_moment(3, std::vector<ex>(3));
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      second_moment[i][j] = (i == j ? half_trace : ex(0)) - inertia[i][j];
  if (!positive_semidefinite(second_moment, at))
    return "its principal moments violate the triangle inequality I1 + I2 >= I3 that every "
           "rigid body obeys (tr(I)/2 E - I = sum m r r^T must be positive semidefinite)";
  return {};
}

}  // namespace impactgen
