// @file mass_matrix.hpp: M(q) of a format v2 model from the kinematics of its points and bodies.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

#include "impactgen/model/diagnostics.hpp"
#include "impactgen/model/model_ir.hpp"

namespace impactgen {

// M(q) with T = 1/2 v^T M v: sum over points of m J^T J (J = d position / d q), over bodies of
// m Jp^T Jp + Jw^T I Jw, where Jw maps v to the body angular velocity: planar, the angle's
// gradient; spatial, for R = R_0 R_1 ... R_{r-1}, omega_body = vee(R^T dR/dt) =
// sum_j (R_{j+1} ... R_{r-1})^T e_{axis_j} d(angle_j)/dt, exact without trigonometric
// simplification. Entries are expanded with sin(a)^2 = 1 - cos(a)^2, so that sin^2 + cos^2
// terms cancel exactly; every intermediate (a Jacobian entry, a tail product of rotations) is
// expanded once, when it is formed. Symmetric by construction. Nullopt, with an error at the
// point or body, when the expanded M would have more than limits::kMaxMassMatrixNodes nodes
// (bounded before each expansion: the cost of an expanded M grows with its nodes, which grow
// exponentially with the rotations of a body about independent angles).
std::optional<std::vector<std::vector<GiNaC::ex>>> generalized_mass_matrix(const Model& model,
                                                                           Diagnostics& diags);

// The operations of the symbolic stage's unrolled LDL^T of M (mass_factorization), from M's
// structural zeros and their fill: the generated code's size in the M metric grows with it.
std::size_t ldlt_operations(const std::vector<std::vector<GiNaC::ex>>& M);

// the 3x3 rotation about axis 0 (x), 1 (y) or 2 (z) by `angle`
std::vector<std::vector<GiNaC::ex>> axis_rotation(int axis, const GiNaC::ex& angle);

}  // namespace impactgen
