// @file bench_register.hpp: register_model, every benchmark of one model file (what
// bench_model.cpp.in calls).
#pragma once

#include "bench_common.hpp"
#include "bench_impact_sets.hpp"
#include "bench_peer.hpp"

namespace impactgen_bench {

// Registers every benchmark of one model file: its first contact (each strategy's routine, the
// generic paths and the sympy peer) and its impact sets. Models are the generated Model types of
// the strategies of bench/CMakeLists.txt, in its order; the first one provides the model data.
// default_strategy is the one `impactgen generate` picks for the model (the peer check's side).
template <Scope scope, class Peer, class... Models>
void register_model(const std::string& stem, const std::string& first_contact,
                    const std::string& default_strategy) {
  using Base = FirstOf<Models...>;
  const auto states =
      draw_states<Base>(stem, {0}, std::hash<std::string>{}(stem) ^ 1u, computable<Models...>);
  const std::string prefix = "impact/" + stem + "/" + first_contact + "/";
  register_contact<scope, double, Models...>(prefix, states);
  if constexpr (scope == Scope::full) register_contact<scope, float, Models...>(prefix, states);
  register_peer<scope, Peer, Models...>(stem, prefix, first_contact, default_strategy, states);
  register_sets<scope, Models...>(stem, std::make_index_sequence<Base::kNumImpactSets>{});
}

}  // namespace impactgen_bench
