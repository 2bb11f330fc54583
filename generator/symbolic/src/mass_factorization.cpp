// @file mass_factorization.cpp: the unrolled LDL^T of M and the substitutions (see the header).
#include "impactgen/symbolic/mass_factorization.hpp"

#include "impactgen/symbolic/bilateral_projection.hpp"
#include "impactgen/symbolic/symbolic_impact.hpp"

namespace impactgen {

using GiNaC::ex;

MassFactorization::MassFactorization(const Model& model, Definitions& defs) : defs_(defs) {
  const std::size_t n = model.coordinates.size();
  for (const Coordinate& c : model.coordinates) names_.push_back(c.name);
  if (!model.generalized) {  // v1: the points' masses, one named inverse per point
    std::vector<ex> inv_m_of_point(model.points.size());
    for (std::size_t p = 0; p < model.points.size(); ++p)
      inv_m_of_point[p] = defs.define("inv_m_" + model.points[p].name, 1 / model.points[p].mass);
    for (std::size_t i = 0; i < n; ++i) {
      d_.push_back(model.mass_of(i));
      inv_d_.push_back(inv_m_of_point[model.coordinates[i].point]);
    }
    return;
  }
  if (model.mass_matrix_is_diagonal()) {
    for (std::size_t i = 0; i < n; ++i) {
      d_.push_back(defs.define("m_" + names_[i], model.mass_matrix[i][i]));
      inv_d_.push_back(defs.define("inv_m_" + names_[i], 1 / d_.back()));
    }
    return;
  }
  factor(model);
}

// E_ij = M_ij - sum_{k<j} E_ik L_jk (= L_ij D_j), L_ij = E_ij / D_j, D_j = M_jj - sum E_jk L_jk
void MassFactorization::factor(const Model& model) {
  const std::size_t n = model.coordinates.size();
  std::vector<std::vector<ex>> M(n, std::vector<ex>(n)), E(n, std::vector<ex>(n, 0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j <= i; ++j)
      M[i][j] = defs_.define("M_" + names_[i] + "_" + names_[j], model.mass_matrix[i][j]);
  L_.assign(n, std::vector<ex>(n, 0));
  d_.assign(n, 0);
  inv_d_.assign(n, 0);
  for (std::size_t j = 0; j < n; ++j) {
    const ex dj = M[j][j] - sum_over(j, [&](std::size_t k) { return E[j][k] * L_[j][k]; });
    d_[j] = defs_.define("D_" + names_[j], dj);
    inv_d_[j] = defs_.define("inv_D_" + names_[j], 1 / d_[j]);
    for (std::size_t i = j + 1; i < n; ++i) {
      const ex e = M[i][j] - sum_over(j, [&](std::size_t k) { return E[i][k] * L_[j][k]; });
      if (e.is_zero()) continue;  // structural zero: no fill here
      E[i][j] = defs_.define("E_" + names_[i] + "_" + names_[j], e);
      L_[i][j] = defs_.define("L_" + names_[i] + "_" + names_[j], E[i][j] * inv_d_[j]);
    }
  }
  inverse_condition_squared_ = defs_.define("M_inverse_condition_squared", condition_bound(M));
}

// kappa = |H|_F tr(H^-1): lambda_max(H) <= |H|_F <= sqrt(n) lambda_max(H) and lambda_max(H^-1)
// <= tr(H^-1) <= n lambda_max(H^-1) (H is positive definite), so cond2(H) <= kappa <= n^1.5
// cond2(H). |H|_F^2 = n + 2 sum_{i>j} M_ij^2 / (M_ii M_jj); tr(H^-1) = sum_i M_ii (M^-1)_ii
// = sum_k (1 / D_k) sum_{i<=k} M_ii X_ki^2 with X = L^-1 (unit lower triangular: O(n^3 / 6),
// the order of the factorization itself). Every term is positive: no cancellation.
ex MassFactorization::condition_bound(const std::vector<std::vector<ex>>& M) const {
  const std::size_t n = M.size();
  std::vector<ex> inv_diagonal(n);
  inv_diagonal[0] = inv_d_[0];  // D_0 = M_00
  for (std::size_t i = 1; i < n; ++i)
    inv_diagonal[i] = defs_.define("inv_M_" + names_[i] + "_" + names_[i], 1 / M[i][i]);
  ex frobenius2 = static_cast<int>(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (!M[i][j].is_zero())
        frobenius2 += 2 * (M[i][j] * inv_diagonal[i]) * (M[i][j] * inv_diagonal[j]);
  // X = L^-1 by rows: X_ki = -(L_ki + sum_{i<j<k} L_kj X_ji), structural zeros skipped
  std::vector<std::vector<ex>> X(n, std::vector<ex>(n, 0));
  ex trace = 1;  // k = 0: M_00 / D_0
  for (std::size_t k = 1; k < n; ++k) {
    ex weight = M[k][k];
    for (std::size_t i = k; i-- > 0;) {
      ex x = L_[k][i];
      for (std::size_t j = i + 1; j < k; ++j)
        if (!L_[k][j].is_zero() && !X[j][i].is_zero()) x += L_[k][j] * X[j][i];
      if (x.is_zero()) continue;
      X[k][i] = defs_.define("Linv_" + names_[k] + "_" + names_[i], -x);
      weight += M[i][i] * GiNaC::pow(X[k][i], 2);
    }
    trace += inv_d_[k] * weight;
  }
  const ex frobenius2_name = defs_.define("H_frobenius2", frobenius2);
  const ex trace_name = defs_.define("H_inverse_trace", trace);
  return 1 / (frobenius2_name * GiNaC::pow(trace_name, 2));
}

std::vector<ex> MassFactorization::to_metric(const std::vector<ex>& x,
                                             const std::string& name) const {
  if (is_diagonal()) return x;
  const std::size_t n = x.size();
  std::vector<ex> y(n);
  for (std::size_t i = 0; i < n; ++i)
    y[i] = defs_.define(name + "_" + names_[i],
                        x[i] - sum_over(i, [&](std::size_t k) { return L_[i][k] * y[k]; }));
  return y;
}

std::vector<ex> MassFactorization::to_velocity(const std::vector<ex>& y,
                                               const std::string& name) const {
  if (is_diagonal()) return y;
  const std::size_t n = y.size();
  std::vector<ex> x(n);
  for (std::size_t i = n; i-- > 0;) {
    ex sum = 0;
    for (std::size_t k = i + 1; k < n; ++k)
      if (!L_[k][i].is_zero() && !x[k].is_zero()) sum += L_[k][i] * x[k];
    x[i] = defs_.define(name + "_" + names_[i], y[i] - sum);
  }
  return x;
}

}  // namespace impactgen
