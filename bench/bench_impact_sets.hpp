// @file bench_impact_sets.hpp: the benchmarks of the impact sets ([impacts]): the generated set
// routines, multi_contact_impact and the two-phase law alone on the same data.
#pragma once

#include "bench_common.hpp"

namespace impactgen_bench {

// The data of the two-phase law at one state (theory.md section 3), as the generated set
// routine forms it: R_j = -P b_j, D = B P B^T, u_free, q1 = B u_free + b0, gamma0 = B v0 + b0;
// the energies from the masses (v1) or from M(q) (v2: generalized).
template <std::size_t N, std::size_t P>
struct LawData {
  double u_free[N], R[P][N], D[P][P], q1[P], e[P], masses[N], M[N][N], gamma0[P], v0[N];
  bool generalized = false;
};

template <std::size_t N, std::size_t P>
LawData<N, P> law_data(const Geometry& g, const double* v0) {
  const LawMatrices m =
      law_matrices(g, Eigen::Map<const Eigen::VectorXd>(v0, static_cast<Eigen::Index>(N)));
  LawData<N, P> d;
  d.generalized = !g.metric.diagonal();
  for (std::size_t i = 0; i < N; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    d.u_free[i] = m.u_free(ii);
    d.masses[i] = g.metric.masses()(ii);
    for (std::size_t j = 0; j < N; ++j)
      d.M[i][j] = g.metric.matrix()(ii, static_cast<Eigen::Index>(j));
    d.v0[i] = v0[i];
    for (std::size_t j = 0; j < P; ++j) d.R[j][i] = m.R(ii, static_cast<Eigen::Index>(j));
  }
  for (std::size_t j = 0; j < P; ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    d.q1[j] = m.q1(jj);
    d.e[j] = g.e(jj);
    d.gamma0[j] = m.gamma0(jj);
    for (std::size_t l = 0; l < P; ++l) d.D[j][l] = m.D(jj, static_cast<Eigen::Index>(l));
  }
  return d;
}

template <std::size_t N, std::size_t P>
LemkeLaw lemke_law(const LawData<N, P>& d) {
  return lemke_law(&d.D[0][0], &d.R[0][0], d.q1, d.e, d.u_free, N, P);
}

// TypeAt<I, TypeList<T...>>::type: the I-th of the T
template <std::size_t I, class List>
struct TypeAt;
template <std::size_t I, class... T>
struct TypeAt<I, impactgen::TypeList<T...>> {
  using type = std::tuple_element_t<I, std::tuple<T...>>;
};

// impact set I of model M: its ImpactSet_<set> type (kName, kContacts, Result, impact)
template <class M, std::size_t I>
using SetOf = typename TypeAt<I, typename M::ImpactSets>::type;

// the routine of impact set I of model M at the default parameters
template <class M, std::size_t I, class S>
impactgen::ImpactStatus set_impact(const S* q, S t, const S* v0,
                                   typename SetOf<M, I>::template Result<S>* out) {
  return at<M>([](auto... x) { return SetOf<M, I>::impact(x...); }, q, t, v0,
               typename M::template Parameters<S>{}, out);
}

// the contacts of impact set I of model M
template <class M, std::size_t I>
std::vector<std::size_t> set_contacts() {
  using Set = SetOf<M, I>;
  return std::vector<std::size_t>(Set::kContacts, Set::kContacts + Set::kNumContacts);
}

template <class M, std::size_t I, class S>
void bench_set_generated(benchmark::State& st, std::vector<StateAs<S, M::kNumCoordinates>> states) {
  typename SetOf<M, I>::template Result<S> out;
  cycle(st, states.size(), [&](std::size_t i) {
    const auto& s = states[i];
    const impactgen::ImpactStatus status = set_impact<M, I>(s.q.data(), s.t, s.v0.data(), &out);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(out);
  });
}

template <class M, std::size_t I>
void bench_set_generic(benchmark::State& st, std::vector<State<M::kNumCoordinates>> states) {
  const std::vector<std::size_t> contacts = set_contacts<M, I>();
  double iterations = 0;
  cycle(st, states.size(), [&](std::size_t i) {
    const auto& s = states[i];
    const Geometry g = geometry<M>(contacts, s.q.data(), s.t);
    const auto r =
        multi_contact_of(g, Eigen::Map<const Eigen::VectorXd>(s.v0.data(), M::kNumCoordinates));
    iterations += r.iterations;
    benchmark::DoNotOptimize(r);
  });
  st.counters["lemke_pivots"] = iterations / static_cast<double>(st.iterations());
}

template <std::size_t N, std::size_t P>
void bench_law(benchmark::State& st, bool lemke, std::vector<LawData<N, P>> data) {
  impactgen::MultiImpactResult<double, N, P> out;
  double pivots = 0;
  cycle(st, data.size(), [&](std::size_t i) {
    const LawData<N, P>& d = data[i];
    if (lemke) {
      const LemkeLaw r = lemke_law(d);
      pivots += r.iterations;
      benchmark::DoNotOptimize(r);
    } else {
      const impactgen::ImpactStatus status =
          d.generalized
              ? impactgen::two_phase_law(d.u_free, d.R, d.D, d.q1, d.e, d.M, d.gamma0, d.v0, &out)
              : impactgen::two_phase_law(d.u_free, d.R, d.D, d.q1, d.e, d.masses, d.gamma0, d.v0,
                                         &out);
      benchmark::DoNotOptimize(status);
      benchmark::DoNotOptimize(out);
    }
  });
  if (lemke) st.counters["lemke_pivots"] = pivots / static_cast<double>(st.iterations());
  st.counters["contacts"] = static_cast<double>(P);
}

// the velocities after impact set I of model M at state s, empty unless its status is ok
template <class M, std::size_t I>
Eigen::VectorXd set_velocities(const State<M::kNumCoordinates>& s) {
  typename SetOf<M, I>::template Result<double> out;
  if (set_impact<M, I>(s.q.data(), s.t, s.v0.data(), &out) != impactgen::ImpactStatus::ok)
    return {};
  return Eigen::Map<const Eigen::VectorXd>(out.velocities_after.data(), M::kNumCoordinates);
}

// Registers the benchmarks of impact set I of the model: each strategy's set routine, the
// generic path (Lemke) and the law alone by enumeration and by Lemke on the same data.
template <Scope scope, std::size_t I, class... Models>
void register_set(const std::string& stem) {
  using Base = FirstOf<Models...>;
  constexpr std::size_t n = Base::kNumCoordinates, p = SetOf<Base, I>::kNumContacts;
  const std::vector<std::size_t> contacts = set_contacts<Base, I>();
  const std::string name = stem + "/" + SetOf<Base, I>::kName;
  // every method computes the impact, and the strategies, enumeration and Lemke agree on the
  // velocities
  auto accept = [&](const State<n>& s) {
    const Geometry g = geometry<Base>(contacts, s.q.data(), s.t);
    const auto generic = multi_contact_of(g, Eigen::Map<const Eigen::VectorXd>(s.v0.data(), n));
    const LemkeLaw lemke = lemke_law(law_data<n, p>(g, s.v0.data()));
    if (generic.status != impactgen::ImpactStatus::ok || lemke.v.size() == 0) return false;
    const double scale = 1e-9 * (1 + lemke.v.norm());
    const auto agrees = [&](const Eigen::VectorXd& v) {
      return v.size() == lemke.v.size() && (v - lemke.v).norm() <= scale;
    };
    return agrees(generic.velocities_after) && (agrees(set_velocities<Models, I>(s)) && ...);
  };
  const auto states = draw_states<Base>(
      name, contacts, std::hash<std::string>{}(stem + SetOf<Base, I>::kName), accept);
  std::vector<LawData<n, p>> data;
  for (const auto& s : states)
    data.push_back(law_data<n, p>(geometry<Base>(contacts, s.q.data(), s.t), s.v0.data()));
  const std::string prefix = "set/" + name + "/";
  const auto as_double = convert<double>(states);
  (benchmark::RegisterBenchmark((prefix + "generated_" + Models::kStrategy + "/double").c_str(),
                                bench_set_generated<Models, I, double>, as_double),
   ...);
  if constexpr (scope == Scope::full) {
    const auto as_float = convert<float>(states);
    (benchmark::RegisterBenchmark((prefix + "generated_" + Models::kStrategy + "/float").c_str(),
                                  bench_set_generated<Models, I, float>, as_float),
     ...);
  }
  benchmark::RegisterBenchmark((prefix + "generic_lemke/double").c_str(),
                               bench_set_generic<Base, I>, states);
  benchmark::RegisterBenchmark((prefix + "law_enumeration/double").c_str(), bench_law<n, p>, false,
                               data);
  benchmark::RegisterBenchmark((prefix + "law_lemke/double").c_str(), bench_law<n, p>, true, data);
}

// registers every impact set of the model (indices I...)
template <Scope scope, class... Models, std::size_t... I>
void register_sets(const std::string& stem, std::index_sequence<I...>) {
  (register_set<scope, I, Models...>(stem), ...);
}

}  // namespace impactgen_bench
