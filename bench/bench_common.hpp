// @file bench_common.hpp: the machinery of impactgen_bench, Google Benchmark timings of every way
// impactgen computes an impact (one translation unit per model, bench_model.cpp.in; main and the
// generation timings in bench_main.cpp). This file: the uniform calls, the admissible states,
// the benchmark bodies and the one-contact registrations; the sympy peer is bench_peer.hpp, the
// impact sets bench_impact_sets.hpp, and register_model (all of one model) bench_register.hpp.
//
// For every example model (models/*.toml and models/hard/*.toml; CMake writes one
// bench_model_<stem>.cpp each) and, in impactgen_bench_scaling, every size of the scaling
// families (bench/scaling.cmake; double only, Scope::scaling):
//   impact/<model>/<first contact>/<method>/<scalar>   one-contact impact, time per impact
//     generated_<strategy>               the generated routine of each strategy of
//                                         bench_strategies (bench/CMakeLists.txt)
//     generic_qr_dynamic, generic_qr_fixed   impactgen::generic_impact on Eigen objects of
//                                         dynamic / fixed sizes
//     dense_kkt_lu                        impactgen::kkt_impact (equilibrated FullPivLU)
//     dense_kkt_partial_lu                the plain (n + k + 1) KKT matrix, PartialPivLU
//     model_data                          only the evaluation of C, b, masses (v2: M(q)) into Eigen
//     objects
//                                         (part of every generic_* and dense_* time)
//     sympy                               the peer: the paper's closed form from sympy (cse,
//                                         ccode; bench/sympy_closed_form.py), velocities only,
//                                         checked once against the default routine first
//   set/<model>/<set>/<method>/<scalar>   impact sets ([impacts]), the two-phase law
//     generated_<strategy>               the generated set routine (enumeration)
//     generic_lemke                       impactgen::multi_contact_impact (Lemke)
//     law_enumeration, law_lemke          the law alone on the same data (D, q1, R, u_free):
//                                         impactgen::two_phase_law vs two solve_lcp calls
//   generate/<model>/<strategy>           load_model + build_symbolic_model + emit_header, with
//                                         the op counts of the header as counters
// The generic and dense paths are timed from the same inputs as the generated routine (q, t,
// v0, parameters): they include the evaluation of C, b, the masses and dphi/dt by the generated
// routines, which model_data times alone. Each benchmark cycles through kStates admissible
// states (positions on the constraint manifold with the contact(s) closed, velocities
// admissible, C v + c = 0, and approaching), the same for every method.
#pragma once

#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "impactgen/generic_impact.hpp"
#include "impactgen/lcp_solver.hpp"
#include "impactgen/mass_matrix_impact.hpp"
#include "impactgen/multi_contact.hpp"
#include "impactgen/small_lcp.hpp"
#include "mass_metric.hpp"  // tests/support: the kinetic metric of both model formats

namespace impactgen_bench {

constexpr std::size_t kStates = 16;  // admissible states per benchmark, cycled through
constexpr double kTime = 0.25;       // t of every state (models with moving constraints)

using Eigen::Dynamic;

// ---------------------------------------------------------------------------------------------
// Uniform calls: routines take t after q only when the model uses time.

// f(q, t, rest...) or f(q, rest...)
template <class M, class F, class S, class... A>
decltype(auto) at(F&& f, const S* q, S t, A&&... rest) {
  if constexpr (M::kUsesTime) {
    return f(q, t, std::forward<A>(rest)...);
  } else {
    (void)t;
    return f(q, std::forward<A>(rest)...);
  }
}

// true for a format v2 model (generalized coordinates): mass_matrix(q, [t,] params, M) and no
// masses(params, m)
template <class M>
constexpr bool kGeneralized = requires(const double* q, double* out,
                                       const typename M::template Parameters<double>& p) {
  M::mass_matrix(q, 0.0, p, out);
};

template <std::size_t N>
struct State {
  std::array<double, N> q{}, v0{};
  double t = kTime;
};

// a state converted to scalar S
template <class S, std::size_t N>
struct StateAs {
  std::array<S, N> q{}, v0{};
  S t{};
};

template <class S, std::size_t N>
std::vector<StateAs<S, N>> convert(const std::vector<State<N>>& states) {
  std::vector<StateAs<S, N>> out(states.size());
  for (std::size_t s = 0; s < states.size(); ++s) {
    for (std::size_t i = 0; i < N; ++i) {
      out[s].q[i] = static_cast<S>(states[s].q[i]);
      out[s].v0[i] = static_cast<S>(states[s].v0[i]);
    }
    out[s].t = static_cast<S>(states[s].t);
  }
  return out;
}

// The numeric data of the generic paths: G = C (all bilateral rows), b, masses (v1) or the mass
// matrix M(q) (v2: generalized), v0 and gamma_offset = dphi/dt; Eigen objects of fixed (NE, KE)
// or dynamic sizes.
template <class S, int NE, int KE>
struct Data {
  Eigen::Matrix<S, KE, NE> G;
  Eigen::Matrix<S, NE, 1> b, masses, v0;
  Eigen::Matrix<S, NE, NE> M;
  S offset{};
  bool generalized = false;  // M holds M(q) (format v2); else masses holds the masses
};

template <class M, int NE, int KE, class S>
Data<S, NE, KE> model_data(std::size_t contact, const StateAs<S, M::kNumCoordinates>& s,
                           const typename M::template Parameters<S>& p) {
  constexpr std::size_t n = M::kNumCoordinates, k = M::kNumBilateralRows;
  const auto c = static_cast<typename M::Contact>(contact);
  Data<S, NE, KE> d;
  std::array<S, k * n + 1> rows{};
  at<M>([](auto... x) { M::bilateral_rows(x...); }, s.q.data(), s.t, p, rows.data());
  d.G.resize(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(n));
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t i = 0; i < n; ++i)
      d.G(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i)) = rows[a * n + i];
  d.b.resize(static_cast<Eigen::Index>(n));
  at<M>([c](auto... x) { M::contact_jacobian(c, x...); }, s.q.data(), s.t, p, d.b.data());
  if constexpr (kGeneralized<M>) {
    Eigen::Matrix<S, NE, NE, NE == 1 ? Eigen::ColMajor : Eigen::RowMajor> rows_of_m(
        static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    at<M>([](auto... x) { M::mass_matrix(x...); }, s.q.data(), s.t, p, rows_of_m.data());
    d.M = rows_of_m;
    d.generalized = true;
  } else {
    d.masses.resize(static_cast<Eigen::Index>(n));
    M::masses(p, d.masses.data());
  }
  d.v0 = Eigen::Map<const Eigen::Matrix<S, NE, 1>>(s.v0.data(), static_cast<Eigen::Index>(n));
  d.offset = at<M>([c](auto... x) { return M::contact_offset(c, x...); }, s.q.data(), s.t, p);
  return d;
}

// generic_impact on the data: the masses overload (v1), the mass-matrix one (v2; for n = 1 the
// 1 x 1 M is the mass)
template <class S, int NE, int KE>
impactgen::GenericImpact<S, NE, KE> generic_impact_of(const Data<S, NE, KE>& d) {
  if (d.generalized) return impactgen::generic_impact<S, NE, KE>(d.G, d.b, d.M, d.v0, d.offset);
  return impactgen::generic_impact<S, NE, KE>(d.G, d.b, d.masses, d.v0, d.offset);
}

// kkt_impact on the data, as generic_impact_of
template <class S, int NE, int KE>
impactgen::GenericImpact<S, NE, KE> kkt_impact_of(const Data<S, NE, KE>& d) {
  if (d.generalized) return impactgen::kkt_impact<S, NE, KE>(d.G, d.b, d.M, d.v0, d.offset);
  return impactgen::kkt_impact<S, NE, KE>(d.G, d.b, d.masses, d.v0, d.offset);
}

// the impact through the plain KKT matrix [[M, G^T, b], [G, 0, 0], [b^T, 0, 0]] and
// PartialPivLU: (v - v0, lambda, mu) = K^-1 (0, 0, -2 gamma0); v0 when not approaching
// (bench_support.cpp, for float and double)
template <class S>
Eigen::Matrix<S, Dynamic, 1> plain_kkt_partial_lu(const Data<S, Dynamic, Dynamic>& d);
extern template Eigen::VectorXf plain_kkt_partial_lu(const Data<float, Dynamic, Dynamic>&);
extern template Eigen::VectorXd plain_kkt_partial_lu(const Data<double, Dynamic, Dynamic>&);

// ---------------------------------------------------------------------------------------------
// Admissible states.

// Geometry of a set of closed contacts at one state (double, dynamic sizes).
struct Geometry {
  Eigen::MatrixXd C;   // bilateral rows (r x n)
  Eigen::VectorXd c;   // their offsets: admissible velocities satisfy C v + c = 0
  Eigen::MatrixXd B;   // contact gradients (p x n)
  Eigen::VectorXd b0;  // dphi_j/dt
  impactgen_test::MassMetric<double> metric;  // M(q): diag(masses) for v1
  Eigen::VectorXd e;                          // restitutions
};

// multi_contact_impact (Lemke) on the geometry: the masses overload (v1) or the mass-matrix one
inline impactgen::MultiContactImpact multi_contact_of(const Geometry& g,
                                                      const Eigen::VectorXd& v0) {
  if (g.metric.diagonal())
    return impactgen::multi_contact_impact(g.C, g.c, g.B, g.b0, g.metric.masses(), v0, g.e);
  return impactgen::multi_contact_impact(g.C, g.c, g.B, g.b0, g.metric.matrix(), v0, g.e);
}

// Dynamic-size numerics, compiled once in bench_support.cpp (they are costly to instantiate).

// the minimum-norm least-squares solution x of A x = b (complete orthogonal decomposition)
Eigen::VectorXd min_norm_solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b);

// sigma_max / sigma_min of A (rows <= columns), +inf when rank deficient
double condition_number(const Eigen::MatrixXd& A);

// The data of the two-phase law (theory.md section 3) from the geometry and v0: with
// P = M^-1 - M^-1 C^T a^+ C M^-1, R_j = -P b_j (columns of R), D = B P B^T, u_free (v0 made to
// satisfy C v + c = 0), q1 = B u_free + b0, gamma0 = B v0 + b0.
struct LawMatrices {
  Eigen::MatrixXd R, D;
  Eigen::VectorXd u_free, q1, gamma0;
};
LawMatrices law_matrices(const Geometry& g, const Eigen::VectorXd& v0);

// The two-phase law with Lemke's method (solve_lcp) for both LCPs, on row-major D (p x p),
// R (p x n), q1, e, u_free; the velocities after as two_phase_law forms them (empty when an LCP
// fails) and the pivots of both LCPs.
struct LemkeLaw {
  Eigen::VectorXd v;
  int iterations = 0;
};
LemkeLaw lemke_law(const double* D, const double* R, const double* q1, const double* e,
                   const double* u_free, std::size_t n, std::size_t p);

// the models whose states could not close the contact (see admissible_states)
std::vector<std::string>& open_contact_models();

// "model: reason" of every model whose sympy peer is unavailable (its header says why)
std::vector<std::string>& sympy_unavailable_models();

template <class M>
Geometry geometry(const std::vector<std::size_t>& contacts, const double* q, double t) {
  constexpr std::size_t n = M::kNumCoordinates, r = M::kNumBilateralRows;
  const typename M::template Parameters<double> p{};
  Geometry g;
  std::array<double, r * n + 1> rows{};
  std::array<double, r + 1> offsets{};
  at<M>([](auto... x) { M::bilateral_rows(x...); }, q, t, p, rows.data());
  at<M>([](auto... x) { M::bilateral_offsets(x...); }, q, t, p, offsets.data());
  g.C.resize(r, n);  // element loops: Eigen::Map copies of the r = 0 case trip -Warray-bounds
  g.c.resize(r);
  for (std::size_t a = 0; a < r; ++a) {
    g.c(static_cast<Eigen::Index>(a)) = offsets[a];
    for (std::size_t i = 0; i < n; ++i)
      g.C(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i)) = rows[a * n + i];
  }
  const auto p_count = static_cast<Eigen::Index>(contacts.size());
  g.B.resize(p_count, n);
  g.b0.resize(p_count);
  g.e.resize(p_count);
  for (Eigen::Index j = 0; j < p_count; ++j) {
    const auto c = static_cast<typename M::Contact>(contacts[static_cast<std::size_t>(j)]);
    Eigen::VectorXd b(n);
    at<M>([c](auto... x) { M::contact_jacobian(c, x...); }, q, t, p, b.data());
    g.B.row(j) = b.transpose();
    g.b0(j) = at<M>([c](auto... x) { return M::contact_offset(c, x...); }, q, t, p);
    g.e(j) = M::restitution(c, p);
  }
  if constexpr (kGeneralized<M>) {
    Eigen::Matrix<double, Dynamic, Dynamic, Eigen::RowMajor> mass_matrix(n, n);
    at<M>([](auto... x) { M::mass_matrix(x...); }, q, t, p, mass_matrix.data());
    g.metric = impactgen_test::MassMetric<double>::from_matrix(mass_matrix);
  } else {
    Eigen::VectorXd masses(n);
    M::masses(p, masses.data());
    g.metric = impactgen_test::MassMetric<double>::from_masses(masses);
  }
  return g;
}

// Draws up to kStates admissible states of model M with the contacts `contacts` closed,
// reproducibly: positions from N(0, s^2), s = 1.5, 3, 6, 12 in turn, projected onto
// {f = 0, phi_j = 0} by minimum-norm Gauss-Newton, no other contact penetrated,
// cond(C M^-1/2) <= 1e3; velocities from N(0, I) in the kinetic metric projected M-orthogonally
// onto {C v + c = 0}, at least one contact approaching with |b.v + b0| >= 0.05 |M^-1/2 b| |v|_M
// (not grazing; a receding draw with c = 0 and b0 = 0 is negated). `accept` has the last word
// (the impact must be computable by every method). Where the contacts cannot close at the
// default parameters (e.g. a constraint curve that misses the contact surface), the positions
// are projected onto {f = 0} only and the model is recorded in open_contact_models(): the
// routines do not read phi, so the time per impact is the same.
template <class M, class Accept>
std::vector<State<M::kNumCoordinates>> admissible_states(const std::vector<std::size_t>& contacts,
                                                         std::uint64_t seed, Accept&& accept,
                                                         bool close) {
  constexpr std::size_t n = M::kNumCoordinates, h = M::kNumConstraints;
  const typename M::template Parameters<double> p{};
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<State<n>> out;
  for (int attempt = 0; attempt < 20000 && out.size() < kStates; ++attempt) {
    State<n> s;
    Eigen::Map<Eigen::VectorXd> q(s.q.data(), n);
    const double spread = 1.5 * static_cast<double>(1 << (attempt % 4));
    for (std::size_t i = 0; i < n; ++i) s.q[i] = spread * normal(rng);
    const std::size_t closed_count = close ? contacts.size() : 0;
    const auto rows = static_cast<Eigen::Index>(h + closed_count);
    bool converged = false;
    for (int it = 0; it < 100 && !converged; ++it) {
      Eigen::VectorXd r(rows);
      Eigen::MatrixXd jac(rows, n);
      std::array<double, h + 1> f{};
      std::array<double, h * n + 1> G{};
      at<M>([](auto... x) { M::constraint_residuals(x...); }, s.q.data(), s.t, p, f.data());
      at<M>([](auto... x) { M::constraint_jacobian(x...); }, s.q.data(), s.t, p, G.data());
      for (std::size_t a = 0; a < h; ++a) {
        r(static_cast<Eigen::Index>(a)) = f[a];
        for (std::size_t i = 0; i < n; ++i) jac(static_cast<Eigen::Index>(a), i) = G[a * n + i];
      }
      for (std::size_t j = 0; j < closed_count; ++j) {
        const auto c = static_cast<typename M::Contact>(contacts[j]);
        const auto row = static_cast<Eigen::Index>(h + j);
        r(row) = at<M>([c](auto... x) { return M::phi(c, x...); }, s.q.data(), s.t, p);
        Eigen::VectorXd b(n);
        at<M>([c](auto... x) { M::contact_jacobian(c, x...); }, s.q.data(), s.t, p, b.data());
        jac.row(row) = b.transpose();
      }
      converged = r.norm() <= 1e-14 * (1 + q.norm());
      if (!converged) q -= min_norm_solve(jac, r);
      if (!q.allFinite() || q.norm() > 1e3) break;
    }
    if (!converged) continue;
    bool penetrating = false;
    for (std::size_t c = 0; c < M::kNumContacts && close; ++c) {
      bool closed = false;
      for (std::size_t j : contacts) closed |= j == c;
      const auto contact = static_cast<typename M::Contact>(c);
      if (!closed &&
          at<M>([contact](auto... x) { return M::phi(contact, x...); }, s.q.data(), s.t, p) < 0)
        penetrating = true;
    }
    if (penetrating) continue;
    const Geometry g = geometry<M>(contacts, s.q.data(), s.t);
    if (!g.metric.positive_definite()) continue;        // v2: M(q) singular here
    const Eigen::MatrixXd J = g.metric.unit_rows(g.C);  // C M^-1/2 (C L^-T for v2)
    if (J.rows() > 0 && !(condition_number(J) <= 1e3)) continue;
    Eigen::VectorXd w(n);  // M^1/2 v
    for (std::size_t i = 0; i < n; ++i) w(static_cast<Eigen::Index>(i)) = normal(rng);
    if (J.rows() > 0) w -= min_norm_solve(J, J * w + g.c);
    Eigen::VectorXd v = g.metric.from_unit(w);
    Eigen::VectorXd gamma = g.B * v + g.b0;
    const Eigen::VectorXd normal_scale = g.metric.unit_rows(g.B).rowwise().norm() * w.norm();
    if (g.c.isZero(0) && g.b0.isZero(0) && (gamma + 0.05 * normal_scale).minCoeff() >= 0) {
      v = -v;
      gamma = -gamma;
    }
    if (!((gamma + 0.05 * normal_scale).minCoeff() < 0)) continue;
    Eigen::Map<Eigen::VectorXd>(s.v0.data(), n) = v;
    if (accept(s)) out.push_back(s);
  }
  return out;
}

// kStates states of admissible_states, closed where the contacts can close (else open)
template <class M, class Accept>
std::vector<State<M::kNumCoordinates>> draw_states(const std::string& stem,
                                                   const std::vector<std::size_t>& contacts,
                                                   std::uint64_t seed, Accept&& accept) {
  auto states = admissible_states<M>(contacts, seed, accept, true);
  if (states.size() < kStates) {
    states = admissible_states<M>(contacts, seed, accept, false);
    open_contact_models().push_back(stem);
  }
  if (states.size() < kStates) {
    throw std::runtime_error(std::string(M::kName) + ": could not draw enough admissible states");
  }
  return states;
}

// ---------------------------------------------------------------------------------------------
// Benchmark bodies.

// runs body(state index) once per iteration, cycling through `count` states
template <class F>
void cycle(benchmark::State& st, std::size_t count, F&& body) {
  std::size_t i = 0;
  for (auto _ : st) {
    body(i);
    benchmark::ClobberMemory();
    if (++i == count) i = 0;
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()));
}

template <class M, class S>
void bench_generated(benchmark::State& st, std::vector<StateAs<S, M::kNumCoordinates>> states) {
  const typename M::template Parameters<S> p{};
  const auto c = static_cast<typename M::Contact>(0);
  typename M::template ImpactResult<S> out;
  cycle(st, states.size(), [&](std::size_t i) {
    const auto& s = states[i];
    const impactgen::ImpactStatus status =
        at<M>([c](auto... x) { return M::impact(c, x...); }, s.q.data(), s.t, s.v0.data(), p, &out);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(out);
  });
}

// Method: what bench_generic times on the data of one state.
enum class Generic { qr, kkt, partial_lu, data_only };

template <class M, int NE, int KE, Generic method, class S>
void bench_generic(benchmark::State& st, std::vector<StateAs<S, M::kNumCoordinates>> states) {
  const typename M::template Parameters<S> p{};
  cycle(st, states.size(), [&](std::size_t i) {
    const Data<S, NE, KE> d = model_data<M, NE, KE>(0, states[i], p);
    if constexpr (method == Generic::qr) {
      const auto r = generic_impact_of(d);
      benchmark::DoNotOptimize(r);
    } else if constexpr (method == Generic::kkt) {
      const auto r = kkt_impact_of(d);
      benchmark::DoNotOptimize(r);
    } else if constexpr (method == Generic::partial_lu) {
      const auto v = plain_kkt_partial_lu(d);
      benchmark::DoNotOptimize(v.data());
      benchmark::DoNotOptimize(v);
    } else {
      benchmark::DoNotOptimize(d);
    }
  });
}

inline std::string scalar_name(float) { return "float"; }
inline std::string scalar_name(double) { return "double"; }

// What a translation unit registers: everything (the example models) or, for the scaling
// families (bench/scaling.cmake), double only and the dynamic-size Eigen path as the baseline,
// so that the large chains do not instantiate fixed-size Eigen code nobody reads.
enum class Scope { full, scaling };

// the first of the strategies' Models: the model's data (C, b, masses), the same in every one
template <class... T>
struct First;
template <class Head, class... Tail>
struct First<Head, Tail...> {
  using type = Head;
};
template <class... T>
using FirstOf = typename First<T...>::type;

// registers every one-contact benchmark of a model in scalar S: each strategy's routine
// (generated_<kStrategy>) and the generic paths
template <Scope scope, class S, class... Models>
void register_contact(const std::string& prefix,
                      const std::vector<State<FirstOf<Models...>::kNumCoordinates>>& states) {
  using Base = FirstOf<Models...>;
  const auto as = convert<S>(states);
  const std::string suffix = "/" + scalar_name(S{});
  (benchmark::RegisterBenchmark((prefix + "generated_" + Models::kStrategy + suffix).c_str(),
                                bench_generated<Models, S>, as),
   ...);
  benchmark::RegisterBenchmark((prefix + "generic_qr_dynamic" + suffix).c_str(),
                               bench_generic<Base, Dynamic, Dynamic, Generic::qr, S>, as);
  if constexpr (scope == Scope::full) {
    constexpr int n = static_cast<int>(Base::kNumCoordinates);
    constexpr int k = static_cast<int>(Base::kNumBilateralRows);
    benchmark::RegisterBenchmark((prefix + "generic_qr_fixed" + suffix).c_str(),
                                 bench_generic<Base, n, k, Generic::qr, S>, as);
    benchmark::RegisterBenchmark((prefix + "dense_kkt_lu" + suffix).c_str(),
                                 bench_generic<Base, Dynamic, Dynamic, Generic::kkt, S>, as);
    benchmark::RegisterBenchmark((prefix + "dense_kkt_partial_lu" + suffix).c_str(),
                                 bench_generic<Base, Dynamic, Dynamic, Generic::partial_lu, S>, as);
  }
  if constexpr (std::is_same_v<S, double>) {
    benchmark::RegisterBenchmark((prefix + "model_data" + suffix).c_str(),
                                 bench_generic<Base, Dynamic, Dynamic, Generic::data_only, S>, as);
  }
}

// The outputs of a generated one-contact routine the peer check compares.
template <std::size_t N>
struct GeneratedImpact {
  impactgen::ImpactStatus status = impactgen::ImpactStatus::degenerate;
  std::array<double, N> velocities{};
  double conditioning = 0;  // the routine's estimate: its relative error ~ N conditioning eps
};

// contact 0 of model M at state s, in double at the default parameters
template <class M>
GeneratedImpact<M::kNumCoordinates> generated_impact(const StateAs<double, M::kNumCoordinates>& s) {
  const auto c = static_cast<typename M::Contact>(0);
  typename M::template ImpactResult<double> out;
  GeneratedImpact<M::kNumCoordinates> r;
  r.status = at<M>([c](auto... x) { return M::impact(c, x...); }, s.q.data(), s.t, s.v0.data(),
                   typename M::template Parameters<double>{}, &out);
  r.velocities = out.velocities_after;
  r.conditioning = out.conditioning();
  return r;
}

// true when every method computes the impact of contact 0 at s (status ok)
template <class... Models>
bool computable(const State<FirstOf<Models...>::kNumCoordinates>& s) {
  using Base = FirstOf<Models...>;
  const auto as = convert<double>(std::vector<State<Base::kNumCoordinates>>{s})[0];
  using impactgen::ImpactStatus;
  const bool generated_ok = ((generated_impact<Models>(as).status == ImpactStatus::ok) && ...);
  const auto d = model_data<Base, Dynamic, Dynamic>(0, as, {});
  const auto generic = generic_impact_of(d);
  const auto kkt = kkt_impact_of(d);
  return generated_ok && generic.status == ImpactStatus::ok && kkt.status == ImpactStatus::ok;
}

// the result of the model's default strategy `name` (one of Models, by kStrategy) at state s
template <class... Models>
GeneratedImpact<FirstOf<Models...>::kNumCoordinates> default_impact(
    const std::string& name, const StateAs<double, FirstOf<Models...>::kNumCoordinates>& s) {
  GeneratedImpact<FirstOf<Models...>::kNumCoordinates> r;
  const bool found =
      ((name == Models::kStrategy ? (r = generated_impact<Models>(s), true) : false) || ...);
  if (!found)
    throw std::runtime_error("the default strategy " + name +
                             " is not among the benchmarked ones (bench_strategies of "
                             "bench/CMakeLists.txt)");
  return r;
}

}  // namespace impactgen_bench
