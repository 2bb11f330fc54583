// @file test_symbolic.cpp: the symbolic stage. Identities (1.7) hold exactly, the formulas
// equal the KKT solution exactly, and generation is deterministic within one process.
#include <gtest/gtest.h>

#include <random>
#include <tuple>

#include "impactgen/analysis/front_end.hpp"
#include "impactgen/codegen/header_emitter.hpp"
#include "impactgen/codegen/strategy_choice.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/reference/reference_impact.hpp"
#include "impactgen/symbolic/symbolic_impact.hpp"
#include "model_files.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;

const char* const kModels[] = {
    "ball_floor",         "pendulum_slanted_wall", "double_pendulum_wall", "dumbbell_floor",
    "sphere_point_plane", "circle_point_plane",    "triple_pendulum_wall"};

// loads models/<name>.toml or fails the test
impactgen::Model load(const std::string& name) { return impactgen_test::load_example_model(name); }

// The householder form takes square roots: its values at a rational point are radicals, which
// GiNaC does not prove equal, so they are evaluated with kDigits digits and compared within
// kTolerance (the other strategies stay exact).
constexpr int kDigits = 60;
const numeric kTolerance("1e-45");

// values of every input and every intermediate symbol at a random rational point: exact, or
// with kDigits digits where `approximate`
GiNaC::exmap random_exact_point(const impactgen::Model& model, const impactgen::SymbolicModel& sym,
                                std::mt19937& rng, bool approximate = false) {
  std::uniform_int_distribution<int> numerator(-97, 97);
  GiNaC::exmap at;
  for (const auto& c : model.coordinates) {
    at[c.position] = numeric(numerator(rng), 31);
    at[c.velocity] = numeric(numerator(rng), 17);
  }
  for (const auto& p : model.parameters) at[p.symbol] = p.default_value;
  for (const auto& [symbol, definition] : sym.definitions.items)  // in dependency order
    at[symbol] = approximate ? definition.subs(at).evalf() : definition.subs(at);
  return at;
}

// e == 0: exactly, or within kTolerance relative to `scale` where approximate
bool vanishes(const ex& e, bool approximate, const ex& scale = 1) {
  if (!approximate) return e.is_zero();
  const ex value = e.evalf(), size = scale.evalf();
  if (!GiNaC::is_a<numeric>(value) || !GiNaC::is_a<numeric>(size)) return false;
  return GiNaC::abs(GiNaC::ex_to<numeric>(value)) <=
         kTolerance * (1 + GiNaC::abs(GiNaC::ex_to<numeric>(size)));
}

// every strategy must produce the same impact map: the tests run over (model, strategy)
class SymbolicIdentities
    : public testing::TestWithParam<std::tuple<const char*, impactgen::StrategyChoice>> {
 protected:
  impactgen::Model load_model() const { return load(std::get<0>(GetParam())); }
  impactgen::SymbolicModel build(const impactgen::Model& model) const {
    return impactgen::choose_symbolic_model(model, std::get<1>(GetParam()));
  }
  // true for a strategy with square roots (compared with kDigits digits)
  bool approximate() const {
    return std::get<1>(GetParam()) == impactgen::StrategyChoice::householder;
  }
  void SetUp() override {
    saved_digits_ = GiNaC::Digits;
    GiNaC::Digits = kDigits;
  }
  void TearDown() override { GiNaC::Digits = saved_digits_; }

 private:
  long saved_digits_ = 0;
};

// (1.7): sum_i G_ai R_i = 0 and b.R = -sum m_i R_i^2, exactly, at random rational points
TEST_P(SymbolicIdentities, HoldExactlyAtRandomRationalPoints) {
  const impactgen::Model model = load_model();
  const impactgen::SymbolicModel sym = build(model);
  std::mt19937 rng(7);
  int checked = 0;
  for (int trial = 0; trial < 10; ++trial) {
    GiNaC::exmap at;
    try {
      at = random_exact_point(model, sym, rng, approximate());
    } catch (const GiNaC::pole_error&) {
      continue;  // a singular configuration (A = 0) drawn by chance
    }
    for (const auto& contact : sym.contacts) {
      const auto& R = contact.impact.R;
      for (const auto& row : sym.constraint_jacobian) {
        ex GR = 0;
        for (std::size_t i = 0; i < R.size(); ++i) GR += row[i].subs(at) * R[i].subs(at);
        EXPECT_TRUE(vanishes(GR, approximate())) << contact.name << ": G R = " << GR;
      }
      ex bR = 0, mR2 = 0;
      for (std::size_t i = 0; i < R.size(); ++i) {
        bR += contact.gradient[i].subs(at) * R[i].subs(at);
        mR2 += sym.masses[i].subs(at) * GiNaC::pow(R[i].subs(at), 2);
      }
      EXPECT_TRUE(vanishes(bR + mR2, approximate(), mR2))
          << contact.name << ": b.R + sum m R^2 = " << bR + mR2;
      // (1.8): b.v = -b.v0 exactly
      const ex gamma_sum =
          (contact.impact.normal_velocity_after + contact.impact.normal_velocity_before).subs(at);
      EXPECT_TRUE(
          vanishes(gamma_sum, approximate(), contact.impact.normal_velocity_before.subs(at)))
          << contact.name;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

// the formulas (cofactor or qr) equal the independent KKT solution of the reference, exactly
TEST_P(SymbolicIdentities, FormulaEqualsExactKktSolution) {
  const impactgen::Model model = load_model();
  const impactgen::SymbolicModel sym = build(model);
  std::mt19937 rng(11);
  int compared = 0;
  for (int trial = 0; trial < 6; ++trial) {
    GiNaC::exmap at;
    try {
      at = random_exact_point(model, sym, rng, approximate());
    } catch (const GiNaC::pole_error&) {
      continue;
    }
    impactgen::ExactState state;
    for (const auto& c : model.coordinates) {
      state.positions.push_back(GiNaC::ex_to<numeric>(at[c.position]));
      state.velocities.push_back(GiNaC::ex_to<numeric>(at[c.velocity]));
    }
    for (const auto& p : model.parameters) state.parameters.push_back(p.default_value);
    for (std::size_t c = 0; c < sym.contacts.size(); ++c) {
      const auto ref = impactgen::reference_impact(model, c, state);
      if (ref.status != impactgen::ImpactStatus::ok) continue;
      ASSERT_TRUE(ref.exact);
      const auto& imp = sym.contacts[c].impact;
      for (std::size_t i = 0; i < model.coordinates.size(); ++i)
        EXPECT_TRUE(vanishes(imp.velocities_after[i].subs(at) - ref.velocities_after[i],
                             approximate(), ref.velocities_after[i]));
      for (std::size_t a = 0; a < model.constraints.size(); ++a)
        EXPECT_TRUE(vanishes(imp.multipliers[a].subs(at) - ref.multipliers[a], approximate(),
                             ref.multipliers[a]));
      EXPECT_TRUE(vanishes(imp.mu.subs(at) - ref.mu, approximate(), ref.mu));
      ++compared;
    }
  }
  EXPECT_GT(compared, 0);
}

// building the same model twice in one process (new symbols, new GiNaC hashes) prints the same
TEST_P(SymbolicIdentities, HeaderIsDeterministicWithinAProcess) {
  const impactgen::Model first = load_model();
  const std::string a = impactgen::emit_header(first, build(first));
  const impactgen::Model second = load_model();
  const std::string b = impactgen::emit_header(second, build(second));
  EXPECT_EQ(a, b);
}

INSTANTIATE_TEST_SUITE_P(ExampleModels, SymbolicIdentities,
                         testing::Combine(testing::ValuesIn(kModels),
                                          testing::Values(impactgen::StrategyChoice::cofactor,
                                                          impactgen::StrategyChoice::qr,
                                                          impactgen::StrategyChoice::householder)),
                         [](const testing::TestParamInfo<SymbolicIdentities::ParamType>& info) {
                           const impactgen::StrategyChoice s = std::get<1>(info.param);
                           return std::string(std::get<0>(info.param)) +
                                  (s == impactgen::StrategyChoice::qr            ? "_qr"
                                   : s == impactgen::StrategyChoice::householder ? "_householder"
                                                                                 : "_cofactor");
                         });

// the fully expanded identity G R = 0 holds as a rational function (small models)
TEST(SymbolicIdentities, GRVanishesSymbolicallyForPendulum) {
  const impactgen::Model model = load("pendulum_slanted_wall");
  const impactgen::SymbolicModel sym =
      impactgen::choose_symbolic_model(model, impactgen::StrategyChoice::automatic);
  const auto& R = sym.contacts[0].impact.R;
  ex GR = 0;
  for (std::size_t i = 0; i < R.size(); ++i)
    GR += sym.definitions.expand_definitions(sym.constraint_jacobian[0][i]) *
          sym.definitions.expand_definitions(R[i]);
  EXPECT_TRUE(GR.normal().is_zero());
}

}  // namespace
