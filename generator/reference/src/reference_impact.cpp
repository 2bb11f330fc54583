// @file reference_impact.cpp: exact / CLN high-precision reference impact via the KKT system.
#include "impactgen/reference/reference_impact.hpp"

#include <cln/rational.h>
#include <cln/real.h>

#include <optional>
#include <sstream>
#include <string>

#include "impactgen/reference/mass_matrix_at_state.hpp"
#include "impactgen/support/bounded_evalf.hpp"
#include "impactgen/support/decimal_text.hpp"
#include "impactgen/support/digits_guard.hpp"
#include "impactgen/support/exact_linear_solve.hpp"
#include "impactgen/support/input_limits.hpp"
#include "impactgen/support/pole_free_subs.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

// x with A x = r; nullopt when singular: an exact zero pivot, or, when the system is inexact,
// one below relative_pivot_floor (8 digits of margin under the working precision)
std::optional<std::vector<numeric>> solve(const std::vector<std::vector<numeric>>& A,
                                          const std::vector<numeric>& r, bool exact, int digits) {
  return solve_linear_system(A, r, exact ? numeric(0) : relative_pivot_floor(A, digits));
}

// every model quantity the impact needs, evaluated at an exact state
struct NumericSystem {
  bool exact = true;
  NumericMatrix M;                      // the mass matrix
  bool positive_definite = true;        // M (else the impact is degenerate)
  std::vector<std::vector<numeric>> G;  // holonomic rows
  std::vector<std::vector<numeric>> C;  // all bilateral rows at velocity level
  std::vector<numeric> c;               // their offsets (C v + c = 0)
  std::vector<std::vector<numeric>> B;  // contact gradients
  std::vector<numeric> b0;              // contact offsets dphi/dt
  std::vector<numeric> restitution;
};

// the system at the state; M's definiteness is decided with the reference's pivot floor
NumericSystem evaluate_system(const Model& model, const std::vector<std::size_t>& contacts,
                              const ExactState& state, int digits) {
  NumericSystem sys;
  const std::size_t n = model.coordinates.size();
  const GiNaC::exmap at = state_substitution(model, state);
  bool& exact = sys.exact;
  sys.M = mass_matrix_at(model, at, exact);
  auto gradient = [&](const ex& e) {
    std::vector<numeric> row;
    for (std::size_t i = 0; i < n; ++i)
      row.push_back(evaluate_at(e.diff(model.coordinates[i].position), at, exact));
    return row;
  };
  for (const ConstraintExpr& f : model.constraints) {
    sys.G.push_back(gradient(f.expr));
    sys.C.push_back(sys.G.back());
    sys.c.push_back(evaluate_at(f.expr.diff(model.time), at, exact));
  }
  GiNaC::exmap at_rest = at;
  for (const Coordinate& c : model.coordinates) at_rest[c.velocity] = 0;
  for (const VelocityConstraint& h : model.velocity_constraints) {
    std::vector<numeric> row;
    for (std::size_t i = 0; i < n; ++i)
      row.push_back(evaluate_at(h.expr.diff(model.coordinates[i].velocity), at, exact));
    sys.C.push_back(row);
    sys.c.push_back(evaluate_at(h.expr, at_rest, exact));
  }
  for (std::size_t j : contacts) {
    const ConstraintExpr& phi = model.contacts.at(j);
    sys.B.push_back(gradient(phi.expr));
    sys.b0.push_back(evaluate_at(phi.expr.diff(model.time), at, exact));
    sys.restitution.push_back(evaluate_at(phi.restitution, at, exact));
  }
  sys.positive_definite = positive_definite(sys.M, exact, digits);
  return sys;
}

// the mass matrix into a result; v1 models also keep their masses (M's diagonal)
template <typename Result>
void record_mass_matrix(const Model& model, const NumericSystem& sys, Result& out) {
  out.mass_matrix = sys.M;
  if (!model.generalized) out.masses = diagonal_of(sys.M);
}

// a . b
numeric dot(const std::vector<numeric>& a, const std::vector<numeric>& b) {
  numeric s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// Solves the KKT system of  min ||u - target||_M  s.t.  C u + c = 0 and, for the rows in `rows`
// of `B` (given as indices), B_j u + b0_j = 0; impulses are returned with the sign
// M (u - target) = C^T kappa + B_S^T lambda_S. False when singular.
bool projected_velocity(const NumericSystem& sys, const std::vector<numeric>& target,
                        const std::vector<std::size_t>& rows, int digits, std::vector<numeric>& u,
                        std::vector<numeric>& lambda) {
  const std::size_t n = target.size(), r = sys.C.size(), s = rows.size();
  const std::size_t size = n + r + s;
  std::vector<std::vector<numeric>> A(size, std::vector<numeric>(size, 0));
  std::vector<numeric> rhs(size, 0);
  const std::vector<numeric> momentum = mass_times(sys.M, target);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) A[i][j] = sys.M[i][j];
    rhs[i] = momentum[i];
    for (std::size_t a = 0; a < r; ++a) A[i][n + a] = A[n + a][i] = -sys.C[a][i];
    for (std::size_t j = 0; j < s; ++j) A[i][n + r + j] = A[n + r + j][i] = -sys.B[rows[j]][i];
  }
  for (std::size_t a = 0; a < r; ++a) rhs[n + a] = sys.c[a];
  for (std::size_t j = 0; j < s; ++j) rhs[n + r + j] = sys.b0[rows[j]];
  const std::optional<std::vector<numeric>> solved = solve(A, rhs, sys.exact, digits);
  if (!solved) return false;
  const std::vector<numeric>& x = *solved;
  u.assign(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n));
  lambda.assign(x.begin() + static_cast<std::ptrdiff_t>(n + r), x.end());
  return true;
}

// min ||u - target||_M over C u + c = 0, B u + b0 >= 0 by exact active-set enumeration;
// lambda per contact (>= 0), gamma = B u + b0
bool contact_projection(const NumericSystem& sys, const std::vector<numeric>& target, int digits,
                        std::vector<numeric>& u, std::vector<numeric>& lambda,
                        std::vector<numeric>& gamma) {
  const std::size_t p = sys.B.size();
  numeric scale = 1;
  for (const numeric& x : target) scale = std::max(scale, GiNaC::abs(x));
  const numeric tol = sys.exact
                          ? numeric(0)
                          : scale * GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -(digits - 5)));
  for (std::size_t size = 0; size <= p; ++size) {
    for (unsigned mask = 0; mask < (1u << p); ++mask) {
      std::vector<std::size_t> rows;
      for (std::size_t j = 0; j < p; ++j)
        if (mask & (1u << j)) rows.push_back(j);
      if (rows.size() != size) continue;
      std::vector<numeric> candidate, active_lambda;
      if (!projected_velocity(sys, target, rows, digits, candidate, active_lambda)) continue;
      bool ok = true;
      for (const numeric& l : active_lambda) ok = ok && l >= -tol;
      std::vector<numeric> g(p), all_lambda(p, 0);
      for (std::size_t j = 0; j < p && ok; ++j) {
        g[j] = dot(sys.B[j], candidate) + sys.b0[j];
        if (!(mask & (1u << j))) ok = g[j] >= -tol;
      }
      if (!ok) continue;
      for (std::size_t j = 0; j < rows.size(); ++j) all_lambda[rows[j]] = active_lambda[j];
      u = candidate;
      lambda = all_lambda;
      gamma = g;
      return true;
    }
  }
  return false;
}

}  // namespace

numeric evaluate_at(const ex& e, const GiNaC::exmap& at, bool& exact) {
  const PoleFreeSubs substituted = substitute_pole_free(e, at);  // GiNaC never throws on a pole
  if (!substituted.value)
    throw std::runtime_error("the model has a pole at this state: " + substituted.describe(at));
  const ex value = *substituted.value;
  if (GiNaC::is_a<numeric>(value) && GiNaC::ex_to<numeric>(value).is_rational())
    return GiNaC::ex_to<numeric>(value);
  exact = false;
  // bounded: exp(exp(exp(x))) at x = 20 would make CLN build integers of 10^8 bits
  const std::optional<numeric> number = bounded_evalf(value);
  if (!number)
    throw std::runtime_error(
        "the model cannot be evaluated at this state: it is undefined there, or an argument of "
        "exp, sinh, cosh, sin, cos or tan (or the logarithm of a power) exceeds " +
        std::to_string(limits::kMaxEvaluationArgument) +
        " (kMaxEvaluationArgument, see Limits in docs/model-format.md)");
  if (!number->is_real())
    throw std::runtime_error("the model does not evaluate to a real number at this state");
  return *number;
}

GiNaC::exmap state_substitution(const Model& model, const ExactState& state) {
  GiNaC::exmap at;
  for (std::size_t i = 0; i < model.coordinates.size(); ++i)
    at[model.coordinates[i].position] = state.positions[i];
  for (std::size_t p = 0; p < model.parameters.size(); ++p)
    at[model.parameters[p].symbol] = state.parameters[p];
  at[model.time] = state.time;
  return at;
}

ReferenceImpact reference_impact(const Model& model, std::size_t contact, const ExactState& state,
                                 int digits) {
  const DigitsGuard guard(digits + 10);  // guard digits for the elimination
  ReferenceImpact out;
  const NumericSystem sys = evaluate_system(model, {contact}, state, digits);
  out.exact = sys.exact;
  record_mass_matrix(model, sys, out);
  out.constraint_jacobian = sys.C;
  out.bilateral_offsets = sys.c;
  out.contact_gradient = sys.B[0];
  out.contact_offset = sys.b0[0];
  out.restitution = sys.restitution[0];
  const std::size_t n = model.coordinates.size(), k = sys.C.size();
  const auto& b = out.contact_gradient;
  const auto& v0 = state.velocities;
  const numeric gamma0 = dot(b, v0) + sys.b0[0];
  out.normal_velocity_before = gamma0;
  out.kinetic_energy_before = kinetic_energy(sys.M, v0);
  if (!sys.positive_definite) {
    out.status = ImpactStatus::degenerate;
    out.reason = kMassMatrixNotPositiveDefinite;
    return out;
  }
  if (!gamma0.is_negative()) {
    out.status = ImpactStatus::not_approaching;
    out.velocities_after = v0;
    out.multipliers.assign(k, 0);
    out.mu = 0;
    out.normal_velocity_after = gamma0;
    out.kinetic_energy_after = out.kinetic_energy_before;
    return out;
  }
  // unknowns (dv, lambda, mu): M dv + C^T lambda + mu b = 0, C dv = 0, b.dv = -(1 + e) gamma0
  const std::size_t size = n + k + 1;
  std::vector<std::vector<numeric>> A(size, std::vector<numeric>(size, 0));
  std::vector<numeric> rhs(size, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) A[i][j] = sys.M[i][j];
    for (std::size_t a = 0; a < k; ++a) A[i][n + a] = A[n + a][i] = sys.C[a][i];
    A[i][n + k] = A[n + k][i] = b[i];
  }
  rhs[n + k] = -(1 + sys.restitution[0]) * gamma0;
  const std::optional<std::vector<numeric>> solved = solve(A, rhs, sys.exact, digits);
  if (!solved) {
    out.status = ImpactStatus::degenerate;
    return out;
  }
  const std::vector<numeric>& x = *solved;
  for (std::size_t i = 0; i < n; ++i) out.velocities_after.push_back(v0[i] + x[i]);
  for (std::size_t a = 0; a < k; ++a) out.multipliers.push_back(x[n + a]);
  out.mu = x[n + k];
  out.normal_velocity_after = dot(b, out.velocities_after) + sys.b0[0];
  out.kinetic_energy_after = kinetic_energy(sys.M, out.velocities_after);
  return out;
}

ReferenceMultiImpact reference_multi_impact(const Model& model,
                                            const std::vector<std::size_t>& contacts,
                                            const ExactState& state, int digits) {
  const DigitsGuard guard(digits + 10);
  ReferenceMultiImpact out;
  const NumericSystem sys = evaluate_system(model, contacts, state, digits);
  out.exact = sys.exact;
  record_mass_matrix(model, sys, out);
  out.bilateral_rows = sys.C;
  out.bilateral_offsets = sys.c;
  out.contact_gradients = sys.B;
  out.contact_offsets = sys.b0;
  out.restitution = sys.restitution;
  const std::vector<numeric>& v0 = state.velocities;
  const std::size_t p = contacts.size(), n = v0.size();
  bool approaching = false;
  for (std::size_t j = 0; j < p; ++j) {
    out.normal_velocity_before.push_back(dot(sys.B[j], v0) + sys.b0[j]);
    approaching = approaching || out.normal_velocity_before[j].is_negative();
  }
  out.kinetic_energy_before = kinetic_energy(sys.M, v0);
  auto finish = [&](ImpactStatus status) {
    out.status = status;
    return out;
  };
  if (!sys.positive_definite) {
    out.reason = kMassMatrixNotPositiveDefinite;
    return finish(ImpactStatus::degenerate);
  }
  if (!approaching) {
    out.velocities_after = out.velocities_inelastic = out.velocities_released = v0;
    out.lambda_phase1 = out.lambda_phase2 = out.lambda_total = std::vector<numeric>(p, 0);
    out.normal_velocity_after = out.normal_velocity_before;
    out.kinetic_energy_inelastic = out.kinetic_energy_after = out.kinetic_energy_before;
    return finish(ImpactStatus::not_approaching);
  }
  std::vector<numeric> gamma1, gamma2, ignored;
  if (!contact_projection(sys, v0, digits, out.velocities_inelastic, out.lambda_phase1, gamma1))
    return finish(ImpactStatus::degenerate);
  // release: the impulses e_j lambda_j again, through the bilateral constraints
  NumericSystem release = sys;
  release.c.assign(sys.c.size(), 0);
  std::vector<numeric> impulse(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < p; ++j)
      impulse[i] += sys.B[j][i] * sys.restitution[j] * out.lambda_phase1[j];
  const std::optional<std::vector<numeric>> impulse_velocity =  // M^-1 B^T (e lambda1)
      mass_solve(sys.M, impulse, sys.exact, digits);
  std::vector<numeric> delta, kappa;
  if (!impulse_velocity ||
      !projected_velocity(release, *impulse_velocity, {}, digits, delta, kappa))
    return finish(ImpactStatus::degenerate);
  for (std::size_t i = 0; i < n; ++i)
    out.velocities_released.push_back(out.velocities_inelastic[i] + delta[i]);
  if (!contact_projection(sys, out.velocities_released, digits, out.velocities_after,
                          out.lambda_phase2, gamma2))
    return finish(ImpactStatus::degenerate);
  for (std::size_t j = 0; j < p; ++j)
    out.lambda_total.push_back((1 + sys.restitution[j]) * out.lambda_phase1[j] +
                               out.lambda_phase2[j]);
  out.normal_velocity_after = gamma2;
  out.kinetic_energy_inelastic = kinetic_energy(sys.M, out.velocities_inelastic);
  out.kinetic_energy_after = kinetic_energy(sys.M, out.velocities_after);
  return finish(ImpactStatus::ok);
}

std::string decimal_string(const numeric& value, int digits) {
  if (value.is_rational()) return decimal_literal(value, digits);
  // a CLN float: its exact binary value, then correctly rounded to decimal
  const cln::cl_R real = cln::the<cln::cl_R>(value.to_cl_N());
  return decimal_literal(numeric(cln::cl_N(cln::rational(real))), digits);
}

}  // namespace impactgen
