// @file test_codegen_values.cpp: CSE and printing preserve values. Every generated routine
// that is not the impact map (masses, energy, residuals, Jacobians, phi, normal velocity) is
// compared with GiNaC's own evaluation of the model's unstructured expressions, at 30 digits,
// at random points. The bound: each output is a short expression, so its double evaluation is
// accurate to a few ulps of the sum of the magnitudes of its terms (we use 64 u times the
// magnitude of the largest input-derived term, bounded below by 1).
#include <gtest/gtest.h>

#include <random>

#include "ball_floor.hpp"
#include "circle_point_plane.hpp"
#include "double_pendulum_wall.hpp"
#include "dumbbell_floor.hpp"
#include "model_checker.hpp"
#include "pendulum_slanted_wall.hpp"
#include "sphere_point_plane.hpp"
#include "state_file.hpp"
#include "triple_pendulum_wall.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;

// GiNaC's value of e at the point, as a double (30 digits, then rounded)
double reference_value(const ex& e, const GiNaC::exmap& at) {
  const long saved = GiNaC::Digits;
  GiNaC::Digits = 30;
  const ex value = e.subs(at).evalf();
  GiNaC::Digits = saved;
  return GiNaC::ex_to<numeric>(value).to_double();
}

// compares one generated model's plain routines with GiNaC at random points
template <typename Params, typename Routines>
void compare_plain_routines(const char* name, Routines routines) {
  impactgen::Diagnostics diags(name);
  const auto model = impactgen::load_model(
      std::string(IMPACTGEN_SOURCE_DIR) + "/models/" + name + ".toml", diags);
  ASSERT_TRUE(model) << diags.to_string();
  const std::size_t n = model->coordinates.size(), k = model->constraints.size();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> coordinate(-3, 3);
  const Params params;
  const double tolerance = 64 * std::numeric_limits<double>::epsilon();
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> q(n), v(n);
    GiNaC::exmap at;
    for (std::size_t i = 0; i < n; ++i) {
      q[i] = coordinate(rng);
      v[i] = coordinate(rng);
      at[model->coordinates[i].position] = impactgen::exact_value_of(q[i]);
      at[model->coordinates[i].velocity] = impactgen::exact_value_of(v[i]);
    }
    for (const auto& p : model->parameters) at[p.symbol] = p.default_value;
    double scale = 1;
    for (std::size_t i = 0; i < n; ++i) scale = std::max({scale, std::abs(q[i]), std::abs(v[i])});
    scale *= scale;  // outputs are at most quadratic in the inputs for these models

    std::vector<double> m(n), f(k + 1), G(k * n + 1), b(n);
    routines.masses(params, m.data());
    routines.constraint_residuals(q.data(), params, f.data());
    routines.constraint_jacobian(q.data(), params, G.data());
    ex energy = 0;
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(m[i], reference_value(model->mass_of(i), at), tolerance * m[i]);
      energy += model->mass_of(i) * GiNaC::pow(model->coordinates[i].velocity, 2) / 2;
    }
    EXPECT_NEAR(routines.kinetic_energy(v.data(), params), reference_value(energy, at),
                tolerance * scale * 10);
    for (std::size_t a = 0; a < k; ++a) {
      const ex& fa = model->constraints[a].expr;
      EXPECT_NEAR(f[a], reference_value(fa, at), tolerance * scale) << "f" << a;
      for (std::size_t i = 0; i < n; ++i)
        EXPECT_NEAR(G[a * n + i], reference_value(fa.diff(model->coordinates[i].position), at),
                    tolerance * scale)
            << "G" << a << i;
    }
    for (std::size_t c = 0; c < model->contacts.size(); ++c) {
      const ex& phi = model->contacts[c].expr;
      EXPECT_NEAR(routines.phi(c, q.data(), params), reference_value(phi, at), tolerance * scale);
      routines.contact_jacobian(c, q.data(), params, b.data());
      ex gamma = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const ex bi = phi.diff(model->coordinates[i].position);
        EXPECT_NEAR(b[i], reference_value(bi, at), tolerance * scale);
        gamma += bi * model->coordinates[i].velocity;
      }
      EXPECT_NEAR(routines.normal_velocity(c, q.data(), v.data(), params),
                  reference_value(gamma, at), tolerance * scale * 10);
    }
  }
}

// adapts a generated namespace to compare_plain_routines
#define PLAIN_ROUTINES_TEST(ns)                                                                \
  TEST(GeneratedValues, ns) {                                                                  \
    using P = ns::Parameters<double>;                                                          \
    struct Routines {                                                                          \
      void masses(const P& p, double* m) const { ns::masses(p, m); }                           \
      double kinetic_energy(const double* v, const P& p) const {                               \
        return ns::kinetic_energy(v, p);                                                       \
      }                                                                                        \
      void constraint_residuals(const double* q, const P& p, double* f) const {                \
        ns::constraint_residuals(q, p, f);                                                     \
      }                                                                                        \
      void constraint_jacobian(const double* q, const P& p, double* G) const {                 \
        ns::constraint_jacobian(q, p, G);                                                      \
      }                                                                                        \
      double phi(std::size_t c, const double* q, const P& p) const {                           \
        return ns::phi(static_cast<ns::Contact>(c), q, p);                                     \
      }                                                                                        \
      void contact_jacobian(std::size_t c, const double* q, const P& p, double* b) const {     \
        ns::contact_jacobian(static_cast<ns::Contact>(c), q, p, b);                            \
      }                                                                                        \
      double normal_velocity(std::size_t c, const double* q, const double* v,                  \
                             const P& p) const {                                               \
        return ns::normal_velocity(static_cast<ns::Contact>(c), q, v, p);                      \
      }                                                                                        \
    };                                                                                         \
    compare_plain_routines<P>(#ns, Routines{});                                                \
  }

PLAIN_ROUTINES_TEST(ball_floor)
PLAIN_ROUTINES_TEST(pendulum_slanted_wall)
PLAIN_ROUTINES_TEST(double_pendulum_wall)
PLAIN_ROUTINES_TEST(dumbbell_floor)
PLAIN_ROUTINES_TEST(sphere_point_plane)
PLAIN_ROUTINES_TEST(circle_point_plane)
PLAIN_ROUTINES_TEST(triple_pendulum_wall)

}  // namespace
