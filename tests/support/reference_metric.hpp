// @file reference_metric.hpp: the exact mass matrix of a high-precision reference result
// (impactgen::ReferenceImpact, generator/reference), for the tests' exact norms in both model
// formats: its mass_matrix when it has one (format v2, and v1 where the reference fills it),
// else diag(masses) (format v1).
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <vector>

namespace impactgen_test {

// M at the reference's state, n x n, exact
template <typename Reference>
std::vector<std::vector<GiNaC::numeric>> reference_mass_matrix(const Reference& ref) {
  if constexpr (requires { ref.mass_matrix; }) {
    if (!ref.mass_matrix.empty()) return ref.mass_matrix;
  }
  const std::size_t n = ref.masses.size();
  std::vector<std::vector<GiNaC::numeric>> M(n, std::vector<GiNaC::numeric>(n, 0));
  for (std::size_t i = 0; i < n; ++i) M[i][i] = ref.masses[i];
  return M;
}

// d^T M d, exact
inline GiNaC::numeric exact_quadratic_form(const std::vector<std::vector<GiNaC::numeric>>& M,
                                           const std::vector<GiNaC::numeric>& d) {
  GiNaC::numeric sum = 0;
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = 0; j < d.size(); ++j)
      if (!M[i][j].is_zero()) sum += M[i][j] * d[i] * d[j];
  return sum;
}

}  // namespace impactgen_test
