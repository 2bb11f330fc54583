// @file impact_cases.hpp: the routines the firmware runs, on which states, and how their results
// are flattened into a list of values; templated on the scalar so that the host check
// (tests/embedded/embedded_compare.cpp) runs the very same code in float and in double.
#pragma once

#include <cstddef>
#include <utility>

#include "compass_gait_angles.hpp"    // format v2: leg angles, M(q) with sin and cos
#include "double_pendulum_wall.hpp"   // qr: two bilateral rows
#include "newtons_cradle.hpp"         // an impact set: the two-phase law (small_lcp.hpp)
#include "paddle_ball.hpp"            // a moving contact: routines take t
#include "pendulum_slanted_wall.hpp"  // cofactor: one bilateral row
#include "rabbit_biped.hpp"           // format v2: a floating-base biped's plastic heel strike
#include "skate_wall.hpp"             // a velocity (nonholonomic) constraint
#include "states.hpp"

namespace cortex_m4 {

// What a value is, which sets the scale its float error is measured against on the host.
enum class Group : unsigned char {
  velocity,         // velocities after the impact (and after phase 1)
  multiplier,       // bilateral multipliers lambda
  impulse,          // mu, contact impulses of an impact set
  normal_velocity,  // normal velocities before and after
  energy,           // kinetic energies
  conditioning,     // the routine's error amplification estimate
  flag,             // 0 or 1 (carried_impulse)
};

constexpr std::size_t kMaxRecorded = 48;

// Every value one routine call wrote, in a fixed order, each with its group.
template <typename Scalar>
struct Values {
  std::size_t count = 0;
  Scalar value[kMaxRecorded] = {};
  Group group[kMaxRecorded] = {};
  Scalar conditioning = Scalar(1);  // the routine's own estimate (also among the values)

  // appends x (beyond kMaxRecorded only counted: the host check then fails on the count)
  void add(Scalar x, Group g) {
    if (count < kMaxRecorded) {
      value[count] = x;
      group[count] = g;
    }
    ++count;
  }
};

// a generated Parameters aggregate from its members' values in model-file order
template <typename Params, typename Scalar, std::size_t... I>
Params make_parameters(const float* values, std::index_sequence<I...>) {
  return Params{Scalar(values[I])...};
}

// A state's inputs converted to Scalar (exactly: every float is a double) for model `Model`.
template <typename Model, typename Scalar>
struct Inputs {
  using Params = typename Model::template Parameters<Scalar>;
  Params params;
  Scalar q[Model::kNumCoordinates];
  Scalar t;
  Scalar v0[Model::kNumCoordinates];

  // converts the float constants of `s`
  explicit Inputs(const State& s)
      : params(make_parameters<Params, Scalar>(s.params,
                                               std::make_index_sequence<Model::kNumParameters>{})),
        t(Scalar(s.t)) {
    for (std::size_t i = 0; i < Model::kNumCoordinates; ++i) {
      q[i] = Scalar(s.q[i]);
      v0[i] = Scalar(s.v0[i]);
    }
  }
};

// flattens a one-contact result: velocities, multipliers, mu, normal velocities, conditioning
template <typename Scalar, std::size_t N, std::size_t K>
void record(const impactgen::ImpactResult<Scalar, N, K>& r, Values<Scalar>* out) {
  for (const Scalar x : r.velocities_after) out->add(x, Group::velocity);
  for (const Scalar x : r.multipliers) out->add(x, Group::multiplier);
  out->add(r.mu, Group::impulse);
  out->add(r.normal_velocity_before, Group::normal_velocity);
  out->add(r.normal_velocity_after, Group::normal_velocity);
  out->add(r.conditioning(), Group::conditioning);
  out->conditioning = r.conditioning();
}

// flattens an impact-set result: both velocity vectors, the three impulse vectors, which
// contacts carried an impulse, normal velocities, energies, conditioning
template <typename Scalar, std::size_t N, std::size_t P>
void record(const impactgen::MultiImpactResult<Scalar, N, P>& r, Values<Scalar>* out) {
  for (const Scalar x : r.velocities_after) out->add(x, Group::velocity);
  for (const Scalar x : r.velocities_inelastic) out->add(x, Group::velocity);
  for (const Scalar x : r.lambda_phase1) out->add(x, Group::impulse);
  for (const Scalar x : r.lambda_phase2) out->add(x, Group::impulse);
  for (const Scalar x : r.lambda_total) out->add(x, Group::impulse);
  for (const bool x : r.carried_impulse) out->add(x ? Scalar(1) : Scalar(0), Group::flag);
  for (const Scalar x : r.normal_velocity_before) out->add(x, Group::normal_velocity);
  for (const Scalar x : r.normal_velocity_after) out->add(x, Group::normal_velocity);
  out->add(r.kinetic_energy_before, Group::energy);
  out->add(r.kinetic_energy_after, Group::energy);
  out->add(r.conditioning(), Group::conditioning);
  out->conditioning = r.conditioning();
}

// runs `impact(inputs, &result)`, one generated impact routine on state `s` converted to
// Scalar, and records what it wrote into `result` (value-initialised: zeros where untouched)
template <typename Model, typename Result, typename Scalar, typename Impact>
int run(const State& s, Values<Scalar>* out, Impact impact) {
  const Inputs<Model, Scalar> in(s);
  Result result{};
  const impactgen::ImpactStatus status = impact(in, &result);
  record(result, out);
  return static_cast<int>(status);
}

// the double pendulum striking the wall (qr strategy)
template <typename Scalar>
int run_double_pendulum_wall(const State& s, Values<Scalar>* out) {
  namespace m = double_pendulum_wall;
  return run<m::Model, m::ImpactResult<Scalar>>(
      s, out, [](const auto& in, auto* r) { return m::impact_wall(in.q, in.v0, in.params, r); });
}

// the pendulum striking the slanted wall (cofactor strategy)
template <typename Scalar>
int run_pendulum_slanted_wall(const State& s, Values<Scalar>* out) {
  namespace m = pendulum_slanted_wall;
  return run<m::Model, m::ImpactResult<Scalar>>(
      s, out, [](const auto& in, auto* r) { return m::impact_wall(in.q, in.v0, in.params, r); });
}

// Newton's cradle, all four contacts closing at once (the two-phase law)
template <typename Scalar>
int run_newtons_cradle(const State& s, Values<Scalar>* out) {
  namespace m = newtons_cradle;
  return run<m::Model, m::MultiImpactResult_cradle<Scalar>>(
      s, out, [](const auto& in, auto* r) { return m::impact_cradle(in.q, in.v0, in.params, r); });
}

// the skate (knife-edge velocity constraint) striking the wall
template <typename Scalar>
int run_skate_wall(const State& s, Values<Scalar>* out) {
  namespace m = skate_wall;
  return run<m::Model, m::ImpactResult<Scalar>>(
      s, out, [](const auto& in, auto* r) { return m::impact_wall(in.q, in.v0, in.params, r); });
}

// the ball struck by the moving paddle (the routine takes t after q)
template <typename Scalar>
int run_paddle_ball(const State& s, Values<Scalar>* out) {
  namespace m = paddle_ball;
  return run<m::Model, m::ImpactResult<Scalar>>(s, out, [](const auto& in, auto* r) {
    return m::impact_paddle(in.q, in.t, in.v0, in.params, r);
  });
}

// the compass gait in leg angles (format v2: the mass matrix M(q)) at heel strike
template <typename Scalar>
int run_compass_gait_angles(const State& s, Values<Scalar>* out) {
  namespace m = compass_gait_angles;
  return run<m::Model, m::ImpactResult<Scalar>>(
      s, out, [](const auto& in, auto* r) { return m::impact_heel(in.q, in.v0, in.params, r); });
}

// the five-link biped RABBIT (format v2, floating base): the swing foot strikes and sticks,
// impact set strike (heel and heel_slip, the two-phase law with restitution 0)
template <typename Scalar>
int run_rabbit_biped(const State& s, Values<Scalar>* out) {
  namespace m = rabbit_biped;
  return run<m::Model, m::MultiImpactResult_strike<Scalar>>(
      s, out, [](const auto& in, auto* r) { return m::impact_strike(in.q, in.v0, in.params, r); });
}

// One routine: its name, how to run it, its states and its model's number of coordinates.
template <typename Scalar>
struct RoutineCase {
  const char* name;
  int (*run)(const State&, Values<Scalar>*);
  const State* states;
  std::size_t num_states;
  std::size_t num_coordinates;
};

constexpr std::size_t kNumRoutines = 7;

// routine number `i` (< kNumRoutines)
template <typename Scalar>
RoutineCase<Scalar> routine_case(std::size_t i) {
  auto make = [](const char* name, int (*run)(const State&, Values<Scalar>*), const auto& states,
                 std::size_t n) {
    return RoutineCase<Scalar>{name, run, states, sizeof states / sizeof states[0], n};
  };
  switch (i) {
    case 0:
      return make("double_pendulum_wall.wall", run_double_pendulum_wall<Scalar>,
                  kStates_double_pendulum_wall, double_pendulum_wall::kNumCoordinates);
    case 1:
      return make("pendulum_slanted_wall.wall", run_pendulum_slanted_wall<Scalar>,
                  kStates_pendulum_slanted_wall, pendulum_slanted_wall::kNumCoordinates);
    case 2:
      return make("newtons_cradle.cradle", run_newtons_cradle<Scalar>, kStates_newtons_cradle,
                  newtons_cradle::kNumCoordinates);
    case 3:
      return make("skate_wall.wall", run_skate_wall<Scalar>, kStates_skate_wall,
                  skate_wall::kNumCoordinates);
    case 4:
      return make("paddle_ball.paddle", run_paddle_ball<Scalar>, kStates_paddle_ball,
                  paddle_ball::kNumCoordinates);
    case 5:
      return make("compass_gait_angles.heel", run_compass_gait_angles<Scalar>,
                  kStates_compass_gait_angles, compass_gait_angles::kNumCoordinates);
    default:
      return make("rabbit_biped.strike", run_rabbit_biped<Scalar>, kStates_rabbit_biped,
                  rabbit_biped::kNumCoordinates);
  }
}

}  // namespace cortex_m4
