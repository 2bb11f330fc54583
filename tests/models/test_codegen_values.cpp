// @file test_codegen_values.cpp: CSE and printing preserve values. Every generated routine that
// is not an impact map (the mass matrix M(q) (v1: the masses), kinetic energy, constraint residuals
// and Jacobian, bilateral rows and offsets, state residuals, phi, contact gradient and offset,
// restitution, normal velocity) of every model of models/ and tests/models/scenes/ (SetModels,
// model_lists.hpp) is compared, in double and in long double, with GiNaC's own evaluation of the
// model's unstructured expressions at random points (t included for a model with moving
// constraints; default and perturbed parameters), within the running error bound of each output
// (plain_routine_reference.hpp states the bounds).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "impactgen/analysis/front_end.hpp"
#include "model_adapter.hpp"
#include "model_lists.hpp"
#include "plain_routine_reference.hpp"
#include "seeds.hpp"
#include "type_lists.hpp"

namespace {

constexpr int kTrials = 50;  // random points per model

template <typename Generated>
class GeneratedValues : public ::testing::Test {};

TYPED_TEST_SUITE(GeneratedValues, impactgen_test::GtestTypes<impactgen_test::SetModels>::type,
                 impactgen_test::TypeName);

// Compares one generated model's plain routines with GiNaC at random points.
TYPED_TEST(GeneratedValues, PlainRoutinesMatchTheModelExpressions) {
  using Model = impactgen_test::TestModel<TypeParam>;
  impactgen::Diagnostics diags(Model::name());
  const auto model = impactgen::load_model(Model::file(), diags);
  ASSERT_TRUE(model) << diags.to_string();
  const impactgen_test::PlainTally tally = impactgen_test::compare_plain_routines<Model>(
      *model, impactgen_test::name_seed(Model::name()), kTrials);
  EXPECT_EQ(tally.failures, 0);
  // the models of models/ are defined wherever their routines are finite: nearly every output
  // of every point is compared
  EXPECT_GE(tally.compared, 9 * (tally.compared + tally.unbounded) / 10)
      << tally.unbounded << " of " << tally.compared + tally.unbounded << " not compared";
}

}  // namespace
