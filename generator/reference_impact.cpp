// @file reference_impact.cpp: exact / CLN high-precision reference impact via the KKT system.
#include "reference_impact.hpp"

#include <cln/rational.h>
#include <cln/real.h>

#include <sstream>

#include "expression_dag.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

// value of e at the substitution: exact when rational, else evaluated at the current Digits
numeric evaluate(const ex& e, const GiNaC::exmap& at, bool& exact) {
  ex value = e.subs(at);
  if (GiNaC::is_a<numeric>(value) && GiNaC::ex_to<numeric>(value).is_rational())
    return GiNaC::ex_to<numeric>(value);
  exact = false;
  value = value.evalf();
  if (!GiNaC::is_a<numeric>(value) || !GiNaC::ex_to<numeric>(value).is_real())
    throw std::runtime_error("the model does not evaluate to a real number at this state");
  return GiNaC::ex_to<numeric>(value);
}

// solves A x = r by Gaussian elimination with partial pivoting; false when singular
// (an exact zero pivot, or one below `tiny` times the largest entry when inexact)
bool solve(std::vector<std::vector<numeric>> A, std::vector<numeric> r, bool exact, int digits,
           std::vector<numeric>& x) {
  const std::size_t n = A.size();
  numeric largest = 0;
  for (const auto& row : A)
    for (const numeric& a : row) largest = std::max(largest, GiNaC::abs(a));
  const numeric tiny = largest * GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -(digits - 8)));
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    for (std::size_t i = col + 1; i < n; ++i)
      if (GiNaC::abs(A[i][col]) > GiNaC::abs(A[pivot][col])) pivot = i;
    if (A[pivot][col].is_zero() || (!exact && GiNaC::abs(A[pivot][col]) <= tiny)) return false;
    std::swap(A[pivot], A[col]);
    std::swap(r[pivot], r[col]);
    for (std::size_t i = col + 1; i < n; ++i) {
      if (A[i][col].is_zero()) continue;
      const numeric factor = A[i][col] / A[col][col];
      for (std::size_t j = col; j < n; ++j) A[i][j] -= factor * A[col][j];
      r[i] -= factor * r[col];
    }
  }
  x.assign(n, 0);
  for (std::size_t i = n; i-- > 0;) {
    numeric sum = r[i];
    for (std::size_t j = i + 1; j < n; ++j) sum -= A[i][j] * x[j];
    x[i] = sum / A[i][i];
  }
  return true;
}

}  // namespace

ReferenceImpact reference_impact(const Model& model, std::size_t contact, const ExactState& state,
                                 int digits) {
  const long saved_digits = GiNaC::Digits;
  GiNaC::Digits = digits + 10;  // guard digits for the elimination
  ReferenceImpact out;
  const std::size_t n = model.coordinates.size(), k = model.constraints.size();
  GiNaC::exmap at;
  for (std::size_t i = 0; i < n; ++i) at[model.coordinates[i].position] = state.positions[i];
  for (std::size_t p = 0; p < model.parameters.size(); ++p)
    at[model.parameters[p].symbol] = state.parameters[p];
  bool& exact = out.exact;
  for (std::size_t i = 0; i < n; ++i) out.masses.push_back(evaluate(model.mass_of(i), at, exact));
  out.constraint_jacobian.assign(k, std::vector<numeric>(n));
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t i = 0; i < n; ++i)
      out.constraint_jacobian[a][i] = evaluate(
          model.constraints[a].expr.diff(model.coordinates[i].position), at, exact);
  const ex& phi = model.contacts.at(contact).expr;
  for (std::size_t i = 0; i < n; ++i)
    out.contact_gradient.push_back(evaluate(phi.diff(model.coordinates[i].position), at, exact));
  const auto& b = out.contact_gradient;
  const auto& v0 = state.velocities;
  numeric gamma0 = 0, energy0 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    gamma0 += b[i] * v0[i];
    energy0 += out.masses[i] * v0[i] * v0[i] / 2;
  }
  out.normal_velocity_before = gamma0;
  out.kinetic_energy_before = energy0;
  if (!gamma0.is_negative()) {
    out.status = ImpactStatus::not_approaching;
    out.velocities_after = v0;
    out.multipliers.assign(k, 0);
    out.mu = 0;
    out.normal_velocity_after = gamma0;
    out.kinetic_energy_after = energy0;
    GiNaC::Digits = saved_digits;
    return out;
  }
  // unknowns (dv, lambda, mu): M dv + G^T lambda + mu b = 0, G dv = 0, b.dv = -2 gamma0
  const std::size_t size = n + k + 1;
  std::vector<std::vector<numeric>> A(size, std::vector<numeric>(size, 0));
  std::vector<numeric> rhs(size, 0);
  for (std::size_t i = 0; i < n; ++i) {
    A[i][i] = out.masses[i];
    for (std::size_t a = 0; a < k; ++a) {
      A[i][n + a] = out.constraint_jacobian[a][i];
      A[n + a][i] = out.constraint_jacobian[a][i];
    }
    A[i][n + k] = b[i];
    A[n + k][i] = b[i];
  }
  rhs[n + k] = -2 * gamma0;
  std::vector<numeric> x;
  if (!solve(A, rhs, exact, digits, x)) {
    out.status = ImpactStatus::degenerate;
    GiNaC::Digits = saved_digits;
    return out;
  }
  numeric gamma = 0, energy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    out.velocities_after.push_back(v0[i] + x[i]);
    gamma += b[i] * out.velocities_after[i];
    energy += out.masses[i] * out.velocities_after[i] * out.velocities_after[i] / 2;
  }
  for (std::size_t a = 0; a < k; ++a) out.multipliers.push_back(x[n + a]);
  out.mu = x[n + k];
  out.normal_velocity_after = gamma;
  out.kinetic_energy_after = energy;
  GiNaC::Digits = saved_digits;
  return out;
}

std::string decimal_string(const numeric& value, int digits) {
  if (value.is_rational()) return decimal_literal(value, digits);
  // a CLN float: its exact binary value, then correctly rounded to decimal
  const cln::cl_R real = cln::the<cln::cl_R>(value.to_cl_N());
  return decimal_literal(numeric(cln::cl_N(cln::rational(real))), digits);
}

}  // namespace impactgen
