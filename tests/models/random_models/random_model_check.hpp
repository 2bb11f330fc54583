// @file random_model_check.hpp: the test of one random (or regression) model of
// test_random_models: its generated header, written by the real `impactgen generate` at build time
// and compiled into this test, against the high-precision reference of its model file:
//   every plain routine (plain_routine_reference.hpp) at kPlainTrials random points (the
//     environment variable IMPACTGEN_RANDOM_MODEL_TRIALS sets more), double and long double;
//   the one-contact impact routine (impact_reference.hpp) at kImpactStates admissible states per
//     contact, double and long double.
// A model that fails is copied to <build>/tests/random_model_failures/ renamed regression_<...>,
// ready to be added to tests/models/random_models/regressions/ (replayed by every run).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "admissible_states.hpp"
#include "impact_reference.hpp"
#include "impactgen/analysis/front_end.hpp"
#include "model_adapter.hpp"
#include "plain_routine_reference.hpp"
#include "seeds.hpp"

namespace impactgen_test {

inline constexpr int kPlainTrials = 16;          // random points per model
inline constexpr std::size_t kImpactStates = 4;  // admissible states per contact

// the number of random points: IMPACTGEN_RANDOM_MODEL_TRIALS when set, else kPlainTrials
inline int plain_trials() {
  const char* text = std::getenv("IMPACTGEN_RANDOM_MODEL_TRIALS");
  return text != nullptr ? std::max(1, std::atoi(text)) : kPlainTrials;
}

// copies a failed model's file to failures_dir as regression_<its name>.toml, its top-level
// name changed to match (a regression then has a namespace of its own), and says where
inline void save_failed_model(const std::string& file, const std::string& name,
                              const std::string& failures_dir) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::string body = text.str();
  const std::string from = "name = \"" + name + "\"";
  const std::string regression = name.rfind("regression_", 0) == 0 ? name : "regression_" + name;
  if (const std::size_t at = body.find(from); at != std::string::npos)
    body.replace(at, from.size(), "name = \"" + regression + "\"");
  std::filesystem::create_directories(failures_dir);
  const std::string out_path = failures_dir + "/" + regression + ".toml";
  std::ofstream(out_path, std::ios::binary) << body;
  ADD_FAILURE() << "failed model saved as " << out_path
                << ": add it to tests/models/random_models/regressions/ so that every run replays "
                   "it";
}

// the whole check of one generated model against its file
template <typename Generated>
void check_random_model(const std::string& file, const std::string& failures_dir) {
  using Model = TestModel<Generated>;
  impactgen::Diagnostics diags(Model::name());
  const auto ir = impactgen::load_model(file, diags);
  ASSERT_TRUE(ir) << diags.to_string();
  const PlainTally plain =
      compare_plain_routines<Model>(*ir, name_seed(Model::name()), plain_trials());
  EXPECT_EQ(plain.failures, 0);
  // the random expressions have poles and domain edges, but at most points most outputs are
  // bounded
  EXPECT_GE(2 * plain.compared, plain.compared + plain.unbounded)
      << plain.unbounded << " of " << plain.compared + plain.unbounded << " not compared";
  ImpactReferenceWorst worst_double(Model::name() + " double");
  ImpactReferenceWorst worst_long_double(Model::name() + " long double");
  std::size_t states = 0;
  int refused = 0;
  for (std::size_t c = 0; c < Model::kContacts; ++c) {
    const StateSet<Model> set =
        admissible_states<Model>(c, kImpactStates, name_seed(Model::name()) + c);
    states += set.states.size();
    refused +=
        compare_impacts_with_reference<Model>(*ir, set.states, worst_double, worst_long_double);
  }
  const int compared = static_cast<int>(states) - refused;
  if (compared > 0) {
    worst_double.expect_ok(compared);
    worst_long_double.expect_ok(compared);
  }
  if (std::getenv("IMPACTGEN_TEST_VERBOSE") != nullptr)
    std::printf(
        "  %s: %d plain outputs compared (%d unbounded), %d impact states (%d refused by "
        "the reference)\n",
        Model::name().c_str(), plain.compared, plain.unbounded, static_cast<int>(states), refused);
  if (::testing::Test::HasFailure()) save_failed_model(file, Model::name(), failures_dir);
}

}  // namespace impactgen_test
