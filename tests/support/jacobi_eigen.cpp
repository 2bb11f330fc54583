// @file jacobi_eigen.cpp: the Jacobi eigen-decomposition and the scaled mass matrix's
// conditioning of jacobi_eigen.hpp.
#include "jacobi_eigen.hpp"

#include <algorithm>
#include <limits>

namespace impactgen_hard {

using GiNaC::numeric;

// a = V diag(lambda) V^T for the symmetric matrix a, by cyclic Jacobi rotations at the current
// Digits (V's columns are the eigenvectors)
void eigen_decomposition(JacobiMatrix a, std::vector<numeric>& lambda, JacobiMatrix& V) {
  const std::size_t k = a.size();
  V.assign(k, std::vector<numeric>(k, 0));
  for (std::size_t p = 0; p < k; ++p) V[p][p] = 1;
  for (auto& row : a)
    for (numeric& x : row) x = GiNaC::ex_to<numeric>(x.evalf());
  const numeric tiny =
      GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -2 * static_cast<int>(GiNaC::Digits) + 10));
  // applies the rotation (c, s) to columns p, q of x
  auto rotate_columns = [k](JacobiMatrix& x, std::size_t p, std::size_t q, const numeric& c,
                            const numeric& s) {
    for (std::size_t r = 0; r < k; ++r) {
      const numeric xp = x[r][p], xq = x[r][q];
      x[r][p] = c * xp - s * xq;
      x[r][q] = s * xp + c * xq;
    }
  };
  for (int sweep = 0; sweep < 100; ++sweep) {
    numeric off = 0, diag = 0;
    for (std::size_t p = 0; p < k; ++p) {
      diag += a[p][p] * a[p][p];
      for (std::size_t q = p + 1; q < k; ++q) off += a[p][q] * a[p][q];
    }
    if (off <= tiny * diag) break;
    for (std::size_t p = 0; p < k; ++p) {
      for (std::size_t q = p + 1; q < k; ++q) {
        if (a[p][q].is_zero()) continue;
        const numeric theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const numeric t = (theta >= 0 ? numeric(1) : numeric(-1)) /
                          (GiNaC::abs(theta) + GiNaC::sqrt(theta * theta + 1));
        const numeric c = 1 / GiNaC::sqrt(t * t + 1), s = t * c;
        rotate_columns(a, p, q, c, s);  // a <- R^T a R, R the rotation in the (p, q) plane
        for (std::size_t r = 0; r < k; ++r) {
          const numeric ap = a[p][r], aq = a[q][r];
          a[p][r] = c * ap - s * aq;
          a[q][r] = s * ap + c * aq;
        }
        a[p][q] = a[q][p] = 0;
        rotate_columns(V, p, q, c, s);
      }
    }
  }
  lambda.clear();
  for (std::size_t p = 0; p < k; ++p) lambda.push_back(a[p][p]);
}

ScaledMassConditioning scaled_mass_conditioning(const JacobiMatrix& M, int digits) {
  const std::size_t n = M.size();
  const long saved = GiNaC::Digits;
  GiNaC::Digits = digits;
  JacobiMatrix H(n, std::vector<numeric>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      H[i][j] = GiNaC::ex_to<numeric>((M[i][j] / GiNaC::sqrt(M[i][i] * M[j][j])).evalf());
  std::vector<numeric> lambda;
  JacobiMatrix V;
  eigen_decomposition(H, lambda, V);
  numeric lo = lambda[0], hi = lambda[0], det = 1, frobenius2 = 0, inverse_trace = 0;
  for (const numeric& x : lambda) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    det *= x;
    frobenius2 += x * x;  // |H|_F^2 = sum lambda^2
    if (!x.is_zero()) inverse_trace += 1 / x;
  }
  ScaledMassConditioning out;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  out.det_h = det.to_double();
  out.cond_h = lo > 0 ? (hi / lo).to_double() : kInf;
  out.kappa =
      lo > 0 ? (GiNaC::ex_to<numeric>(GiNaC::sqrt(frobenius2).evalf()) * inverse_trace).to_double()
             : kInf;
  GiNaC::Digits = saved;
  return out;
}

}  // namespace impactgen_hard
