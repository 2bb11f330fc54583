// @file mass_matrix_check.hpp: refuses a format v2 model whose mass matrix M(q) is singular
// everywhere: its generic rank, the rank at a generic configuration, is below the number of
// coordinates (a coordinate that moves no mass independently of the others).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "impactgen/model/diagnostics.hpp"
#include "impactgen/model/model_ir.hpp"

namespace impactgen {

// M(q) of rank below the number n of coordinates.
struct DeficientMassMatrix {
  std::size_t rank = 0;  // the largest rank found, < n
  // the coordinates that move no mass that the coordinates before them do not already move
  // (the dependent LDL^T columns), n - rank of them; empty when the bound below decided
  std::vector<std::size_t> dependent;
  // rank <= this sum of the points' and bodies' degrees of freedom (a point one per position
  // entry, a planar body 3, a spatial body 6) < n: decided exactly, without sampling
  bool by_degrees_of_freedom = false;
};

// The sum of the degrees of freedom of the points and bodies of a v2 model: a bound on the rank
// of M(q) = sum J^T m J + J_w^T I J_w at every configuration.
std::size_t mass_degrees_of_freedom(const Model& model);

// nullopt when M is regular at some configuration (or the model is v1, whose M is the positive
// diagonal of masses, or fewer than two sampled configurations have a finite M). Otherwise the
// degrees-of-freedom bound, or the largest rank of M at 4 random configurations with the
// default parameters, each evaluated at 40 and 80 digits (an LDL^T pivot below 10^-25 M_kk, or
// one that shrinks by 10^20 from 40 to 80 digits, rounding noise, is zero).
std::optional<DeficientMassMatrix> deficient_mass_matrix(const Model& model);

// reports deficient_mass_matrix as an error at the first dependent coordinate (the first
// coordinate for the bound); false when there was one
bool check_mass_matrix(const Model& model, Diagnostics& diags);

}  // namespace impactgen
