// @file inertia_rule.hpp: the rule an inertia of a rigid body obeys, at given parameter values:
// the checker applies it at the defaults, eval at the parameters of its state file.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace impactgen {

// Why the inertia I about the centre of mass (1x1 planar, or 3x3 symmetric, in body axes) is
// not that of a rigid body with `at` substituted, or "" when it is. A planar moment must be
// nonnegative. A 3x3 I = tr(S) E - S comes from the second moment S = sum m r r^T, positive
// semidefinite: S = tr(I)/2 E - I must be positive semidefinite, which holds exactly when I is
// and its principal moments obey the triangle inequalities I1 + I2 >= I3. Each principal minor
// is decided by decide_sign; one whose sign is not decided (0 to kMaxSignDigits) passes.
std::string inertia_violation(const std::vector<std::vector<GiNaC::ex>>& inertia,
                              const GiNaC::exmap& at);

}  // namespace impactgen
