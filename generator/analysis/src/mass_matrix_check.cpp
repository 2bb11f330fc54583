// @file mass_matrix_check.cpp: the generic rank of M(q) (see the header).
#include "impactgen/analysis/mass_matrix_check.hpp"

#include <random>
#include <string>
#include <vector>

#include "impactgen/support/bounded_evalf.hpp"
#include "impactgen/support/digits_guard.hpp"
#include "impactgen/support/exact_linear_solve.hpp"

namespace impactgen {
namespace {

using GiNaC::numeric;

constexpr int kSamples = 4;       // usable configurations wanted
constexpr int kMinSamples = 2;    // fewer usable ones: too few to tell, accepted
constexpr int kMaxAttempts = 32;  // configurations tried at most
constexpr int kDigits = 40;       // working precision, and twice it to tell rounding noise
constexpr int kPivotDigits = 25;  // a pivot below 10^-25 M_kk counts as zero
// a pivot that shrinks by more than 10^20 from 40 to 80 digits is noise of size 10^-digits
constexpr int kNoiseDigits = 20;

// M at one configuration with the default parameters, at `digits` significant digits; false
// when an entry is not a finite real number there
bool mass_matrix_at(const Model& model, const GiNaC::exmap& at, int digits,
                    std::vector<std::vector<numeric>>& out) {
  const DigitsGuard guard(digits);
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

// the sampled generic rank: nullopt when M is regular at a sample or too few samples are usable
std::optional<DeficientMassMatrix> sampled_rank(const Model& model) {
  const std::size_t n = model.coordinates.size();
  std::mt19937 rng(20261216);  // fixed seed: the check is deterministic
  std::uniform_int_distribution<int> numerator(-160, 160);
  GiNaC::exmap at;
  for (const Parameter& p : model.parameters) at[p.symbol] = p.default_value;
  const numeric tiny = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -kPivotDigits));
  const numeric noise = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -kNoiseDigits));
  int samples = 0;
  DeficientMassMatrix out;
  for (int attempt = 0; attempt < kMaxAttempts && samples < kSamples; ++attempt) {
    for (const Coordinate& c : model.coordinates) {
      const int k = numerator(rng);
      at[c.position] = numeric(k == 0 ? 7 : k, 64);
    }
    std::vector<std::vector<numeric>> low, high;
    if (!mass_matrix_at(model, at, kDigits, low) || !mass_matrix_at(model, at, 2 * kDigits, high))
      continue;
    const std::vector<std::size_t> dependent = dependent_ldlt_columns(low, high, tiny, noise);
    if (dependent.empty()) return std::nullopt;  // regular here: M is generically regular
    if (samples == 0 || n - dependent.size() > out.rank) out = {n - dependent.size(), dependent};
    ++samples;
  }
  if (samples < kMinSamples) return std::nullopt;
  return out;
}

// 'a', 'b' and 'c' (the names of `coordinates` of the model)
std::string listed_names(const Model& model, const std::vector<std::size_t>& coordinates) {
  std::string out;
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    if (i > 0) out += i + 1 == coordinates.size() ? (i > 1 ? ", and " : " and ") : ", ";
    out += "'" + model.coordinates[coordinates[i]].name + "'";
  }
  return out;
}

}  // namespace

std::size_t mass_degrees_of_freedom(const Model& model) {
  std::size_t dof = 0;
  for (const Point& p : model.points) dof += p.position.size();
  for (const Body& b : model.bodies) dof += b.position.size() == 2 ? 3 : 6;
  return dof;
}

std::optional<DeficientMassMatrix> deficient_mass_matrix(const Model& model) {
  if (!model.generalized) return std::nullopt;
  const std::size_t dof = mass_degrees_of_freedom(model);
  if (dof < model.coordinates.size()) return DeficientMassMatrix{dof, {}, true};
  return sampled_rank(model);
}

bool check_mass_matrix(const Model& model, Diagnostics& diags) {
  const std::optional<DeficientMassMatrix> deficient = deficient_mass_matrix(model);
  if (!deficient) return true;
  const std::size_t n = model.coordinates.size();
  const std::string rank =
      std::to_string(deficient->rank) + " < " + std::to_string(n) + " (the number of coordinates)";
  if (deficient->by_degrees_of_freedom) {
    diags.error(model.coordinates.front().pos,
                "the mass matrix has rank at most " + rank +
                    " at every configuration: its points and bodies have " +
                    std::to_string(deficient->rank) + " degree" +
                    (deficient->rank == 1 ? "" : "s") +
                    " of freedom in all (a point one per position entry, a planar body 3, a "
                    "spatial body 6), fewer than the coordinates, so some coordinates move no "
                    "mass that the others do not already move; use fewer coordinates");
    return false;
  }
  const std::vector<std::size_t>& dependent = deficient->dependent;
  const bool one = dependent.size() == 1;
  diags.error(model.coordinates[dependent.front()].pos,
              "the mass matrix has rank " + rank +
                  " at every sampled configuration: " + (one ? "coordinate " : "coordinates ") +
                  listed_names(model, dependent) + (one ? " moves" : " move") +
                  " no mass that the coordinates before " + (one ? "it do" : "them do") +
                  " not already move (a coordinate that moves no mass, or two coordinates that "
                  "move the same thing)");
  return false;
}

}  // namespace impactgen
