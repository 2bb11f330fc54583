// @file model_adapter.hpp: what the typed suites add to a generated model, so that a test is
// written once and runs typed over all of them (and over every contact and impact set of each).
//
// TestModel<M> is the generated `struct Model` M (generated/<model>.hpp: sizes, Parameters,
// ImpactResult, contact and coordinate names, and every routine as a static member, which also
// takes the contact as a plain index and, for a model without moving constraints, the time t
// after q, ignored: docs/generated-api.md) with the tests' short names for its sizes, the model
// file (ModelInfo<M>, model_info.hpp, written at configure time) and names as std::string.
//
// Parameters are reached without knowing their names (parameters.hpp); which of them are masses
// or restitutions is found numerically, by perturbing each in turn.
//
// The model format is detected (kGeneralized: format v2 has mass_matrix(q, [t,] params, M) and
// kinetic_energy(q, [t,] v, params), v1 has masses(params, m) and kinetic_energy(v, params)), and
// mass_matrix_at and energy give both formats one interface: M(q) row-major (diag(m) for v1) and
// T = 1/2 v^T M(q) v.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "impactgen/impact_types.hpp"
#include "model_info.hpp"
#include "parameters.hpp"

namespace impactgen_test {

// true for a format v2 model: it has mass_matrix(q, t, params, M) (C++17: the embedded state
// generator includes this header too)
template <typename M, typename = void>
struct HasMassMatrix : std::false_type {};
template <typename M>
struct HasMassMatrix<M, std::void_t<decltype(M::mass_matrix(
                            std::declval<const double*>(), 0.0,
                            std::declval<const typename M::template Parameters<double>&>(),
                            std::declval<double*>()))>> : std::true_type {};

template <typename M>
struct TestModel : M {
  using Generated = M;
  static constexpr std::size_t kN = M::kNumCoordinates;
  static constexpr std::size_t kK = M::kNumConstraints;    // holonomic rows f_a(q, t) = 0
  static constexpr std::size_t kR = M::kNumBilateralRows;  // velocity-level rows C (kK first)
  static constexpr std::size_t kContacts = M::kNumContacts;
  static constexpr std::size_t kP = M::kNumParameters;
  static constexpr bool kQr = std::string_view(M::kStrategy) != "cofactor";  // orthogonal
  // format v2 (generalized coordinates, M(q)); v1 has masses(params, m) instead
  static constexpr bool kGeneralized = HasMassMatrix<M>::value;
  template <typename S>
  using Result = typename M::template ImpactResult<S>;

  // the model's name (its namespace), as the typed tests' names want it
  static std::string name() { return M::kName; }
  // the model file, for the reference (which reads the model itself)
  static const char* file() { return ModelInfo<M>::kFile; }
  static std::string contact_name(std::size_t c) { return M::kContactNames[c]; }
  static std::string coordinate_name(std::size_t i) { return M::kCoordinateNames[i]; }

  // writes M(q, t) row-major to out[kN * kN]: v2's mass_matrix, v1's diag(masses)
  template <typename S>
  static void mass_matrix_at(const S* q, S t, const typename M::template Parameters<S>& params,
                             S* out) {
    if constexpr (kGeneralized) {
      M::mass_matrix(q, t, params, out);
    } else {
      std::array<S, kN> m{};
      M::masses(params, m.data());
      for (std::size_t i = 0; i < kN * kN; ++i) out[i] = S(0);
      for (std::size_t i = 0; i < kN; ++i) out[i * kN + i] = m[i];
    }
  }

  // the generated kinetic energy T = 1/2 v^T M(q, t) v (v1: 1/2 sum m_i v_i^2, q and t unused)
  template <typename S>
  static S energy(const S* q, S t, const S* v, const typename M::template Parameters<S>& params) {
    if constexpr (kGeneralized) {
      return M::kinetic_energy(q, t, v, params);
    } else {
      return M::kinetic_energy(v, params);
    }
  }
};

// a configuration of no special symmetry (no angle a multiple of pi/4 or near one, no two
// coordinates equal), where a parameter that M(q) depends on changes it
template <std::size_t N>
std::array<double, N> generic_configuration() {
  std::array<double, N> q{};
  for (std::size_t i = 0; i < N; ++i) q[i] = 0.37 + 0.23 * static_cast<double>(i);
  return q;
}

// the array converted element-wise to To
template <typename To, typename From, std::size_t N>
std::array<To, N> convert(const std::array<From, N>& a) {
  std::array<To, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = static_cast<To>(a[i]);
  return out;
}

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

// the default parameters with parameter j changed (scaled by 1.25 and shifted by 0.5: never the
// default, whatever its value)
template <typename Model>
typename Model::template Parameters<double> perturbed_default(std::size_t j) {
  typename Model::template Parameters<double> p{};
  std::size_t i = 0;
  for_each_parameter<Model::kP>(p, [&](double& x) {
    if (i++ == j) x = 1.25 * x + 0.5;
  });
  return p;
}

// the model's geometry at (q, t) with parameters p: every constraint residual and Jacobian
// entry, the bilateral rows and offsets, and each contact's phi, gradient and offset
template <typename Model>
std::vector<double> geometry_at(const std::array<double, Model::kN>& q, double t,
                                const typename Model::template Parameters<double>& p) {
  constexpr std::size_t n = Model::kN, k = Model::kK, r = Model::kR;
  std::array<double, k + 1> f{};
  std::array<double, k * n + 1> G{};
  std::array<double, r * n + 1> C{};
  std::array<double, r + 1> c{};
  std::array<double, n> b{};
  Model::constraint_residuals(q.data(), t, p, f.data());
  Model::constraint_jacobian(q.data(), t, p, G.data());
  Model::bilateral_rows(q.data(), t, p, C.data());
  Model::bilateral_offsets(q.data(), t, p, c.data());
  std::vector<double> out(f.begin(), f.begin() + k);
  out.insert(out.end(), G.begin(), G.begin() + k * n);
  out.insert(out.end(), C.begin(), C.begin() + r * n);
  out.insert(out.end(), c.begin(), c.begin() + r);
  for (std::size_t j = 0; j < Model::kContacts; ++j) {
    Model::contact_jacobian(j, q.data(), t, p, b.data());
    out.insert(out.end(), b.begin(), b.end());
    out.push_back(Model::phi(j, q.data(), t, p));
    out.push_back(Model::contact_offset(j, q.data(), t, p));
  }
  return out;
}

// true for the parameters that the masses depend on (found by perturbing each in turn). v1: those
// that change masses(params). v2: those that change M(q) at generic_configuration() but none of
// the geometry there (geometry_at): an inertia or a mass, not a length, which also moves the
// points and so the contacts (scaling it like a mass would leave the states' geometry).
template <typename Model>
std::array<bool, Model::kP> mass_parameters() {
  std::array<bool, Model::kP> out{};
  if constexpr (Model::kGeneralized) {
    constexpr std::size_t n = Model::kN;
    const auto q = generic_configuration<n>();
    const typename Model::template Parameters<double> defaults{};
    std::array<double, n * n> base{}, perturbed{};
    Model::mass_matrix_at(q.data(), 0.0, defaults, base.data());
    const std::vector<double> geometry = geometry_at<Model>(q, 0.0, defaults);
    for (std::size_t j = 0; j < Model::kP; ++j) {
      const auto p = perturbed_default<Model>(j);
      Model::mass_matrix_at(q.data(), 0.0, p, perturbed.data());
      out[j] = perturbed != base && geometry_at<Model>(q, 0.0, p) == geometry;
    }
  } else {
    std::array<double, Model::kN> base{}, perturbed{};
    Model::masses(typename Model::template Parameters<double>{}, base.data());
    for (std::size_t j = 0; j < Model::kP; ++j) {
      Model::masses(perturbed_default<Model>(j), perturbed.data());
      out[j] = perturbed != base;
    }
  }
  return out;
}

// true for the parameters that some contact's restitution depends on: they must stay in [0, 1],
// so the random parameters of the states leave them at their defaults
template <typename Model>
std::array<bool, Model::kP> restitution_parameters() {
  const typename Model::template Parameters<double> defaults{};
  std::array<bool, Model::kP> out{};
  for (std::size_t j = 0; j < Model::kP; ++j) {
    const auto p = perturbed_default<Model>(j);
    for (std::size_t c = 0; c < Model::kContacts; ++c)
      out[j] = out[j] || Model::restitution(c, p) != Model::restitution(c, defaults);
  }
  return out;
}

// calls f(q, t, v0, params, j, bad) with input j of an impact routine (the positions, the time if
// the model uses it, the velocities, then the parameters) replaced by bad, for each of NaN, +inf
// and -inf and every j
template <typename Model, typename F>
void for_each_non_finite_input(const std::array<double, Model::kN>& q, double t,
                               const std::array<double, Model::kN>& v0,
                               const typename Model::template Parameters<double>& params, F&& f) {
  constexpr std::size_t n = Model::kN, times = Model::kUsesTime ? 1 : 0;
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    for (std::size_t j = 0; j < 2 * n + times + Model::kP; ++j) {
      auto q_bad = q;
      double t_bad = t;
      auto v0_bad = v0;
      auto params_bad = params;
      if (j < n) {
        q_bad[j] = bad;
      } else if (j < n + times) {
        t_bad = bad;
      } else if (j < 2 * n + times) {
        v0_bad[j - n - times] = bad;
      } else {
        std::size_t p = 0;
        for_each_parameter<Model::kP>(params_bad, [&](double& x) {
          if (p++ == j - 2 * n - times) x = bad;
        });
      }
      f(q_bad, t_bad, v0_bad, params_bad, j, bad);
    }
  }
}

}  // namespace impactgen_test
