// @file reference_impact.hpp: the high-precision reference. Evaluates the model's gradients and
// its mass matrix M(q) at an exact rational state and solves the impact's KKT system in exact
// rational arithmetic (or CLN floats at `digits` digits when the model has transcendental terms,
// e.g. cos(th1) in M). Independent of the cofactor formulas the generator emits. A singular or
// not positive definite M at the state is `degenerate`, with `reason` set.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "impactgen/impact_types.hpp"
#include "impactgen/model/model_ir.hpp"
#include "impactgen/reference/state_file.hpp"

namespace impactgen {

struct ReferenceImpact {
  ImpactStatus status = ImpactStatus::ok;
  std::string reason;                            // why degenerate, when known (else empty)
  bool exact = true;                             // every number exact (no rounding at all)
  std::vector<GiNaC::numeric> velocities_after;  // per coordinate
  std::vector<GiNaC::numeric> multipliers;       // lambda_a, paper's sign
  GiNaC::numeric mu, normal_velocity_before, normal_velocity_after;
  GiNaC::numeric kinetic_energy_before, kinetic_energy_after;
  std::vector<std::vector<GiNaC::numeric>> mass_matrix;  // M at the state (n x n, symmetric)
  std::vector<GiNaC::numeric> masses;  // v1: M's diagonal, one per coordinate; v2: empty
  std::vector<std::vector<GiNaC::numeric>> constraint_jacobian;  // C: every bilateral row
  std::vector<GiNaC::numeric> bilateral_offsets;                 // c (C v + c = 0)
  std::vector<GiNaC::numeric> contact_gradient;                  // b (n)
  GiNaC::numeric contact_offset = 0;                             // dphi/dt
  GiNaC::numeric restitution = 1;
};

// the impact on contact `contact` at `state`, with `digits` significant digits where inexact
ReferenceImpact reference_impact(const Model& model, std::size_t contact, const ExactState& state,
                                 int digits = 50);

// The two-phase law (theory.md section 3) on several closed contacts, exactly: every active set
// of each phase's LCP is tried (smallest first) by solving its KKT system with exact rationals.
struct ReferenceMultiImpact {
  ImpactStatus status = ImpactStatus::ok;
  std::string reason;  // why degenerate, when known (else empty)
  bool exact = true;
  std::vector<GiNaC::numeric> velocities_after, velocities_inelastic, velocities_released;
  std::vector<GiNaC::numeric> lambda_phase1, lambda_phase2, lambda_total;  // per contact
  std::vector<GiNaC::numeric> normal_velocity_before, normal_velocity_after;
  GiNaC::numeric kinetic_energy_before, kinetic_energy_inelastic, kinetic_energy_after;
  // the data at the state, for the generic double path (masses: v1 only, M's diagonal)
  std::vector<std::vector<GiNaC::numeric>> mass_matrix;
  std::vector<GiNaC::numeric> masses, bilateral_offsets, contact_offsets, restitution;
  std::vector<std::vector<GiNaC::numeric>> bilateral_rows, contact_gradients;
};

// contacts: indices into Model::contacts; restitutions come from the model at the state
ReferenceMultiImpact reference_multi_impact(const Model& model,
                                            const std::vector<std::size_t>& contacts,
                                            const ExactState& state, int digits = 50);

// the value of e at the substitution `at`: exact when it is rational, else evaluated at the
// current GiNaC::Digits (exact is then cleared); throws when it is not a real number
GiNaC::numeric evaluate_at(const GiNaC::ex& e, const GiNaC::exmap& at, bool& exact);

// the substitution of a state's positions, parameters and time t (velocities are left symbolic)
GiNaC::exmap state_substitution(const Model& model, const ExactState& state);

// decimal text of a value with `digits` significant digits ("-0.9726027397260273972602...")
std::string decimal_string(const GiNaC::numeric& value, int digits);

}  // namespace impactgen
