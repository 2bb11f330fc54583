// @file model_adapter.hpp: one uniform face over every generated example model, so that a test
// can be written once and run typed over all of them (and over every contact of each).
//
// A generated header declares, in namespace <model>, the sizes kNumCoordinates, kNumConstraints,
// kNumContacts, kNumParameters, the aggregate Parameters<Scalar>, ImpactResult<Scalar> and free
// function templates (masses, kinetic_energy, constraint_residuals, constraint_jacobian, and per
// contact phi / contact_jacobian / normal_velocity / impact dispatched by the `Contact` enum).
// IMPACTGEN_TEST_MODEL_ADAPTER(model, length) wraps them in a struct `model_model` with static
// members of the same names taking the contact as a plain index. `length` is a characteristic
// length of the model (where random starting positions are drawn).
//
// Parameters are reached without knowing their names: Parameters<Scalar> is an aggregate of
// kNumParameters scalars in model-file order, visited with structured bindings
// (for_each_parameter). Which parameters are masses is found numerically from masses().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "ball_floor.hpp"
#include "circle_point_plane.hpp"
#include "double_pendulum_wall.hpp"
#include "dumbbell_floor.hpp"
#include "impactgen/impact_types.hpp"
#include "pendulum_slanted_wall.hpp"
#include "sphere_point_plane.hpp"
#include "triple_pendulum_wall.hpp"

namespace impactgen_test {

// calls f(value) for every member of the aggregate `params` (kNumParameters of them, <= 10),
// in declaration order
template <std::size_t P, typename Params, typename F>
void for_each_parameter(Params& params, F&& f) {
  static_assert(P >= 1 && P <= 10, "for_each_parameter: extend the structured bindings");
  if constexpr (P == 1) {
    auto& [p0] = params;
    f(p0);
  } else if constexpr (P == 2) {
    auto& [p0, p1] = params;
    f(p0), f(p1);
  } else if constexpr (P == 3) {
    auto& [p0, p1, p2] = params;
    f(p0), f(p1), f(p2);
  } else if constexpr (P == 4) {
    auto& [p0, p1, p2, p3] = params;
    f(p0), f(p1), f(p2), f(p3);
  } else if constexpr (P == 5) {
    auto& [p0, p1, p2, p3, p4] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4);
  } else if constexpr (P == 6) {
    auto& [p0, p1, p2, p3, p4, p5] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4), f(p5);
  } else if constexpr (P == 7) {
    auto& [p0, p1, p2, p3, p4, p5, p6] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4), f(p5), f(p6);
  } else if constexpr (P == 8) {
    auto& [p0, p1, p2, p3, p4, p5, p6, p7] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4), f(p5), f(p6), f(p7);
  } else if constexpr (P == 9) {
    auto& [p0, p1, p2, p3, p4, p5, p6, p7, p8] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4), f(p5), f(p6), f(p7), f(p8);
  } else {
    auto& [p0, p1, p2, p3, p4, p5, p6, p7, p8, p9] = params;
    f(p0), f(p1), f(p2), f(p3), f(p4), f(p5), f(p6), f(p7), f(p8), f(p9);
  }
}

}  // namespace impactgen_test

// Defines impactgen_test::NS##_model, the adapter of generated namespace NS.
#define IMPACTGEN_TEST_MODEL_ADAPTER(NS, LENGTH)                                              \
  namespace impactgen_test {                                                                  \
  struct NS##_model {                                                                         \
    static constexpr const char* kName = #NS;                                                 \
    static constexpr std::size_t kN = ::NS::kNumCoordinates;                                  \
    static constexpr std::size_t kK = ::NS::kNumConstraints;                                  \
    static constexpr std::size_t kContacts = ::NS::kNumContacts;                              \
    static constexpr std::size_t kP = ::NS::kNumParameters;                                   \
    static constexpr double kLength = LENGTH;                                                 \
    static constexpr bool kQr = std::string_view(::NS::kStrategy) == "qr";                     \
    template <typename S>                                                                     \
    using Parameters = ::NS::Parameters<S>;                                                   \
    template <typename S>                                                                     \
    using Result = ::NS::ImpactResult<S>;                                                     \
    static std::string contact_name(std::size_t c) { return ::NS::kContactNames[c]; }         \
    static std::string coordinate_name(std::size_t i) { return ::NS::kCoordinateNames[i]; }   \
    template <typename S>                                                                     \
    static void masses(const Parameters<S>& p, S* m) {                                        \
      ::NS::masses(p, m);                                                                     \
    }                                                                                         \
    template <typename S>                                                                     \
    static S kinetic_energy(const S* v, const Parameters<S>& p) {                             \
      return ::NS::kinetic_energy(v, p);                                                      \
    }                                                                                         \
    template <typename S>                                                                     \
    static void constraint_residuals(const S* q, const Parameters<S>& p, S* f) {              \
      ::NS::constraint_residuals(q, p, f);                                                    \
    }                                                                                         \
    template <typename S>                                                                     \
    static void constraint_jacobian(const S* q, const Parameters<S>& p, S* G) {               \
      ::NS::constraint_jacobian(q, p, G);                                                     \
    }                                                                                         \
    template <typename S>                                                                     \
    static S phi(std::size_t c, const S* q, const Parameters<S>& p) {                         \
      return ::NS::phi(static_cast<::NS::Contact>(c), q, p);                                  \
    }                                                                                         \
    template <typename S>                                                                     \
    static void contact_jacobian(std::size_t c, const S* q, const Parameters<S>& p, S* b) {   \
      ::NS::contact_jacobian(static_cast<::NS::Contact>(c), q, p, b);                         \
    }                                                                                         \
    template <typename S>                                                                     \
    static S normal_velocity(std::size_t c, const S* q, const S* v, const Parameters<S>& p) { \
      return ::NS::normal_velocity(static_cast<::NS::Contact>(c), q, v, p);                   \
    }                                                                                         \
    template <typename S>                                                                     \
    static impactgen::ImpactStatus impact(std::size_t c, const S* q, const S* v0,             \
                                          const Parameters<S>& p, Result<S>* out) {           \
      return ::NS::impact(static_cast<::NS::Contact>(c), q, v0, p, out);                      \
    }                                                                                         \
  };                                                                                          \
  }

// characteristic lengths: the largest distance of a point from the origin in the default model
IMPACTGEN_TEST_MODEL_ADAPTER(ball_floor, 1.0)
IMPACTGEN_TEST_MODEL_ADAPTER(pendulum_slanted_wall, 1.0)
IMPACTGEN_TEST_MODEL_ADAPTER(double_pendulum_wall, 3.0)
IMPACTGEN_TEST_MODEL_ADAPTER(dumbbell_floor, 1.0)
IMPACTGEN_TEST_MODEL_ADAPTER(sphere_point_plane, 5.0)
IMPACTGEN_TEST_MODEL_ADAPTER(circle_point_plane, 2.0)
IMPACTGEN_TEST_MODEL_ADAPTER(triple_pendulum_wall, 2.4)

namespace impactgen_test {

// parameter values of p as an array, in declaration (= model file) order
template <typename Model, typename S>
std::array<S, Model::kP> parameter_values(const typename Model::template Parameters<S>& p) {
  std::array<S, Model::kP> out{};
  std::size_t i = 0;
  auto copy = p;
  for_each_parameter<Model::kP>(copy, [&](S& x) { out[i++] = x; });
  return out;
}

// Parameters<To> holding the values of `from` converted to To
template <typename Model, typename To, typename From>
typename Model::template Parameters<To> convert_parameters(
    const typename Model::template Parameters<From>& from) {
  const auto values = parameter_values<Model, From>(from);
  typename Model::template Parameters<To> to{};
  std::size_t i = 0;
  for_each_parameter<Model::kP>(to, [&](To& x) { x = static_cast<To>(values[i++]); });
  return to;
}

// true for the parameters that the masses depend on (found by perturbing each in turn)
template <typename Model>
std::array<bool, Model::kP> mass_parameters() {
  using P = typename Model::template Parameters<double>;
  std::array<double, Model::kN> base{}, perturbed{};
  Model::masses(P{}, base.data());
  std::array<bool, Model::kP> out{};
  for (std::size_t j = 0; j < Model::kP; ++j) {
    P p{};
    std::size_t i = 0;
    for_each_parameter<Model::kP>(p, [&](double& x) {
      if (i++ == j) x = 1.25 * x + 0.5;
    });
    Model::masses(p, perturbed.data());
    out[j] = perturbed != base;
  }
  return out;
}

// calls f(q, v0, params, j, bad) with input j of an impact routine (the positions, then the
// velocities, then the parameters) replaced by bad, for each of NaN, +inf and -inf and every j
template <typename Model, typename F>
void for_each_non_finite_input(const std::array<double, Model::kN>& q,
                               const std::array<double, Model::kN>& v0,
                               const typename Model::template Parameters<double>& params, F&& f) {
  constexpr std::size_t n = Model::kN;
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    for (std::size_t j = 0; j < 2 * n + Model::kP; ++j) {
      auto q_bad = q;
      auto v0_bad = v0;
      auto params_bad = params;
      if (j < n) {
        q_bad[j] = bad;
      } else if (j < 2 * n) {
        v0_bad[j - n] = bad;
      } else {
        std::size_t p = 0;
        for_each_parameter<Model::kP>(params_bad, [&](double& x) {
          if (p++ == j - 2 * n) x = bad;
        });
      }
      f(q_bad, v0_bad, params_bad, j, bad);
    }
  }
}

}  // namespace impactgen_test
