// @file state_check.cpp: exact residuals of an impact state and their relative sizes.
//
// The scales. A relative residual should read as "how many relative roundings of the inputs
// this residual amounts to", so that a state rounded from an admissible one at precision u
// (a double state printed with 17 digits: u ~ 1.1e-16) shows a few u times the conditioning
// of the equation, whatever the model's units, and a violated state shows its real size.
//
// - Position level (constraints f_a, struck gaps phi_j):
//     |f| / (|grad_q f| max(|q|, L) + |df/dt| |t| + sum_p |df/dp| |p|)
//   The first term is the first-order distance to the surface, |f| / |grad_q f|, measured
//   against the configuration's size |q| (2-norms): a rounding dq with |dq| <= u |q| changes
//   f by at most |grad_q f| u |q|. L, the model's length scale, keeps the measure finite near
//   q = 0 (a ball at the origin a hair above its floor): the largest |value| of the parameters
//   that occur in the constraints and contacts (rod lengths, wall offsets), 1 when there is
//   none or all are 0. The other terms are the first-order changes of f when t and each
//   parameter change by their own size: the rounding of t, and the evaluation error of f
//   (which scales with its terms such as l^2 or d); they also keep the scale nonzero where
//   grad_q f vanishes (the centre of a circle of radius r).
// - Velocity level (rows C_a v + c_a, C = constraint gradients then the velocity
//   constraints' coefficients, c = df/dt then their velocity-free parts):
//     |C_a v + c_a| / (|C_a| |v| + |c_a|)
//   the cosine of the angle between (v, 1) and (C_a, c_a), up to the norms used: a rounding
//   of v by u |v| gives at most u. It is 0/0 only when C_a v + c_a is 0 too (the triangle
//   inequality), e.g. at rest on a fixed constraint.
// A zero scale with a nonzero residual (f stationary in every input) is measured against the
// residual itself: relative 1. Nothing divides by zero and no NaN arises.
#include "impactgen/reference/state_check.hpp"

#include <algorithm>
#include <cstdio>

#include "impactgen/reference/reference_impact.hpp"
#include "impactgen/support/digits_guard.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

// the Euclidean norm (exact when the sum of squares is a rational square)
numeric norm(const std::vector<numeric>& x) {
  numeric sum = 0;
  for (const numeric& xi : x) sum += xi * xi;
  return GiNaC::sqrt(sum);
}

// a . b
numeric dot(const std::vector<numeric>& a, const std::vector<numeric>& b) {
  numeric s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// one row with its relative size: 0 for a zero residual, 1 for a nonzero one at zero scale
StateResidual make_row(ResidualKind kind, const std::string& name, const numeric& value,
                       const numeric& scale) {
  StateResidual row{kind, name, value, scale, 0.0};
  if (value.is_zero()) return row;
  row.relative = scale.is_zero() ? 1.0 : (GiNaC::abs(value) / scale).to_double();
  return row;
}

// L: the largest |value| of the parameters in the constraints' and contacts' expressions, else 1
numeric model_length_scale(const Model& model, const ExactState& state) {
  numeric largest = 0;
  for (std::size_t p = 0; p < model.parameters.size(); ++p) {
    auto occurs = [&](const ConstraintExpr& e) { return e.expr.has(model.parameters[p].symbol); };
    if (std::any_of(model.constraints.begin(), model.constraints.end(), occurs) ||
        std::any_of(model.contacts.begin(), model.contacts.end(), occurs))
      largest = std::max(largest, GiNaC::abs(state.parameters[p]));
  }
  return largest.is_zero() ? numeric(1) : largest;
}

// What one position-level expression contributes: its value, its gradient in q and its scale.
struct PositionRow {
  numeric value, dt, scale;
  std::vector<numeric> gradient;
};

// evaluates f, grad_q f, df/dt and the position-level scale (file comment) at the state
PositionRow position_row(const Model& model, const ex& f, const ExactState& state,
                         const GiNaC::exmap& at, const numeric& configuration_size, bool& exact) {
  PositionRow row;
  row.value = evaluate_at(f, at, exact);
  for (const Coordinate& c : model.coordinates)
    row.gradient.push_back(evaluate_at(f.diff(c.position), at, exact));
  row.dt = evaluate_at(f.diff(model.time), at, exact);
  row.scale = norm(row.gradient) * configuration_size + GiNaC::abs(row.dt * state.time);
  bool scale_exact = true;  // only the values' exactness is reported
  for (std::size_t p = 0; p < model.parameters.size(); ++p)
    row.scale += GiNaC::abs(evaluate_at(f.diff(model.parameters[p].symbol), at, scale_exact) *
                            state.parameters[p]);
  return row;
}

// the velocity-level row C_a v + c_a with its scale |C_a| |v| + |c_a|
StateResidual velocity_row(ResidualKind kind, const std::string& name,
                           const std::vector<numeric>& coefficients, const numeric& offset,
                           const ExactState& state) {
  return make_row(kind, name, dot(coefficients, state.velocities) + offset,
                  norm(coefficients) * norm(state.velocities) + GiNaC::abs(offset));
}

}  // namespace

const StateResidual* StateResiduals::worst() const {
  const StateResidual* worst = nullptr;
  for (const StateResidual& row : rows)
    if (!worst || row.relative > worst->relative) worst = &row;
  return worst;
}

StateResiduals state_residuals(const Model& model, const std::vector<std::size_t>& contacts,
                               const ExactState& state, int digits) {
  const DigitsGuard guard(digits + 10);  // guard digits, as the reference uses
  StateResiduals out;
  out.length_scale = model_length_scale(model, state);
  const numeric size = std::max(norm(state.positions), out.length_scale);
  const GiNaC::exmap at = state_substitution(model, state);
  std::vector<StateResidual> velocity_rows;
  for (const ConstraintExpr& f : model.constraints) {
    const PositionRow row = position_row(model, f.expr, state, at, size, out.exact);
    out.rows.push_back(make_row(ResidualKind::constraint, f.name, row.value, row.scale));
    velocity_rows.push_back(
        velocity_row(ResidualKind::constraint_velocity, f.name, row.gradient, row.dt, state));
  }
  GiNaC::exmap at_rest = at;
  for (const Coordinate& c : model.coordinates) at_rest[c.velocity] = 0;
  for (const VelocityConstraint& h : model.velocity_constraints) {
    std::vector<numeric> coefficients;
    for (const Coordinate& c : model.coordinates)
      coefficients.push_back(evaluate_at(h.expr.diff(c.velocity), at, out.exact));
    velocity_rows.push_back(velocity_row(ResidualKind::velocity_constraint, h.name, coefficients,
                                         evaluate_at(h.expr, at_rest, out.exact), state));
  }
  out.rows.insert(out.rows.end(), velocity_rows.begin(), velocity_rows.end());
  for (std::size_t j : contacts) {
    const ConstraintExpr& phi = model.contacts.at(j);
    const PositionRow row = position_row(model, phi.expr, state, at, size, out.exact);
    out.rows.push_back(make_row(ResidualKind::contact_gap, phi.name, row.value, row.scale));
  }
  return out;
}

std::string describe(const StateResidual& row) {
  switch (row.kind) {
    case ResidualKind::constraint:
      return "constraint '" + row.name + "'";
    case ResidualKind::constraint_velocity:
      return "constraint '" + row.name + "' at velocity level";
    case ResidualKind::velocity_constraint:
      return "velocity constraint '" + row.name + "'";
    case ResidualKind::contact_gap:
      break;
  }
  return "struck contact '" + row.name + "'";
}

namespace {

// the kind as the JSON output spells it
const char* kind_name(ResidualKind kind) {
  switch (kind) {
    case ResidualKind::constraint:
      return "constraint";
    case ResidualKind::constraint_velocity:
      return "constraint_velocity";
    case ResidualKind::velocity_constraint:
      return "velocity_constraint";
    case ResidualKind::contact_gap:
      break;
  }
  return "contact_gap";
}

// printf-style formatting of one double
std::string format(const char* spec, double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, spec, x);
  return buffer;
}

}  // namespace

nlohmann::ordered_json residuals_json(const StateResiduals& residuals, int digits) {
  nlohmann::ordered_json out = {{"constraints", nlohmann::ordered_json::object()},
                                {"velocity_rows", nlohmann::ordered_json::object()},
                                {"contact_gaps", nlohmann::ordered_json::object()}};
  for (const StateResidual& row : residuals.rows) {
    const char* group = row.kind == ResidualKind::constraint    ? "constraints"
                        : row.kind == ResidualKind::contact_gap ? "contact_gaps"
                                                                : "velocity_rows";
    out[group][row.name] = {{"value", decimal_string(row.value, digits)},
                            {"relative", row.relative}};
  }
  const StateResidual* worst = residuals.worst();
  out["worst"] = worst ? nlohmann::ordered_json{{"kind", kind_name(worst->kind)},
                                                {"name", worst->name},
                                                {"relative", worst->relative}}
                       : nlohmann::ordered_json();
  return out;
}

std::string state_check_error(const StateResiduals& residuals, double tolerance) {
  const StateResidual* worst = residuals.worst();
  if (!worst || !(worst->relative > tolerance)) return {};
  std::string what, symbol = "C v + c";
  switch (worst->kind) {
    case ResidualKind::constraint:
      what = "the state violates " + describe(*worst);
      symbol = "f";
      break;
    case ResidualKind::constraint_velocity:
    case ResidualKind::velocity_constraint:
      what = "the velocities violate " + describe(*worst);
      break;
    case ResidualKind::contact_gap:
      what = "the " + describe(*worst) + (worst->value.is_positive() ? " is open" : " penetrates");
      symbol = "phi";
      break;
  }
  return what + ": relative residual " + format("%.1e", worst->relative) + " > " +
         format("%g", tolerance) + " (" + symbol + " = " + decimal_string(worst->value, 6) +
         "); pass --no-state-check to evaluate it anyway";
}

}  // namespace impactgen
