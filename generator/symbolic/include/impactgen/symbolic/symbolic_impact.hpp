// @file symbolic_impact.hpp: the symbolic stage. Gradients, the projection of each contact
// gradient (by the chosen strategy, bilateral_projection.hpp), R_i (1.5), mu (1.4), v (1.3),
// the bilateral multipliers (1.12) and the impact sets' quantities, built structurally over
// named intermediate symbols.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

#include "impactgen/model/model_ir.hpp"
#include "impactgen/symbolic/bilateral_projection.hpp"

namespace impactgen {

// Intermediate quantities: each symbol stands for its definition (in dependency order).
// Keeping them as symbols stops GiNaC from flattening the structure CSE should share.
struct Definitions {
  std::vector<std::pair<GiNaC::realsymbol, GiNaC::ex>> items;
  GiNaC::exmap by_symbol;
  GiNaC::exset grouped;  // symbols whose value code computes as a unit (see compile_routine)

  // returns `value` itself when it is trivial (number, input symbol), else a new named symbol
  GiNaC::ex define(const std::string& name, const GiNaC::ex& value);
  // the same, and the value stays a unit in the generated code (shared, not multiplied out)
  GiNaC::ex define_grouped(const std::string& name, const GiNaC::ex& value);
  // substitutes every definition recursively: the formula in inputs only (for tests)
  GiNaC::ex expand_definitions(const GiNaC::ex& e) const;
};

// The impact map of one contact (paper Section 1), every output an expression in
// positions, velocities v0, parameters and the intermediate symbols.
struct ContactImpact {
  GiNaC::ex normal_velocity_before;         // gamma0 = b . v0 + b0
  std::vector<GiNaC::ex> velocities_after;  // v_i = v0_i + mu R_i
  std::vector<GiNaC::ex> multipliers;       // lambda_a = -mu (a^-1 a_b)_a, per bilateral row
  GiNaC::ex mu;                             // (1 + e) gamma0 / sum m R^2 (e = 1: (1.4))
  GiNaC::ex normal_velocity_after;          // b . v + b0
  GiNaC::ex det_ratio;                      // A / prod a_aa, in (0, 1]; 1 when k = 0
  GiNaC::ex normal_ratio;                   // sum m R^2 / (b^T M^-1 b), in [0, 1]
  std::vector<GiNaC::ex> R;                 // R_i (1.5)
  GiNaC::ex sum_m_R2;                       // sum m_i R_i^2
};

struct SymbolicContact {
  std::string name;
  GiNaC::ex phi;
  std::vector<GiNaC::ex> gradient;  // b_i = dphi/dx_i
  GiNaC::ex time_derivative;        // b0 = dphi/dt (0 for a fixed contact)
  GiNaC::ex restitution;            // e
  ContactImpact impact;
};

// The quantities the two-phase law of a contact set needs (theory.md section 3): with
// P = M^-1 - M^-1 C^T a^-1 C M^-1, R_j = -P b_j, the Delassus matrix D = B P B^T, the free
// velocity u_free (v0 made to satisfy C v + c = 0) and q1 = B u_free + b0.
struct SymbolicImpactSet {
  std::string name;
  std::vector<std::size_t> contacts;                // indices into SymbolicModel::contacts
  std::vector<GiNaC::ex> normal_velocities_before;  // gamma0_j = b_j . v0 + b0_j
  std::vector<std::vector<GiNaC::ex>> R;            // R[j][i]
  std::vector<std::vector<GiNaC::ex>> delassus;     // D[j][l]
  std::vector<GiNaC::ex> u_free;                    // per coordinate
  std::vector<GiNaC::ex> q1;                        // per contact
  std::vector<GiNaC::ex> restitution;               // per contact
  std::vector<GiNaC::ex> normal_ratios;             // per contact, as in ContactImpact
  GiNaC::ex det_ratio;                              // as in ContactImpact
};

struct SymbolicModel {
  Strategy strategy = Strategy::cofactor;           // how the projection is evaluated
  std::vector<GiNaC::ex> masses;                    // v1: m_i per coordinate
  std::vector<std::vector<GiNaC::ex>> mass_matrix;  // M(q), n x n
  // the pivots D_i of M = L D L^T, each distinct one once (v1 and a diagonal M: the masses):
  // all positive and finite exactly where M is positive definite
  std::vector<GiNaC::ex> mass_pivots;
  std::vector<GiNaC::ex> constraint_residuals;              // f_a
  std::vector<std::vector<GiNaC::ex>> constraint_jacobian;  // G_ai = df_a/dx_i
  // every bilateral row at velocity level, C v + c = 0: holonomic rows (G, c = df/dt), then
  // nonholonomic rows (coefficients of the velocities, c = the velocity-free part)
  std::vector<std::vector<GiNaC::ex>> bilateral_rows;
  std::vector<GiNaC::ex> bilateral_offsets;
  GiNaC::ex kinetic_energy;  // 1/2 v^T M v (v1: 1/2 sum m_i v_i^2)
  // 1 / kappa^2, kappa >= cond2(H) the bound of mass_factorization.hpp (1 for a diagonal M): a
  // factor of every impact routine's 1 / conditioning^2
  GiNaC::ex mass_inverse_condition_squared = 1;
  bool dense_mass = false;  // M is not diagonal: factored as L D L^T, kappa_M in the estimate
  std::vector<SymbolicContact> contacts;
  std::vector<SymbolicImpactSet> impact_sets;
  Definitions definitions;  // shared intermediates (gradients, Gram entries, minors, ...)
};

// builds every formula of the model; throws std::runtime_error on a derivative it cannot
// express in code (e.g. of a non-differentiable function)
// (the automatic choice among strategies is codegen's: choose_symbolic_model)
SymbolicModel build_symbolic_model(const Model& model, Strategy strategy);

}  // namespace impactgen
