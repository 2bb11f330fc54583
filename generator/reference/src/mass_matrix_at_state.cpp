// @file mass_matrix_at_state.cpp: M(q) at an exact state and the reference's products with it.
#include "impactgen/reference/mass_matrix_at_state.hpp"

#include "impactgen/reference/reference_impact.hpp"

namespace impactgen {

using GiNaC::numeric;

const char* const kMassMatrixNotPositiveDefinite =
    "the mass matrix M is singular or not positive definite at this state";

NumericMatrix mass_matrix_at(const Model& model, const GiNaC::exmap& at, bool& exact) {
  const std::size_t n = model.mass_matrix.size();
  NumericMatrix M(n, NumericVector(n, 0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i; j < n; ++j)
      M[i][j] = M[j][i] = evaluate_at(model.mass_matrix[i][j], at, exact);
  return M;
}

bool positive_definite(const NumericMatrix& M, bool exact, int digits) {
  const numeric floor = exact ? numeric(0) : relative_pivot_floor(M, digits);
  return first_small_ldlt_pivot(M, floor, 0) == M.size();
}

bool is_diagonal(const NumericMatrix& M) {
  for (std::size_t i = 0; i < M.size(); ++i)
    for (std::size_t j = 0; j < M.size(); ++j)
      if (i != j && !M[i][j].is_zero()) return false;
  return true;
}

NumericVector diagonal_of(const NumericMatrix& M) {
  NumericVector d;
  for (std::size_t i = 0; i < M.size(); ++i) d.push_back(M[i][i]);
  return d;
}

NumericVector mass_times(const NumericMatrix& M, const NumericVector& v) {
  NumericVector out(v.size(), 0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    bool first = true;  // a diagonal M gives m_i v_i itself, not 0 + m_i v_i
    for (std::size_t j = 0; j < v.size(); ++j) {
      if (M[i][j].is_zero()) continue;
      out[i] = first ? M[i][j] * v[j] : out[i] + M[i][j] * v[j];
      first = false;
    }
  }
  return out;
}

numeric kinetic_energy(const NumericMatrix& M, const NumericVector& v) {
  numeric s = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = 0; j < v.size(); ++j)
      if (!M[i][j].is_zero()) s += M[i][j] * v[i] * v[j] / 2;
  return s;
}

std::optional<NumericVector> mass_solve(const NumericMatrix& M, const NumericVector& p, bool exact,
                                        int digits) {
  if (is_diagonal(M)) {
    NumericVector x;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (M[i][i].is_zero()) return std::nullopt;
      x.push_back(p[i] / M[i][i]);
    }
    return x;
  }
  return solve_linear_system(M, p, exact ? numeric(0) : relative_pivot_floor(M, digits));
}

}  // namespace impactgen
