// @file test_symbolic_generalized.cpp: the symbolic stage on every format v2 model of models/
// (the list is the folder's): the identities (1.7)-(1.8) in the M metric and the agreement
// with the reference's KKT solution [M C^T; C 0], at random configurations, for every strategy.
// Positions are transcendental (cos, sin of the coordinates), so values are compared at
// kDigits digits within kTolerance relative to their scale.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <tuple>

#include "impactgen/codegen/strategy_choice.hpp"
#include "impactgen/reference/reference_impact.hpp"
#include "impactgen/support/digits_guard.hpp"
#include "impactgen/symbolic/symbolic_impact.hpp"
#include "model_files.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;

constexpr int kDigits = 60;
// 60-digit arithmetic through a few hundred operations at conditioning below 1e6: 1e-45 is
// below any error that matters and far above the rounding
const numeric kTolerance("1e-45");

// true when the file has a top-level `coordinates` key (format v2): a line starting with it
// before the first table header (read as text: listing the tests must stay fast)
bool is_generalized_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos) continue;
    if (line[start] == '[') return false;
    if (line.compare(start, 11, "coordinates") == 0) return true;
  }
  return false;
}

// the stems of models/*.toml in format v2
std::vector<std::string> generalized_models() {
  std::vector<std::string> out;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(IMPACTGEN_SOURCE_DIR) + "/models"))
    if (entry.path().extension() == ".toml" && is_generalized_file(entry.path()))
      out.push_back(entry.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

// the value of e at `at`, evaluated at the current digits
numeric value(const ex& e, const GiNaC::exmap& at) {
  return GiNaC::ex_to<numeric>(e.subs(at).evalf());
}

// |a| <= kTolerance (1 + |scale|)
bool small(const numeric& a, const numeric& scale) {
  return GiNaC::abs(a) <= kTolerance * (1 + GiNaC::abs(scale));
}

// every input and intermediate at a random configuration (coordinates in (-1.5, 1.5), rates in
// (-5, 5)), the defaults for the parameters
GiNaC::exmap random_point(const impactgen::Model& model, const impactgen::SymbolicModel& sym,
                          std::mt19937& rng, impactgen::ExactState& state) {
  std::uniform_int_distribution<int> numerator(-97, 97);
  GiNaC::exmap at;
  state = {};
  for (const auto& c : model.coordinates) {
    state.positions.push_back(numeric(numerator(rng), 64));
    state.velocities.push_back(numeric(numerator(rng), 19));
    at[c.position] = state.positions.back();
    at[c.velocity] = state.velocities.back();
  }
  for (const auto& p : model.parameters) {
    at[p.symbol] = p.default_value;
    state.parameters.push_back(p.default_value);
  }
  for (const auto& [symbol, definition] : sym.definitions.items)
    at[symbol] = definition.subs(at).evalf();
  return at;
}

class GeneralizedIdentities
    : public testing::TestWithParam<std::tuple<std::string, impactgen::StrategyChoice>> {};

// G R = 0, b.R = -R^T M R, b.v + b0 = -e (b.v0 + b0), and the reference's KKT solution
TEST_P(GeneralizedIdentities, HoldInTheMassMetricAndMatchTheReference) {
  const impactgen::DigitsGuard digits(kDigits);
  const impactgen::Model model = impactgen_test::load_example_model(std::get<0>(GetParam()));
  const impactgen::SymbolicModel sym =
      impactgen::choose_symbolic_model(model, std::get<1>(GetParam()));
  const std::size_t n = model.coordinates.size();
  std::mt19937 rng(12);
  int checked = 0, compared = 0;
  for (int trial = 0; trial < 4; ++trial) {
    impactgen::ExactState state;
    GiNaC::exmap at;
    try {
      at = random_point(model, sym, rng, state);
    } catch (const std::exception&) {
      continue;  // a singular configuration drawn by chance
    }
    for (std::size_t c = 0; c < sym.contacts.size(); ++c) {
      const auto& contact = sym.contacts[c];
      std::vector<numeric> R;
      for (const ex& r : contact.impact.R) R.push_back(value(r, at));
      for (const auto& row : sym.bilateral_rows) {
        numeric CR = 0, scale = 0;
        for (std::size_t i = 0; i < n; ++i) {
          CR += value(row[i], at) * R[i];
          scale += GiNaC::abs(value(row[i], at) * R[i]);
        }
        EXPECT_TRUE(small(CR, scale)) << contact.name << ": C R = " << CR;
      }
      numeric bR = 0, RMR = 0;
      for (std::size_t i = 0; i < n; ++i) {
        bR += value(contact.gradient[i], at) * R[i];
        for (std::size_t j = 0; j < n; ++j) RMR += R[i] * value(sym.mass_matrix[i][j], at) * R[j];
      }
      EXPECT_TRUE(small(bR + RMR, RMR)) << contact.name << ": b.R + R^T M R = " << bR + RMR;
      const numeric before = value(contact.impact.normal_velocity_before, at);
      const numeric after = value(contact.impact.normal_velocity_after, at);
      const numeric e = value(contact.restitution, at);
      if (before < 0) {
        EXPECT_TRUE(small(after + e * before, before)) << contact.name;
      }
      ++checked;

      const auto ref = impactgen::reference_impact(model, c, state, kDigits);
      if (ref.status != impactgen::ImpactStatus::ok) continue;
      for (std::size_t i = 0; i < n; ++i) {
        const numeric v = value(contact.impact.velocities_after[i], at);
        EXPECT_TRUE(small(v - ref.velocities_after[i], ref.velocities_after[i]))
            << contact.name << " coordinate " << model.coordinates[i].name << ": " << v
            << " vs the reference " << ref.velocities_after[i];
      }
      ++compared;
    }
  }
  EXPECT_GT(checked, 0);
  EXPECT_GT(compared, 0);
}

INSTANTIATE_TEST_SUITE_P(GeneralizedModels, GeneralizedIdentities,
                         testing::Combine(testing::ValuesIn(generalized_models()),
                                          testing::Values(impactgen::StrategyChoice::cofactor,
                                                          impactgen::StrategyChoice::qr,
                                                          impactgen::StrategyChoice::householder)),
                         [](const testing::TestParamInfo<GeneralizedIdentities::ParamType>& info) {
                           const impactgen::StrategyChoice s = std::get<1>(info.param);
                           return std::get<0>(info.param) +
                                  (s == impactgen::StrategyChoice::qr            ? "_qr"
                                   : s == impactgen::StrategyChoice::householder ? "_householder"
                                                                                 : "_cofactor");
                         });

}  // namespace
