// @file test_mass_factorization.cpp: the unrolled LDL^T of a symbolic mass matrix: L D L^T = M
// exactly (as rational functions of M's entries), M's structural zeros stay zeros of L where no
// fill reaches them, the substitutions invert L and L^T, and a diagonal M gives no L at all.
#include <gtest/gtest.h>

#include "impactgen/symbolic/mass_factorization.hpp"
#include "impactgen/symbolic/symbolic_impact.hpp"

namespace {

using GiNaC::ex;

// a v2 model IR with coordinates a, b, c, d and the given M (only what the factorization reads)
impactgen::Model model_with(const std::vector<std::vector<ex>>& M) {
  impactgen::Model model;
  model.generalized = true;
  for (const char* name : {"a", "b", "c", "d"}) {
    if (model.coordinates.size() == M.size()) break;
    model.coordinates.push_back(
        {name, GiNaC::realsymbol(name), GiNaC::realsymbol(std::string("v_") + name), 0, {}});
  }
  model.mass_matrix = M;
  return model;
}

// x with every definition substituted and the result normalised
ex resolved(const impactgen::Definitions& defs, const ex& x) {
  return defs.expand_definitions(x).normal();
}

// a symmetric 4x4 with symbolic entries and a structural zero at (3, 0) and (2, 1)
std::vector<std::vector<ex>> symbolic_mass_matrix() {
  std::vector<std::vector<ex>> M(4, std::vector<ex>(4, 0));
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j <= i; ++j)
      if (!((i == 3 && j == 0) || (i == 2 && j == 1)))
        M[i][j] = M[j][i] = GiNaC::realsymbol("m" + std::to_string(i) + std::to_string(j));
  return M;
}

TEST(MassFactorization, LdltReproducesTheMassMatrixExactly) {
  const auto M = symbolic_mass_matrix();
  impactgen::Definitions defs;
  const impactgen::MassFactorization f(model_with(M), defs);
  ASSERT_FALSE(f.is_diagonal());
  // M e_j = L D L^T e_j: apply L^T^-1 ... through the substitutions: x = L^-T D^-1 L^-1 (M e_j)
  // must be e_j
  for (std::size_t j = 0; j < 4; ++j) {
    std::vector<ex> column(4);
    for (std::size_t i = 0; i < 4; ++i) column[i] = M[i][j];
    std::vector<ex> y = f.to_metric(column, "y" + std::to_string(j));
    for (std::size_t i = 0; i < 4; ++i) y[i] = y[i] * f.inv_d()[i];
    const std::vector<ex> x = f.to_velocity(y, "x" + std::to_string(j));
    for (std::size_t i = 0; i < 4; ++i)
      EXPECT_EQ(resolved(defs, x[i]), ex(i == j ? 1 : 0)) << "column " << j << ", row " << i;
  }
}

// 1 / kappa^2 = 1 / (|H|_F^2 tr(H^-1)^2), H = diag(M)^-1/2 M diag(M)^-1/2, exactly: |H|_F^2 =
// sum M_ij^2 / (M_ii M_jj) and tr(H^-1) = sum M_ii (M^-1)_ii, from GiNaC's own inverse of M
TEST(MassFactorization, ConditionBoundIsFrobeniusTimesInverseTrace) {
  const auto M = symbolic_mass_matrix();
  impactgen::Definitions defs;
  const impactgen::MassFactorization f(model_with(M), defs);
  GiNaC::matrix m(4, 4);
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 4; ++j) m(i, j) = M[i][j];
  const GiNaC::matrix inverse = m.inverse();
  ex frobenius2 = 0, trace = 0;
  for (unsigned i = 0; i < 4; ++i) {
    trace += M[i][i] * inverse(i, i);
    for (unsigned j = 0; j < 4; ++j) frobenius2 += GiNaC::pow(M[i][j], 2) / (M[i][i] * M[j][j]);
  }
  const ex expected = 1 / (frobenius2 * GiNaC::pow(trace, 2));
  EXPECT_TRUE((resolved(defs, f.inverse_condition_bound_squared()) - expected).normal().is_zero());
  ASSERT_EQ(f.d().size(), 4u);  // the pivots whose signs decide definiteness
}

TEST(MassFactorization, StructuralZerosWithoutFillStayOutOfTheCode) {
  // M tridiagonal: L is bidiagonal, so L^-1 applied to e_0 reaches every row but L^-T e_3 only
  // needs the subdiagonal; no definition names an entry below the subdiagonal
  std::vector<std::vector<ex>> M(4, std::vector<ex>(4, 0));
  for (std::size_t i = 0; i < 4; ++i) {
    M[i][i] = GiNaC::realsymbol("d" + std::to_string(i));
    if (i > 0) M[i][i - 1] = M[i - 1][i] = GiNaC::realsymbol("s" + std::to_string(i));
  }
  impactgen::Definitions defs;
  const impactgen::MassFactorization f(model_with(M), defs);
  int l_entries = 0;
  for (const auto& [symbol, value] : defs.items) {
    const std::string name = GiNaC::ex_to<GiNaC::symbol>(symbol).get_name();
    if (name.rfind("L_", 0) == 0) ++l_entries;
    for (const char* far : {"L_c_a", "L_d_a", "L_d_b", "E_c_a", "E_d_a", "E_d_b"})
      EXPECT_NE(name, far) << "fill-in where a tridiagonal M has none";
  }
  EXPECT_EQ(l_entries, 3);  // the subdiagonal only
}

TEST(MassFactorization, DiagonalMassMatrixNeedsNoTriangularFactor) {
  const GiNaC::realsymbol m0("m0"), m1("m1");
  impactgen::Definitions defs;
  const impactgen::MassFactorization f(model_with({{m0, 0}, {0, m1}}), defs);
  EXPECT_TRUE(f.is_diagonal());
  EXPECT_EQ(resolved(defs, f.inv_d()[1]), 1 / ex(m1));
  EXPECT_EQ(f.to_metric({m0, m1}, "x")[0], ex(m0));  // identity: no definitions
  EXPECT_EQ(f.inverse_condition_bound_squared(), ex(1));
}

}  // namespace
