// @file bench_peer.hpp: the sympy peer of impactgen_bench (Peer: SympyPeer of
// bench_model.cpp.in), checked on every state against the default routine before it is timed.
#pragma once

#include "bench_common.hpp"
#include "running_error.hpp"  // tests/support: the peer check

namespace impactgen_bench {

// Factor of the default routine's part of the peer check tolerance, in units of
// n conditioning eps: the accuracy tests hold the default routine to 16 n kappa u = 8 n kappa eps
// (tests/models/test_model_properties.cpp) and its conditioning is within a factor 2 of kappa
// (tests/models/test_hard_cases.cpp), hence 16.
constexpr double kPeerCheckFactor = 16;

// the kinetic metric at the state, row-major n x n: diag(masses) (format v1) or M(q) (v2), at
// the default parameters
template <class M>
std::vector<double> metric_at(const StateAs<double, M::kNumCoordinates>& s) {
  constexpr std::size_t n = M::kNumCoordinates;
  const typename M::template Parameters<double> p{};
  std::vector<double> metric(n * n, 0.0);
  if constexpr (kGeneralized<M>) {
    at<M>([](auto... x) { M::mass_matrix(x...); }, s.q.data(), s.t, p, metric.data());
  } else {
    std::array<double, n> m{};
    M::masses(p, m.data());
    for (std::size_t i = 0; i < n; ++i) metric[i * n + i] = m[i];
  }
  return metric;
}

// |x|_M = sqrt(x^T M x) with the metric of metric_at
inline double m_norm(const double* x, const std::vector<double>& metric, std::size_t n) {
  double s = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) s += x[i] * metric[i * n + j] * x[j];
  return std::sqrt(std::max(s, 0.0));
}

// What check_peer found over the states (counters of the sympy benchmarks).
struct PeerCheck {
  double worst_ratio = 0;  // max |v_sympy - v_default|_M / tolerance (<= 1)
  double worst_bound = 0;  // max |running-error bound of v_sympy|_M / V
};

// Checks the peer on every state before it is timed: |v_sympy - v_default|_M <= |e|_M +
// kPeerCheckFactor n cond_default eps V, with V = |v0|_M + |v_default|_M (>= the tests' velocity
// scale, also with moving constraints and e < 1) and e the running-error bound of the peer's
// double evaluation (the peer instantiated with impactgen_test::Bounded, which computes the same
// operations in the same order and bounds their rounding; sympy's expanded polynomials can lose
// far more than the cofactor form's estimate, e.g. (x_b - x_a)^2 expanded far from the origin,
// and that bound follows them). The two sides are each within their bound of the exact impact,
// so a correct peer passes; a wrong one (a sign, a parameter out of order, a missing row) is off
// by O(1). Throws with the state and both results otherwise.
template <class Peer, class... Models>
PeerCheck check_peer(const std::string& stem, const std::string& default_strategy,
                     const std::vector<State<FirstOf<Models...>::kNumCoordinates>>& states) {
  using impactgen_test::Bounded;
  using Base = FirstOf<Models...>;
  constexpr std::size_t n = Base::kNumCoordinates, p = Peer::kNumParameters;
  const double eps = std::numeric_limits<double>::epsilon();
  std::array<double, p + 1> params{};
  Peer::default_parameters(params.data());
  std::array<Bounded, p + 1> bounded_params{};
  for (std::size_t j = 0; j < p; ++j) bounded_params[j] = Bounded(params[j]);
  PeerCheck check;
  for (std::size_t s = 0; s < states.size(); ++s) {
    const auto as = convert<double>(std::vector<State<n>>{states[s]})[0];
    const std::vector<double> m = metric_at<Base>(as);
    const GeneratedImpact<n> def = default_impact<Models...>(default_strategy, as);
    const std::array<double, n>& v_default = def.velocities;
    const double cond_default = def.conditioning;
    std::array<double, n> v{}, diff{}, bound{};
    Peer::impact(as.q.data(), as.t, as.v0.data(), params.data(), v.data());
    std::array<Bounded, n> bq{}, bv0{}, bv{};
    for (std::size_t i = 0; i < n; ++i) {
      bq[i] = Bounded(as.q[i]);
      bv0[i] = Bounded(as.v0[i]);
    }
    Peer::impact(bq.data(), Bounded(as.t), bv0.data(), bounded_params.data(), bv.data());
    for (std::size_t i = 0; i < n; ++i) {
      diff[i] = v[i] - v_default[i];
      bound[i] = bv[i].error();
    }
    const double scale = m_norm(as.v0.data(), m, n) + m_norm(v_default.data(), m, n);
    const double peer_bound = m_norm(bound.data(), m, n);
    const double tolerance =
        peer_bound + kPeerCheckFactor * static_cast<double>(n) * cond_default * eps * scale;
    const double ratio = m_norm(diff.data(), m, n) / tolerance;
    if (!(ratio <= 1) || !std::isfinite(tolerance)) {
      char line[240];
      std::snprintf(line, sizeof line,
                    ": the sympy peer disagrees with the default routine at state %zu: |dv|_M = "
                    "%.3e > %.3e = |running-error bound of sympy|_M %.3e + %g n cond_default eps "
                    "V (cond_default %.3g, V %.3g)\n",
                    s, ratio * tolerance, tolerance, peer_bound, kPeerCheckFactor, cond_default,
                    scale);
      std::string text = stem + line;
      for (std::size_t i = 0; i < n; ++i) {
        std::snprintf(line, sizeof line, "  q %.17g  v0 %.17g  default %.17g  sympy %.17g\n",
                      as.q[i], as.v0[i], v_default[i], v[i]);
        text += line;
      }
      throw std::runtime_error(text);
    }
    check.worst_ratio = std::max(check.worst_ratio, ratio);
    check.worst_bound = std::max(check.worst_bound, peer_bound / scale);
  }
  return check;
}

// times the peer alone on the states, with the check's findings as counters
template <class M, class Peer, class S>
void bench_sympy(benchmark::State& st, std::vector<StateAs<S, M::kNumCoordinates>> states,
                 PeerCheck check) {
  std::array<S, Peer::kNumParameters + 1> params{};
  Peer::default_parameters(params.data());
  std::array<S, M::kNumCoordinates> v{};
  cycle(st, states.size(), [&](std::size_t i) {
    const auto& s = states[i];
    Peer::impact(s.q.data(), s.t, s.v0.data(), params.data(), v.data());
    benchmark::DoNotOptimize(v);
  });
  st.counters["ops"] = static_cast<double>(Peer::kOps);
  st.counters["check_ratio"] = check.worst_ratio;
  st.counters["check_bound"] = check.worst_bound;
}

// checks the peer, then registers its benchmarks next to the generated ones (same states)
template <Scope scope, class Peer, class... Models>
void register_peer(const std::string& stem, const std::string& prefix,
                   const std::string& first_contact, const std::string& default_strategy,
                   const std::vector<State<FirstOf<Models...>::kNumCoordinates>>& states) {
  using Base = FirstOf<Models...>;
  if constexpr (!Peer::kAvailable) {
    sympy_unavailable_models().push_back(stem + ": " + Peer::kUnavailable);
  } else if constexpr (!Peer::kElementaryCalls) {
    // unchecked is not timed: a wrong peer is worse than none
    sympy_unavailable_models().push_back(
        stem + ": not checked (calls a function without a running-error rule in Bounded)");
  } else {
    if (first_contact != Peer::kContact)
      throw std::runtime_error(stem + ": the sympy header is for contact " + Peer::kContact +
                               ", the benchmark for " + first_contact);
    const PeerCheck check = check_peer<Peer, Models...>(stem, default_strategy, states);
    benchmark::RegisterBenchmark((prefix + "sympy/double").c_str(), bench_sympy<Base, Peer, double>,
                                 convert<double>(states), check);
    if constexpr (scope == Scope::full) {
      benchmark::RegisterBenchmark((prefix + "sympy/float").c_str(), bench_sympy<Base, Peer, float>,
                                   convert<float>(states), check);
    }
  }
}

}  // namespace impactgen_bench
