// @file symbolic_impact.hpp: the symbolic stage. Gradients, the Gram matrix a (1.6), its
// determinant A and cofactors A_ab (memoised minors), R_i (1.5), mu (1.4), v (1.3) and the
// bilateral multipliers (1.12), built structurally over named intermediate symbols.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

#include "model_ir.hpp"

namespace impactgen {

// Intermediate quantities: each symbol stands for its definition (in dependency order).
// Keeping them as symbols stops GiNaC from flattening the structure CSE should share.
struct Definitions {
  std::vector<std::pair<GiNaC::realsymbol, GiNaC::ex>> items;
  GiNaC::exmap by_symbol;

  // returns `value` itself when it is trivial (number, input symbol), else a new named symbol
  GiNaC::ex define(const std::string& name, const GiNaC::ex& value);
  // substitutes every definition recursively: the formula in inputs only (for tests)
  GiNaC::ex expand_definitions(const GiNaC::ex& e) const;
};

// The impact map of one contact (paper Section 1), every output an expression in
// positions, velocities v0, parameters and the intermediate symbols.
struct ContactImpact {
  GiNaC::ex normal_velocity_before;          // gamma0 = b . v0
  std::vector<GiNaC::ex> velocities_after;   // v_i = v0_i + mu R_i
  std::vector<GiNaC::ex> multipliers;        // lambda_a = -mu (a^-1 a_b)_a
  GiNaC::ex mu;                              // 2 gamma0 / sum m R^2
  GiNaC::ex normal_velocity_after;           // b . v
  GiNaC::ex det_ratio;                       // A / prod a_aa, in (0, 1]; 1 when k = 0
  GiNaC::ex normal_ratio;                    // sum m R^2 / (b^T M^-1 b), in [0, 1]
  std::vector<GiNaC::ex> R;                  // R_i (1.5)
  GiNaC::ex sum_m_R2;                        // sum m_i R_i^2
};

struct SymbolicContact {
  std::string name;
  GiNaC::ex phi;
  std::vector<GiNaC::ex> gradient;  // b_i = dphi/dx_i
  ContactImpact impact;
};

struct SymbolicModel {
  std::vector<GiNaC::ex> masses;                           // m_i per coordinate
  std::vector<GiNaC::ex> constraint_residuals;             // f_a
  std::vector<std::vector<GiNaC::ex>> constraint_jacobian;  // G_ai = df_a/dx_i
  GiNaC::ex kinetic_energy;                                 // 1/2 sum m_i v_i^2
  std::vector<SymbolicContact> contacts;
  Definitions definitions;  // shared intermediates (gradients, Gram entries, minors, ...)
};

// builds every formula of the model; throws std::runtime_error on a derivative it cannot
// express in code (e.g. of a non-differentiable function)
SymbolicModel build_symbolic_model(const Model& model);

}  // namespace impactgen
