// @file mass_matrix.hpp: M(q) of a format v2 model from the kinematics of its points and bodies.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "impactgen/model/model_ir.hpp"

namespace impactgen {

// M(q) with T = 1/2 v^T M v: sum over points of m J^T J (J = d position / d q), over bodies of
// m Jp^T Jp + Jw^T I Jw, where Jw maps v to the body angular velocity: planar, the angle's
// gradient; spatial, for R = R_0 R_1 ... R_{r-1}, omega_body = vee(R^T dR/dt) =
// sum_j (R_{j+1} ... R_{r-1})^T e_{axis_j} d(angle_j)/dt, exact without trigonometric
// simplification. Entries are expanded with sin(a)^2 = 1 - cos(a)^2, so that sin^2 + cos^2
// terms cancel exactly. Symmetric by construction.
std::vector<std::vector<GiNaC::ex>> generalized_mass_matrix(const Model& model);

// the 3x3 rotation about axis 0 (x), 1 (y) or 2 (z) by `angle`
std::vector<std::vector<GiNaC::ex>> axis_rotation(int axis, const GiNaC::ex& angle);

}  // namespace impactgen
