// @file test_codegen_values.cpp: CSE and printing preserve values. Every generated routine that
// is not an impact map (the mass matrix M(q) (v1: the masses), kinetic energy, constraint residuals
// and Jacobian, bilateral rows and offsets, state residuals, phi, contact gradient and offset,
// restitution, normal velocity) of every model of models/ (ExampleModels, model_lists.hpp) is
// compared with GiNaC's own evaluation of the model's unstructured expressions at random points (t
// included for a model with moving constraints). The bound is derived per output: the routine
// instantiated with Bounded (running_error.hpp) returns the double result (checked bit for bit
// against the double instantiation) and a bound on its rounding error at those inputs; GiNaC
// evaluates the model's expression at the same double inputs (exactly for rational expressions, to
// 30 digits otherwise: 1e-25 relative covers that) and the reference is rounded to double (u
// |ref|).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "impactgen/analysis/front_end.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/reference/state_file.hpp"
#include "model_adapter.hpp"
#include "model_lists.hpp"
#include "running_error.hpp"
#include "type_lists.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using impactgen_test::Bounded;

// GiNaC's value of e at the point, as a double (30 digits, then rounded)
double reference_value(const ex& e, const GiNaC::exmap& at) {
  const long saved = GiNaC::Digits;
  GiNaC::Digits = 30;
  const ex value = e.subs(at).evalf();
  GiNaC::Digits = saved;
  return GiNaC::ex_to<numeric>(value).to_double();
}

template <typename Generated>
class GeneratedValues : public ::testing::Test {};

TYPED_TEST_SUITE(GeneratedValues, impactgen_test::ExampleModels, impactgen_test::TypeName);

// Compares one generated model's plain routines with GiNaC at random points.
TYPED_TEST(GeneratedValues, PlainRoutinesMatchTheModelExpressions) {
  using Model = impactgen_test::TestModel<TypeParam>;
  constexpr std::size_t n = Model::kN, k = Model::kK, r = Model::kR, contacts = Model::kContacts;
  constexpr std::size_t rows = TypeParam::kNumStateResiduals;
  impactgen::Diagnostics diags(Model::name());
  const auto model = impactgen::load_model(Model::file(), diags);
  ASSERT_TRUE(model) << diags.to_string();
  ASSERT_EQ(model->coordinates.size(), n);
  ASSERT_EQ(model->constraints.size(), k);
  ASSERT_EQ(model->velocity_constraints.size(), r - k);
  ASSERT_EQ(model->contacts.size(), contacts);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> coordinate(-3, 3);
  const typename Model::template Parameters<double> params{};
  const auto bounded_params = impactgen_test::convert_parameters<Model, Bounded, double>(params);
  const auto values = impactgen_test::parameter_values<Model, double>(params);
  const double u = std::numeric_limits<double>::epsilon() / 2;
  for (int trial = 0; trial < 50; ++trial) {
    std::array<double, n> q{}, v{};
    GiNaC::exmap at, at_rest;  // the point; the point with every velocity 0
    for (std::size_t i = 0; i < n; ++i) {
      q[i] = coordinate(rng);
      v[i] = coordinate(rng);
      at[model->coordinates[i].position] = impactgen::exact_value_of(q[i]);
      at[model->coordinates[i].velocity] = impactgen::exact_value_of(v[i]);
      at_rest[model->coordinates[i].position] = impactgen::exact_value_of(q[i]);
      at_rest[model->coordinates[i].velocity] = 0;
    }
    // the parameters as the routines see them: the defaults rounded to double
    for (std::size_t j = 0; j < Model::kP; ++j) {
      at[model->parameters[j].symbol] = impactgen::exact_value_of(values[j]);
      at_rest[model->parameters[j].symbol] = impactgen::exact_value_of(values[j]);
    }
    const double t = Model::kUsesTime ? coordinate(rng) : 0.0;
    at[model->time] = impactgen::exact_value_of(t);
    at_rest[model->time] = impactgen::exact_value_of(t);
    const auto qb = impactgen_test::convert<Bounded>(q), vb = impactgen_test::convert<Bounded>(v);
    const Bounded tb(t);
    // the Bounded output x equals the double output d bit for bit, and the reference of e within
    // x's error bound
    auto check = [&](const char* what, std::size_t index, const Bounded& x, double d, const ex& e,
                     const GiNaC::exmap& point) {
      const double ref = reference_value(e, point);
      EXPECT_EQ(x.value(), d) << what << index << ": Bounded does not reproduce double";
      EXPECT_LE(std::abs(d - ref), x.error() + u * std::abs(ref) + 1e-25 * std::abs(ref))
          << what << index << " = " << d << ", reference " << ref << ", trial " << trial;
    };

    // M(q) (v1: diag(masses), the IR's M too) and T = 1/2 v^T M v
    std::array<double, n> b{};
    std::array<Bounded, n> bb{};
    std::array<double, n * n> m{};
    std::array<Bounded, n * n> mb{};
    Model::mass_matrix_at(q.data(), t, params, m.data());
    Model::mass_matrix_at(qb.data(), tb, bounded_params, mb.data());
    ASSERT_EQ(model->mass_matrix.size(), n);
    ex energy = 0;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        check("M", i * n + j, mb[i * n + j], m[i * n + j], model->mass_matrix[i][j], at);
        energy += model->mass_matrix[i][j] * model->coordinates[i].velocity *
                  model->coordinates[j].velocity / 2;
      }
    }
    check("T", 0, Model::energy(qb.data(), tb, vb.data(), bounded_params),
          Model::energy(q.data(), t, v.data(), params), energy, at);

    // constraints, their Jacobian, the bilateral rows and offsets, the state residuals
    std::array<double, k + 1> f{};
    std::array<double, k * n + 1> G{};
    std::array<double, r * n + 1> C{};
    std::array<double, r + 1> c{};
    std::array<double, rows> res{};
    std::array<Bounded, k + 1> fb{};
    std::array<Bounded, k * n + 1> Gb{};
    std::array<Bounded, r * n + 1> Cb{};
    std::array<Bounded, r + 1> cb{};
    std::array<Bounded, rows> resb{};
    Model::constraint_residuals(q.data(), t, params, f.data());
    Model::constraint_jacobian(q.data(), t, params, G.data());
    Model::bilateral_rows(q.data(), t, params, C.data());
    Model::bilateral_offsets(q.data(), t, params, c.data());
    Model::state_residuals(q.data(), t, v.data(), params, res.data());
    Model::constraint_residuals(qb.data(), tb, bounded_params, fb.data());
    Model::constraint_jacobian(qb.data(), tb, bounded_params, Gb.data());
    Model::bilateral_rows(qb.data(), tb, bounded_params, Cb.data());
    Model::bilateral_offsets(qb.data(), tb, bounded_params, cb.data());
    Model::state_residuals(qb.data(), tb, vb.data(), bounded_params, resb.data());
    for (std::size_t a = 0; a < r; ++a) {
      // holonomic rows: f, its gradient and df/dt; velocity rows: the coefficients of dot(q)
      // and the velocity-free part; either way the state residual is C_a v + c_a
      ex row_at_v;
      if (a < k) {
        const ex& fa = model->constraints[a].expr;
        check("f", a, fb[a], f[a], fa, at);
        check("c", a, cb[a], c[a], fa.diff(model->time), at);
        row_at_v = fa.diff(model->time);
        for (std::size_t i = 0; i < n; ++i) {
          const ex gai = fa.diff(model->coordinates[i].position);
          check("G", a * n + i, Gb[a * n + i], G[a * n + i], gai, at);
          check("C", a * n + i, Cb[a * n + i], C[a * n + i], gai, at);
          row_at_v += gai * model->coordinates[i].velocity;
        }
        check("r", a, resb[a], res[a], fa, at);
      } else {
        const ex& va = model->velocity_constraints[a - k].expr;
        check("c", a, cb[a], c[a], va, at_rest);
        for (std::size_t i = 0; i < n; ++i)
          check("C", a * n + i, Cb[a * n + i], C[a * n + i],
                va.diff(model->coordinates[i].velocity), at);
        row_at_v = va;
      }
      check("r", k + a, resb[k + a], res[k + a], row_at_v, at);
    }

    // contacts
    for (std::size_t j = 0; j < contacts; ++j) {
      const ex& phi = model->contacts[j].expr;
      check("phi", j, Model::phi(j, qb.data(), tb, bounded_params),
            Model::phi(j, q.data(), t, params), phi, at);
      check("r", k + r + j, resb[k + r + j], res[k + r + j], phi, at);
      check("b0", j, Model::contact_offset(j, qb.data(), tb, bounded_params),
            Model::contact_offset(j, q.data(), t, params), phi.diff(model->time), at);
      check("e", j, Model::restitution(j, bounded_params), Model::restitution(j, params),
            model->contacts[j].restitution, at);
      Model::contact_jacobian(j, q.data(), t, params, b.data());
      Model::contact_jacobian(j, qb.data(), tb, bounded_params, bb.data());
      ex gamma = phi.diff(model->time);
      for (std::size_t i = 0; i < n; ++i) {
        const ex bi = phi.diff(model->coordinates[i].position);
        check("b", i, bb[i], b[i], bi, at);
        gamma += bi * model->coordinates[i].velocity;
      }
      check("gamma", j, Model::normal_velocity(j, qb.data(), tb, vb.data(), bounded_params),
            Model::normal_velocity(j, q.data(), t, v.data(), params), gamma, at);
    }
  }
}

}  // namespace
