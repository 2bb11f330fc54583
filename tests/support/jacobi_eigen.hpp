// @file jacobi_eigen.hpp: eigenvalues of a symmetric matrix at GiNaC's working precision, the
// high-precision truth of the accuracy tests (tests/support/hard_case_eval.cpp, the pendulum
// chains' conditioning test), and the mass-matrix quantities derived from them.
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace impactgen_hard {

using JacobiMatrix = std::vector<std::vector<GiNaC::numeric>>;

// a = V diag(lambda) V^T for the symmetric matrix a, by cyclic Jacobi rotations at the current
// Digits (V's columns are the eigenvectors)
void eigen_decomposition(JacobiMatrix a, std::vector<GiNaC::numeric>& lambda, JacobiMatrix& V);

// What the generated routines' conditioning estimate of a dense M is measured against: H =
// diag(M)^-1/2 M diag(M)^-1/2, its cond2 and det (M's Hadamard ratio) and the exact value of the
// generated bound kappa_M = |H|_F tr(H^-1) (mass_factorization.hpp), from H's eigenvalues at
// `digits` digits. cond_h and kappa are +inf when H is not positive definite.
struct ScaledMassConditioning {
  double cond_h = 1, det_h = 1, kappa = 1;
};
ScaledMassConditioning scaled_mass_conditioning(const JacobiMatrix& M, int digits);

}  // namespace impactgen_hard
