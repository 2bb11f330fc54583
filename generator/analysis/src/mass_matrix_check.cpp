// @file mass_matrix_check.cpp: sampled regularity of M(q) (see the header).
#include "impactgen/analysis/mass_matrix_check.hpp"

#include <random>
#include <vector>

#include "impactgen/support/bounded_evalf.hpp"
#include "impactgen/support/digits_guard.hpp"
#include "impactgen/support/exact_linear_solve.hpp"

namespace impactgen {
namespace {

using GiNaC::numeric;

constexpr int kSamples = 4;       // usable configurations wanted
constexpr int kMaxAttempts = 24;  // configurations tried at most
constexpr int kDigits = 40;       // working precision
constexpr int kPivotDigits = 25;  // a pivot below 10^-25 M_jj counts as zero

// M at one configuration with the default parameters; false when an entry is not a finite
// real number there
bool mass_matrix_at(const Model& model, const GiNaC::exmap& at,
                    std::vector<std::vector<numeric>>& out) {
  const std::size_t n = model.coordinates.size();
  out.assign(n, std::vector<numeric>(n, 0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const std::optional<numeric> value = bounded_value_at(model.mass_matrix[i][j], at);
      if (!value || !value->is_real()) return false;
      out[i][j] = *value;
    }
  return true;
}

}  // namespace

std::optional<std::size_t> singular_mass_coordinate(const Model& model) {
  if (!model.generalized) return std::nullopt;
  const DigitsGuard digits(kDigits);
  const std::size_t n = model.coordinates.size();
  std::mt19937 rng(20261216);  // fixed seed: the check is deterministic
  std::uniform_int_distribution<int> numerator(-160, 160);
  GiNaC::exmap at;
  for (const Parameter& p : model.parameters) at[p.symbol] = p.default_value;
  const numeric tiny = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -kPivotDigits).evalf());
  int samples = 0;
  std::size_t first = n;  // the smallest index singular at every sample so far (n: none)
  for (int attempt = 0; attempt < kMaxAttempts && samples < kSamples; ++attempt) {
    for (const Coordinate& c : model.coordinates) {
      const int k = numerator(rng);
      at[c.position] = numeric(k == 0 ? 7 : k, 64);
    }
    std::vector<std::vector<numeric>> M;
    if (!mass_matrix_at(model, at, M)) continue;
    const std::size_t j = first_small_ldlt_pivot(M, 0, tiny);
    if (j == n) return std::nullopt;  // regular here: M is generically regular
    first = samples == 0 ? j : std::max(first, j);
    ++samples;
  }
  if (samples < kSamples) return std::nullopt;  // too few usable samples to tell
  return first;
}

bool check_mass_matrix(const Model& model, Diagnostics& diags) {
  const std::optional<std::size_t> j = singular_mass_coordinate(model);
  if (!j) return true;
  const Coordinate& c = model.coordinates[*j];
  diags.error(c.pos, "the mass matrix is singular at every sampled configuration: coordinate '" +
                         c.name +
                         "' moves no mass that the coordinates before it do not already move "
                         "(a coordinate that moves no mass, or two coordinates that move the "
                         "same thing)");
  return false;
}

}  // namespace impactgen
