// @file mass_matrix_at_state.hpp: the mass matrix M(q) of a model at an exact state (T = 1/2
// v^T M v), its positive-definiteness test and the products the reference takes with it. Exact
// zeros of M are skipped in every product, so a diagonal M (every format v1 model) gives the
// very numbers of the former per-coordinate masses: m_i v_i, 1/2 sum m_i v_i^2, p_i / m_i.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

#include "impactgen/model/model_ir.hpp"
#include "impactgen/support/exact_linear_solve.hpp"

namespace impactgen {

// M at the substitution `at` (positions, parameters, t): exact where the entries are rational
// there, else CLN floats at the current GiNaC::Digits (exact is then cleared). The upper triangle
// is evaluated and mirrored, so the result is exactly symmetric.
NumericMatrix mass_matrix_at(const Model& model, const GiNaC::exmap& at, bool& exact);

// true when the symmetric M is positive definite: every pivot of its LDL^T factorization (no
// pivoting) is positive, and, when M is inexact, above relative_pivot_floor(M, digits)
bool positive_definite(const NumericMatrix& M, bool exact, int digits);

// true when every off-diagonal entry of M is an exact zero
bool is_diagonal(const NumericMatrix& M);

// the diagonal of M
NumericVector diagonal_of(const NumericMatrix& M);

// M v
NumericVector mass_times(const NumericMatrix& M, const NumericVector& v);

// 1/2 v^T M v (diagonal M: the sum of m_i v_i^2 / 2 in coordinate order)
GiNaC::numeric kinetic_energy(const NumericMatrix& M, const NumericVector& v);

// M^-1 p: p_i / m_i for a diagonal M, else Gaussian elimination (nullopt when singular, with
// the reference's pivot floor when inexact)
std::optional<NumericVector> mass_solve(const NumericMatrix& M, const NumericVector& p, bool exact,
                                        int digits);

// the message of a reference result whose M is singular or not positive definite at the state
extern const char* const kMassMatrixNotPositiveDefinite;

}  // namespace impactgen
