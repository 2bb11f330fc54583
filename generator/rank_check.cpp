// @file rank_check.cpp: generic rank of the constraint gradients by high-precision sampling.
#include "rank_check.hpp"

#include <random>

namespace impactgen {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

constexpr int kSamples = 4;
constexpr int kDigits = 40;

// gradient of expr over all coordinates at the substitution point, or nullopt if not real
std::optional<std::vector<numeric>> numeric_gradient(const ex& expr, const Model& model,
                                                     const GiNaC::exmap& point) {
  std::vector<numeric> row;
  for (const Coordinate& c : model.coordinates) {
    ex value;
    try {
      value = expr.diff(c.position).subs(point).evalf();
    } catch (const std::exception&) {
      return std::nullopt;
    }
    if (!GiNaC::is_a<numeric>(value) || !GiNaC::ex_to<numeric>(value).is_real())
      return std::nullopt;
    row.push_back(GiNaC::ex_to<numeric>(value));
  }
  return row;
}

// removes from row its components along the orthonormal basis; returns true if it is independent
bool extend_basis(std::vector<std::vector<numeric>>& basis, std::vector<numeric> row) {
  numeric norm0 = 0;
  for (const numeric& x : row) norm0 += x * x;
  if (norm0.is_zero()) return false;
  for (int pass = 0; pass < 2; ++pass) {  // twice is enough (Kahan-Parlett)
    for (const auto& e : basis) {
      numeric dot = 0;
      for (std::size_t i = 0; i < row.size(); ++i) dot += e[i] * row[i];
      for (std::size_t i = 0; i < row.size(); ++i) row[i] -= dot * e[i];
    }
  }
  numeric norm = 0;
  for (const numeric& x : row) norm += x * x;
  if (norm <= norm0 * numeric(1, 1) * GiNaC::pow(numeric(10), -2 * (kDigits - 10)).evalf())
    return false;
  const ex root = GiNaC::sqrt(norm).evalf();
  for (numeric& x : row) x = x / GiNaC::ex_to<numeric>(root);
  basis.push_back(std::move(row));
  return true;
}

}  // namespace

RankReport generic_rank(const Model& model) {
  const long saved_digits = GiNaC::Digits;
  GiNaC::Digits = kDigits;
  std::mt19937 rng(20261214);  // fixed seed: the check is deterministic
  std::uniform_int_distribution<int> numerator(-160, 160);
  const std::size_t k = model.constraints.size();
  std::vector<int> dependent_count(k, 0);
  std::vector<int> unstrikeable_count(model.contacts.size(), 0);
  int evaluated = 0;
  for (int sample = 0; sample < kSamples; ++sample) {
    GiNaC::exmap point;
    for (const Parameter& p : model.parameters) point[p.symbol] = p.default_value;
    for (const Coordinate& c : model.coordinates) {
      int n = numerator(rng);
      if (n == 0) n = 7;
      point[c.position] = numeric(n, 64);
    }
    std::vector<std::vector<numeric>> rows;
    bool ok = true;
    for (const ConstraintExpr& c : model.constraints) {
      auto row = numeric_gradient(c.expr, model, point);
      if (!row) { ok = false; break; }
      rows.push_back(std::move(*row));
    }
    std::vector<std::vector<numeric>> contact_rows;
    for (const ConstraintExpr& c : model.contacts) {
      auto row = numeric_gradient(c.expr, model, point);
      if (!row) { ok = false; break; }
      contact_rows.push_back(std::move(*row));
    }
    if (!ok) continue;
    ++evaluated;
    std::vector<std::vector<numeric>> basis;
    for (std::size_t a = 0; a < k; ++a)
      if (!extend_basis(basis, rows[a])) ++dependent_count[a];
    for (std::size_t c = 0; c < contact_rows.size(); ++c) {
      auto extended = basis;
      if (!extend_basis(extended, contact_rows[c])) ++unstrikeable_count[c];
    }
  }
  GiNaC::Digits = saved_digits;
  RankReport report;
  if (evaluated == 0) return report;
  for (std::size_t a = 0; a < k; ++a) {
    if (dependent_count[a] == evaluated) {
      report.first_dependent_constraint = a;
      break;
    }
  }
  if (!report.first_dependent_constraint) {
    for (std::size_t c = 0; c < unstrikeable_count.size(); ++c)
      if (unstrikeable_count[c] == evaluated) report.unstrikeable_contacts.push_back(c);
  }
  return report;
}

}  // namespace impactgen
