// @file symbolic_impact.cpp: gradients, the projection by strategy and the impact formulas.
#include "impactgen/symbolic/symbolic_impact.hpp"

#include <algorithm>
#include <stdexcept>

#include "impactgen/model/expression_checks.hpp"
#include "impactgen/symbolic/bilateral_projection.hpp"
#include "impactgen/symbolic/mass_factorization.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;

// true for expressions cheaper to repeat than to name: numbers and plain symbols
bool is_trivial(const ex& e) {
  return GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e) ||
         GiNaC::is_a<GiNaC::constant>(e);
}

// refuses derivatives GiNaC could only write as D[...](f)
void require_differentiated(const ex& e, const std::string& what) {
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (GiNaC::is_a<GiNaC::fderivative>(*it))
      throw std::runtime_error("cannot differentiate " + what +
                               ": the derivative of a function in it has no closed form");
  }
}

}  // namespace

ex Definitions::define(const std::string& name, const ex& value) {
  if (is_trivial(value)) return value;
  GiNaC::realsymbol symbol(name);
  items.emplace_back(symbol, value);
  by_symbol[symbol] = value;
  return symbol;
}

ex Definitions::define_grouped(const std::string& name, const ex& value) {
  ex symbol = define(name, value);
  if (GiNaC::is_a<GiNaC::symbol>(symbol) && by_symbol.count(symbol)) grouped.insert(symbol);
  return symbol;
}

ex Definitions::expand_definitions(const ex& e) const {
  ex current = e;
  // definitions only refer to earlier ones: substituting in reverse order resolves all
  for (auto it = items.rbegin(); it != items.rend(); ++it)
    current = current.subs(GiNaC::exmap{{it->first, it->second}});
  return current;
}

namespace {

// The masses (v1) or the mass matrix (v2) and the kinetic energy 1/2 v^T M v.
void mass_terms(const Model& model, SymbolicModel& out) {
  const std::size_t n = model.coordinates.size();
  out.mass_matrix = model.mass_matrix;
  if (!model.generalized) {
    for (std::size_t i = 0; i < n; ++i) {
      out.masses.push_back(model.mass_of(i));
      out.kinetic_energy +=
          GiNaC::numeric(1, 2) * model.mass_of(i) * GiNaC::pow(model.coordinates[i].velocity, 2);
    }
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const ex& vi = model.coordinates[i].velocity;
    out.kinetic_energy += GiNaC::numeric(1, 2) * model.mass_matrix[i][i] * GiNaC::pow(vi, 2);
    for (std::size_t j = i + 1; j < n; ++j)
      out.kinetic_energy += model.mass_matrix[i][j] * vi * model.coordinates[j].velocity;
  }
}

// The constraint Jacobian G and all bilateral rows at velocity level, C v + c = 0: the
// constraints' gradients first, then the velocity constraints' coefficients of v.
void bilateral_rows(const Model& model, SymbolicModel& out) {
  Definitions& defs = out.definitions;
  const std::size_t n = model.coordinates.size();
  const std::size_t k = model.constraints.size();
  std::vector<std::vector<ex>> G(k, std::vector<ex>(n));
  for (std::size_t a = 0; a < k; ++a) {
    const ConstraintExpr& c = model.constraints[a];
    out.constraint_residuals.push_back(c.expr);
    for (std::size_t i = 0; i < n; ++i) {
      const ex d = real_derivative(c.expr, model.coordinates[i].position);
      require_differentiated(d, "constraint '" + c.name + "'");
      G[a][i] = defs.define("G_" + c.name + "_" + model.coordinates[i].name, d);
    }
  }
  out.constraint_jacobian = G;

  std::vector<std::vector<ex>>& C = out.bilateral_rows;
  std::vector<ex>& c_offset = out.bilateral_offsets;
  for (std::size_t a = 0; a < k; ++a) {
    C.push_back(G[a]);
    const ex dt = real_derivative(model.constraints[a].expr, model.time);
    require_differentiated(dt, "constraint '" + model.constraints[a].name + "'");
    c_offset.push_back(defs.define("c_" + model.constraints[a].name, dt));
  }
  GiNaC::exmap at_rest;
  for (const Coordinate& c : model.coordinates) at_rest[c.velocity] = 0;
  for (const VelocityConstraint& h : model.velocity_constraints) {
    std::vector<ex> row(n);
    for (std::size_t i = 0; i < n; ++i)
      row[i] = defs.define("C_" + h.name + "_" + model.coordinates[i].name,
                           real_derivative(h.expr, model.coordinates[i].velocity));
    C.push_back(row);
    c_offset.push_back(defs.define("c_" + h.name, h.expr.subs(at_rest)));
  }
}

// One contact's gradient, projected gradient R and single-contact impact (1.4); its projection
// is appended to `projected` for the impact sets' couplings.
SymbolicContact symbolic_contact(const Model& model, const ConstraintExpr& c,
                                 BilateralProjection& projection, const MassFactorization& metric,
                                 const ex& det_ratio, Definitions& defs,
                                 std::vector<ProjectedGradient>& projected,
                                 std::vector<std::vector<ex>>& metric_gradients) {
  const std::size_t n = model.coordinates.size();
  // the bilateral rows: constraints, then velocity constraints (as bilateral_rows lists them)
  const std::size_t rows = model.constraints.size() + model.velocity_constraints.size();
  SymbolicContact contact;
  contact.name = c.name;
  contact.phi = c.expr;
  contact.restitution = c.restitution;
  std::vector<ex> b(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ex d = real_derivative(c.expr, model.coordinates[i].position);
    require_differentiated(d, "contact '" + c.name + "'");
    b[i] = defs.define("b_" + c.name + "_" + model.coordinates[i].name, d);
  }
  contact.gradient = b;
  const ex b0 = real_derivative(c.expr, model.time);
  require_differentiated(b0, "contact '" + c.name + "'");
  contact.time_derivative = defs.define("b0_" + c.name, b0);
  ContactImpact& imp = contact.impact;
  // the projection runs in u = L^T v (mass_factorization.hpp): gradient L^-1 b, R = L^-T R_u
  metric_gradients.push_back(metric.to_metric(b, "bu_" + c.name));
  const std::vector<ex>& bu = metric_gradients.back();
  projected.push_back(projection.project(c.name, bu));
  const ProjectedGradient& pg = projected.back();
  imp.R = metric.to_velocity(pg.R, "Rv_" + c.name);
  imp.sum_m_R2 = pg.sum_m_R2;
  imp.normal_velocity_before =
      defs.define("gamma0_" + c.name, sum_over(n, [&](std::size_t i) {
                                        return b[i] * model.coordinates[i].velocity;
                                      }) + contact.time_derivative);
  // (1.4), with the release scaled by the restitution (e = 1: the paper's factor 2)
  imp.mu =
      defs.define("mu_" + c.name, (1 + c.restitution) * imp.normal_velocity_before / imp.sum_m_R2);
  for (std::size_t i = 0; i < n; ++i)
    imp.velocities_after.push_back(model.coordinates[i].velocity + imp.mu * imp.R[i]);
  for (std::size_t a = 0; a < rows; ++a)
    imp.multipliers.push_back(-imp.mu * pg.multiplier_direction[a]);
  imp.normal_velocity_after =
      sum_over(n, [&](std::size_t i) { return b[i] * imp.velocities_after[i]; }) +
      contact.time_derivative;
  imp.det_ratio = det_ratio;
  // without bilateral rows P = M^-1 and sum m R^2 = b M^-1 b: the ratio is 1 exactly
  imp.normal_ratio = rows == 0 ? ex(1) : imp.sum_m_R2 / sum_over(n, [&](std::size_t i) {
                                           return GiNaC::pow(bu[i], 2) * metric.inv_d()[i];
                                         });
  return contact;
}

// u_free = v0 - M^-1 C^T a^-1 (C v0 + c), shared by every impact set (none without sets: the
// names would be unused)
std::vector<ex> free_velocity(const Model& model, SymbolicModel& out,
                              BilateralProjection& projection, const MassFactorization& metric) {
  const std::size_t n = model.coordinates.size();
  const std::vector<std::vector<ex>>& C = out.bilateral_rows;
  std::vector<ex> u_free(n);
  if (model.impacts.empty()) return u_free;
  std::vector<ex> residual(C.size());
  for (std::size_t a = 0; a < C.size(); ++a)
    residual[a] = out.definitions.define("r_" + std::to_string(a),
                                         sum_over(n, [&](std::size_t i) {
                                           return C[a][i] * model.coordinates[i].velocity;
                                         }) + out.bilateral_offsets[a]);
  const std::vector<ex> correction =
      metric.to_velocity(projection.correction(residual), "correction");
  for (std::size_t i = 0; i < n; ++i)
    u_free[i] = out.definitions.define("u_free_" + model.coordinates[i].name,
                                       model.coordinates[i].velocity - correction[i]);
  return u_free;
}

// A declared impact set: its contacts' data gathered, q1 = B u_free + b0 and the Delassus
// matrix D_jl = b_j . P b_l (upper triangle named, mirrored).
SymbolicImpactSet symbolic_impact_set(const Model& model, const ImpactSet& set, SymbolicModel& out,
                                      BilateralProjection& projection,
                                      const std::vector<ex>& u_free, const ex& det_ratio,
                                      const std::vector<ProjectedGradient>& projected,
                                      const std::vector<std::vector<ex>>& metric_gradients) {
  const std::size_t n = model.coordinates.size();
  SymbolicImpactSet s;
  s.name = set.name;
  s.contacts = set.contacts;
  s.u_free = u_free;
  s.det_ratio = det_ratio;
  const std::size_t p = set.contacts.size();
  s.delassus.assign(p, std::vector<ex>(p));
  for (std::size_t j = 0; j < p; ++j) {
    const SymbolicContact& cj = out.contacts[set.contacts[j]];
    s.normal_velocities_before.push_back(cj.impact.normal_velocity_before);
    s.R.push_back(cj.impact.R);
    s.restitution.push_back(cj.restitution);
    s.normal_ratios.push_back(cj.impact.normal_ratio);
    s.q1.push_back(sum_over(n, [&](std::size_t i) { return cj.gradient[i] * u_free[i]; }) +
                   cj.time_derivative);
    for (std::size_t l = j; l < p; ++l) {
      const SymbolicContact& cl = out.contacts[set.contacts[l]];
      // D_jl = b_j . P b_l = -b_j . R_l
      s.delassus[j][l] = s.delassus[l][j] = out.definitions.define(
          "D_" + cj.name + "_" + cl.name,
          projection.coupling(metric_gradients[set.contacts[j]], projected[set.contacts[j]],
                              projected[set.contacts[l]]));
    }
  }
  return s;
}

}  // namespace

// The stages in the order their definitions are named (the generated code lists them in that
// order): masses, bilateral rows, the projection, contacts, then the impact sets.
SymbolicModel build_symbolic_model(const Model& model, Strategy strategy) {
  SymbolicModel out;
  mass_terms(model, out);
  const MassFactorization metric(model, out.definitions);
  for (const ex& d : metric.d())
    if (std::none_of(out.mass_pivots.begin(), out.mass_pivots.end(),
                     [&](const ex& seen) { return seen.is_equal(d); }))
      out.mass_pivots.push_back(d);
  bilateral_rows(model, out);

  std::vector<std::string> coordinate_names;
  for (const Coordinate& c : model.coordinates) coordinate_names.push_back(c.name);
  // the bilateral rows in u = L^T v: L^-1 C_a (C itself when M is diagonal)
  std::vector<std::vector<ex>> metric_rows;
  for (std::size_t a = 0; a < out.bilateral_rows.size(); ++a)
    metric_rows.push_back(metric.to_metric(out.bilateral_rows[a], "Cu_" + std::to_string(a)));
  out.strategy = strategy;
  const auto projection = make_projection(
      out.strategy, {metric_rows, metric.inv_d(), metric.d(), coordinate_names}, out.definitions);
  // d = A / prod a_aa of J = C M^-1/2; M's own conditioning joins the estimate as a factor of
  // its own (codegen multiplies 1 / conditioning^2 by it); mass_pivots decide whether M is
  // positive definite at all
  const ex det_ratio = projection->det_ratio();
  out.mass_inverse_condition_squared = metric.inverse_condition_bound_squared();
  out.dense_mass = !metric.is_diagonal();

  std::vector<ProjectedGradient> projected;       // per contact, in u
  std::vector<std::vector<ex>> metric_gradients;  // per contact, L^-1 b
  for (const ConstraintExpr& c : model.contacts)
    out.contacts.push_back(symbolic_contact(model, c, *projection, metric, det_ratio,
                                            out.definitions, projected, metric_gradients));

  const std::vector<ex> u_free = free_velocity(model, out, *projection, metric);
  for (const ImpactSet& set : model.impacts)
    out.impact_sets.push_back(symbolic_impact_set(model, set, out, *projection, u_free, det_ratio,
                                                  projected, metric_gradients));
  return out;
}

}  // namespace impactgen
