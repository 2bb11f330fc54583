// @file mass_factorization.hpp: the metric of the impact. M = L D L^T (L unit lower
// triangular) unrolled over M's symbolic entries as named intermediates; in u = L^T v the
// kinetic energy is 1/2 u^T D u, diagonal, so every strategy runs unchanged on the rows L^-1 C
// and gradients L^-1 b with "masses" D, and its outputs map back by v = L^-T u. M^-1 is never
// formed. For SPD M, LDL^T without pivoting is backward stable like Cholesky (Higham, Accuracy
// and Stability, ch. 10), with no square roots.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "impactgen/model/model_ir.hpp"

namespace impactgen {

struct Definitions;

class MassFactorization {
 public:
  // v1 (and any diagonal M): L = I, D = diag(M), one named 1/m per point (v1) or coordinate
  // (v2); otherwise the unrolled LDL^T, structural zeros of M and of the fill skipped
  MassFactorization(const Model& model, Definitions& defs);

  bool is_diagonal() const { return L_.empty(); }
  const std::vector<GiNaC::ex>& d() const { return d_; }          // D_i ("masses" in u)
  const std::vector<GiNaC::ex>& inv_d() const { return inv_d_; }  // 1 / D_i
  // 1 / kappa^2 with kappa = |H|_F tr(H^-1) >= cond2(H), H = diag(M)^-1/2 M diag(M)^-1/2 (and
  // kappa <= n^1.5 cond2(H)): the factor M's rounding adds to the error bound, 1 when M is
  // diagonal. Not det(H) = prod D_i / M_ii, which shrinks exponentially with a chain's length
  // while cond(H) does not (docs/theory.md, "Format v2 (dense M)")
  const GiNaC::ex& inverse_condition_bound_squared() const { return inverse_condition_squared_; }
  // L^-1 x (forward substitution), intermediates named `name`_<coordinate>; x when diagonal
  std::vector<GiNaC::ex> to_metric(const std::vector<GiNaC::ex>& x, const std::string& name) const;
  // L^-T y (back substitution): a velocity in u back to v; y when diagonal
  std::vector<GiNaC::ex> to_velocity(const std::vector<GiNaC::ex>& y,
                                     const std::string& name) const;

 private:
  void factor(const Model& model);
  // 1 / (|H|_F tr(H^-1))^2 from M's entries and the factors (inverse_condition_bound_squared)
  GiNaC::ex condition_bound(const std::vector<std::vector<GiNaC::ex>>& M) const;

  Definitions& defs_;
  std::vector<std::string> names_;  // the coordinates' names
  std::vector<GiNaC::ex> d_, inv_d_;
  GiNaC::ex inverse_condition_squared_ = 1;
  std::vector<std::vector<GiNaC::ex>> L_;  // strictly lower part; empty: L = I
};

}  // namespace impactgen
