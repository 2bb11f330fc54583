// @file states.hpp: the impact states of the Cortex-M4 example, shared by the firmware
// (impacts.cpp) and the host comparison (tests/embedded/embedded_compare.cpp) as exact
// float constants, so that both compute from bit-identical inputs. Written by
// tests/embedded/embedded_make_states (build target embedded_make_states): do not edit.
#pragma once

#include <limits>

namespace cortex_m4 {

// One input of a routine: its model's parameters (model-file order), positions q, time t
// (models that use it), velocities v0, and the ImpactStatus value it must return. Random
// states are admissible up to the rounding to float (relative residuals <= FLT_EPSILON).
struct State {
  float params[12];
  float q[8];
  float t;
  float v0[8];
  int expected;
};

// double_pendulum_wall, contact wall: params m1 m2 l1 l2 d; q x1 y1 x2 y2
inline constexpr State kStates_double_pendulum_wall[] = {
    // ok, default parameters
    {{0x1p+0f, 0x1.8p+1f, 0x1p+0f, 0x1p+1f, 0x1.19999ap+1f},
     {0x1.dee3b4p-3f, 0x1.f1ce46p-1f, 0x1.19999ap+1f, 0x1.56ade8p+0f},
     0x0p+0f,
     {0x1.3d09c8p-2f, -0x1.30fdbp-4f, 0x1.36144ap-2f, -0x1.372adcp-5f},
     0},
    // ok, perturbed parameters
    {{0x1.28b7a2p+1f, 0x1.65e1a2p+1f, 0x1.fb49d2p-1f, 0x1.fb9e3ep+0f, 0x1.1c6796p+1f},
     {0x1.30c37cp-2f, 0x1.e3dc5cp-1f, 0x1.1c6796p+1f, 0x1.ddc4f6p-2f},
     0x0p+0f,
     {0x1.a2523ap-3f, -0x1.077ba4p-4f, 0x1.857098p-1f, 0x1.162d02p+1f},
     0},
    // ok, default parameters
    {{0x1p+0f, 0x1.8p+1f, 0x1p+0f, 0x1p+1f, 0x1.19999ap+1f},
     {0x1.4f9542p-1f, -0x1.82b044p-1f, 0x1.19999ap+1f, -0x1.034dcp+1f},
     0x0p+0f,
     {-0x1.d98d3ep-2f, -0x1.9af75ap-2f, 0x1.50fba8p-2f, 0x1.1f2eep-1f},
     0},
    // ok, perturbed parameters
    {{0x1.a97eaep-2f, 0x1.c165fp-1f, 0x1.f9b0bp-1f, 0x1.f602cap+0f, 0x1.14ebb2p+1f},
     {0x1.5f59ccp-2f, 0x1.da31ep-1f, 0x1.14ebb2p+1f, 0x1.933576p-3f},
     0x0p+0f,
     {0x1.401322p+1f, -0x1.da504p-1f, 0x1.d52c02p+0f, -0x1.4bf67ap+1f},
     0},
    // ok, default parameters
    {{0x1p+0f, 0x1.8p+1f, 0x1p+0f, 0x1p+1f, 0x1.19999ap+1f},
     {0x1.a4d3fep-3f, 0x1.f51308p-1f, 0x1.19999ap+1f, 0x1.a94e5p-1f},
     0x0p+0f,
     {0x1.d2f684p-1f, -0x1.882dfap-3f, 0x1.f3c896p-1f, 0x1.584e14p-1f},
     0},
    // ok, perturbed parameters
    {{0x1.1104dp+1f, 0x1.652094p+1f, 0x1.04c78p+0f, 0x1.04041p+1f, 0x1.1ba5bep+1f},
     {0x1.53a93ep-1f, 0x1.8bcb88p-1f, 0x1.1ba5bep+1f, 0x1.0a9ed4p+1f},
     0x0p+0f,
     {0x1.457cd8p-2f, -0x1.17533cp-2f, 0x1.c2524cp-3f, -0x1.40d378p-3f},
     0},
    // not_approaching: state 0 with -v0
    {{0x1p+0f, 0x1.8p+1f, 0x1p+0f, 0x1p+1f, 0x1.19999ap+1f},
     {0x1.dee3b4p-3f, 0x1.f1ce46p-1f, 0x1.19999ap+1f, 0x1.56ade8p+0f},
     0x0p+0f,
     {-0x1.3d09c8p-2f, 0x1.30fdbp-4f, -0x1.36144ap-2f, 0x1.372adcp-5f},
     1},
    // non_finite_input: state 0 with x1 = NaN
    {{0x1p+0f, 0x1.8p+1f, 0x1p+0f, 0x1p+1f, 0x1.19999ap+1f},
     {std::numeric_limits<float>::quiet_NaN(), 0x1.f1ce46p-1f, 0x1.19999ap+1f, 0x1.56ade8p+0f},
     0x0p+0f,
     {0x1.3d09c8p-2f, -0x1.30fdbp-4f, 0x1.36144ap-2f, -0x1.372adcp-5f},
     3},
    // degenerate: the wall's normal in the span of the rods' (v0 not admissible)
    {{0x1p+0f, 0x1.8p+1f, 0x1p+0f, 0x1p+1f, 0x1.8p+1f},
     {0x1p+0f, 0x0p+0f, 0x1.8p+1f, 0x0p+0f},
     0x0p+0f,
     {0x0p+0f, 0x0p+0f, 0x1p+0f, 0x0p+0f},
     2},
};

// pendulum_slanted_wall, contact wall: params m l nx ny c; q x y
inline constexpr State kStates_pendulum_slanted_wall[] = {
    // ok, default parameters
    {{0x1p+1f, 0x1p+0f, -0x1.d89d8ap-1f, 0x1.89d89ep-2f, 0x1.b91b92p-1f},
     {0x1.fb2714p-1f, 0x1.192542p-3f},
     0x0p+0f,
     {0x1.2c4684p-6f, -0x1.0ed492p-3f},
     0},
    // ok, perturbed parameters
    {{0x1.ac90bcp+1f, 0x1.0193ecp+0f, -0x1.e1786p-1f, 0x1.8e9ff2p-2f, 0x1.b2a0dap-1f},
     {0x1.1c5d46p-1f, -0x1.ad8f7ep-1f},
     0x0p+0f,
     {0x1.68105p-2f, 0x1.dcb76cp-3f},
     0},
    // ok, default parameters
    {{0x1p+1f, 0x1p+0f, -0x1.d89d8ap-1f, 0x1.89d89ep-2f, 0x1.b91b92p-1f},
     {0x1.333334p-1f, -0x1.99999ap-1f},
     0x0p+0f,
     {0x1.4539fep-7f, 0x1.e7d6fep-8f},
     0},
    // ok, perturbed parameters
    {{0x1.e5d9f4p+2f, 0x1.fcaf64p-1f, -0x1.d64602p-1f, 0x1.8b3a08p-2f, 0x1.bc4c3ep-1f},
     {0x1.f9ee6cp-1f, 0x1.a6deb6p-4f},
     0x0p+0f,
     {0x1.05f8cap-3f, -0x1.396ddcp+0f},
     0},
    // ok, default parameters
    {{0x1p+1f, 0x1p+0f, -0x1.d89d8ap-1f, 0x1.89d89ep-2f, 0x1.b91b92p-1f},
     {0x1.fb2714p-1f, 0x1.192542p-3f},
     0x0p+0f,
     {0x1.644056p-5f, -0x1.415136p-2f},
     0},
    // ok, perturbed parameters
    {{0x1.2671c6p-1f, 0x1.002eecp+0f, -0x1.d263b8p-1f, 0x1.89f2dp-2f, 0x1.bebc68p-1f},
     {0x1.fe37fp-1f, 0x1.76f148p-4f},
     0x0p+0f,
     {0x1.d7d164p-7f, -0x1.4105dap-3f},
     0},
};

// newtons_cradle, impact set cradle (c01 c12 c23 c34): params m r; q x0..x4
inline constexpr State kStates_newtons_cradle[] = {
    // ok, the README's cradle: the first ball moving at 1
    {{0x1p+0f, 0x1p+0f},
     {0x0p+0f, 0x1p+1f, 0x1p+2f, 0x1.8p+2f, 0x1p+3f},
     0x0p+0f,
     {0x1p+0f, 0x0p+0f, 0x0p+0f, 0x0p+0f, 0x0p+0f},
     0},
    // ok, default parameters
    {{0x1p+0f, 0x1p+0f},
     {-0x1.22e5b2p+2f, -0x1.45cb66p+1f, -0x1.172d96p-1f, 0x1.746934p+0f, 0x1.ba349ap+1f},
     0x0p+0f,
     {-0x1.1f204p-1f, -0x1.21fdc2p-4f, -0x1.4a9222p-6f, 0x1.9e895p-1f, -0x1.92bdcp-2f},
     0},
    // ok, perturbed parameters
    {{0x1.cff39p-2f, 0x1.f668f2p-1f},
     {-0x1.e719f8p+1f, -0x1.d7cafep+0f, 0x1.e9df3cp-4f, 0x1.0a8372p+1f, 0x1.02dbf6p+2f},
     0x0p+0f,
     {0x1.ffaaa2p-1f, 0x1.422274p+0f, -0x1.c7a4f8p+0f, -0x1.914a5ep+0f, -0x1.9edc92p-1f},
     0},
    // ok, default parameters
    {{0x1p+0f, 0x1p+0f},
     {-0x1.fe4e86p+1f, -0x1.fc9d0ep+0f, 0x1.b17964p-7f, 0x1.01b17ap+1f, 0x1.00d8bcp+2f},
     0x0p+0f,
     {-0x1.6a10e4p-2f, -0x1.0bdb8cp+0f, 0x1.e05e9p-1f, 0x1.e3facp-3f, -0x1.26b314p-1f},
     0},
    // ok, perturbed parameters
    {{0x1.12b486p+1f, 0x1.fdeb2ap-1f},
     {-0x1.d87f36p+1f, -0x1.b31342p+0f, 0x1.2b5fa2p-2f, 0x1.24618ap+1f, 0x1.11ab9p+2f},
     0x0p+0f,
     {-0x1.3f2c5cp-1f, -0x1.0d8704p-2f, 0x1.8a180cp-2f, -0x1.833ed8p-1f, -0x1.51a036p-1f},
     0},
    // ok, default parameters
    {{0x1p+0f, 0x1p+0f},
     {-0x1.080e7ap+2f, -0x1.101cf4p+1f, -0x1.01cf38p-3f, 0x1.dfc618p+0f, 0x1.efe30cp+1f},
     0x0p+0f,
     {0x1.6bf2a2p-1f, 0x1.ce5d1p-1f, 0x1.d0810cp+1f, -0x1.e5b4d6p-1f, 0x1.239a44p+1f},
     0},
    // not_approaching: every contact separating
    {{0x1p+0f, 0x1p+0f},
     {0x0p+0f, 0x1p+1f, 0x1p+2f, 0x1.8p+2f, 0x1p+3f},
     0x0p+0f,
     {0x0p+0f, 0x1p-2f, 0x1p-1f, 0x1.8p-1f, 0x1p+0f},
     1},
};

// skate_wall, contact wall: params m1 m2 l d; q x1 y1 x2 y2
inline constexpr State kStates_skate_wall[] = {
    // ok, default parameters
    {{0x1p+0f, 0x1p+0f, 0x1p+0f, 0x1p+1f},
     {0x1p+0f, 0x1.29fcd4p+1f, 0x1p+1f, 0x1.29f266p+1f},
     0x0p+0f,
     {0x1.323cbp-1f, -0x1.8f3eap-13f, 0x1.31f638p-1f, -0x1.b07d2p+0f},
     0},
    // ok, perturbed parameters
    {{0x1.bf15e4p-2f, 0x1.8f6dfcp+1f, 0x1.02767ep+0f, 0x1.037d7ap+1f},
     {0x1.68bb5p+0f, 0x1.bf4fccp-1f, 0x1.037d7ap+1f, 0x1.ac0272p+0f},
     0x0p+0f,
     {0x1.8dc9bep-3f, 0x1.00d74cp-2f, 0x1.056652p+0f, -0x1.8ed5cap-2f},
     0},
    // ok, default parameters
    {{0x1p+0f, 0x1p+0f, 0x1p+0f, 0x1p+1f},
     {0x1.462b7p+0f, 0x1.ac3ab4p-1f, 0x1p+1f, 0x1.86310cp+0f},
     0x0p+0f,
     {0x1.6c4d7p-1f, 0x1.592e92p-1f, 0x1.b7db74p-1f, 0x1.097128p-1f},
     0},
    // ok, perturbed parameters
    {{0x1.2defbp-2f, 0x1.064c18p+0f, 0x1.fbb34ap-1f, 0x1.fa9844p+0f},
     {0x1.05dbdp+0f, 0x1.8b1cb8p+0f, 0x1.fa9844p+0f, 0x1.47b3bap+0f},
     0x0p+0f,
     {0x1.20c37ep-1f, -0x1.3e25f2p-3f, 0x1.e60b72p-2f, -0x1.eb34e4p-2f},
     0},
    // ok, default parameters
    {{0x1p+0f, 0x1p+0f, 0x1p+0f, 0x1p+1f},
     {0x1.cc4fdap+0f, -0x1.ef6b8p-1f, 0x1p+1f, -0x1.f27006p+0f},
     0x0p+0f,
     {0x1.79d9cep-1f, -0x1.ca37dp+1f, 0x1.405e02p+0f, -0x1.bcab64p+1f},
     0},
    // ok, perturbed parameters
    {{0x1.3df54ap+0f, 0x1.17d314p+1f, 0x1.f9cf4p-1f, 0x1.01ddb2p+1f},
     {0x1.d24682p+0f, 0x1.7731e4p-1f, 0x1.01ddb2p+1f, -0x1.e3655cp-3f},
     0x0p+0f,
     {0x1.972716p-5f, -0x1.fe7642p-3f, 0x1.000f18p-2f, -0x1.aca3fap-3f},
     0},
};

// paddle_ball, contact paddle: params m h0 w; q x y; t
inline constexpr State kStates_paddle_ball[] = {
    // ok, default parameters
    {{0x1p+1f, 0x0p+0f, 0x1p+0f},
     {0x1.0a3924p-4f, 0x1.589bf6p-1f},
     0x1.589bf6p-1f,
     {-0x1.6f2a6ep-4f, 0x1.34b3ep-3f},
     0},
    // ok, perturbed parameters
    {{0x1.27accp-1f, 0x1.77ce3ap-9f, 0x1.fb7cf2p-1f},
     {-0x1.834b2cp-2f, 0x1.d6a61cp-1f},
     0x1.d95a2cp-1f,
     {-0x1.172fccp+2f, -0x1.e9ca4ap+0f},
     0},
    // ok, default parameters
    {{0x1p+1f, 0x0p+0f, 0x1p+0f},
     {-0x1.0360b2p-3f, 0x1.012f2cp-1f},
     0x1.012f2cp-1f,
     {0x1.7e987p-2f, 0x1.3f2374p-3f},
     0},
    // ok, perturbed parameters
    {{0x1.286ba2p+0f, -0x1.00c76ap-6f, 0x1.fb8b8ep-1f},
     {0x1.0b8bc8p-5f, 0x1.93477ep-1f},
     0x1.9ee9eap-1f,
     {-0x1.230458p+0f, 0x1.0b1fe4p-2f},
     0},
    // ok, default parameters
    {{0x1p+1f, 0x0p+0f, 0x1p+0f},
     {0x1.a8ab9ap-1f, 0x1.19a176p-3f},
     0x1.19a176p-3f,
     {-0x1.04bc2p-6f, -0x1.f58604p-2f},
     0},
    // ok, perturbed parameters
    {{0x1.c98c2p-1f, 0x1.623beep-8f, 0x1.04b05cp+0f},
     {0x1.43906ep+0f, 0x1.d8e446p-2f},
     0x1.caf35cp-2f,
     {-0x1.03494ep-2f, -0x1.f0f4ecp-1f},
     0},
};

// compass_gait_angles (format v2: M(q)), contact heel: params mh m l a; q th_st th_sw
inline constexpr State kStates_compass_gait_angles[] = {
    // ok, default parameters
    {{0x1.4p+3f, 0x1.4p+2f, 0x1p+0f, 0x1p-1f},
     {-0x1.a07caap-2f, 0x1.a07caap-2f},
     0x0p+0f,
     {-0x1.11fe5cp+0f, 0x1.656dfcp-2f},
     0},
    // ok, perturbed parameters
    {{0x1.e654e8p+3f, 0x1.51a02p+0f, 0x1.03cf6cp+0f, 0x1.ff8a4ap-2f},
     {-0x1.b7c45ep-3f, 0x1.b7c45ep-3f},
     0x0p+0f,
     {-0x1.1f3692p+0f, 0x1.9a6418p-4f},
     0},
    // ok, default parameters
    {{0x1.4p+3f, 0x1.4p+2f, 0x1p+0f, 0x1p-1f},
     {-0x1.0f63dp-2f, 0x1.0f63dp-2f},
     0x0p+0f,
     {-0x1.0a4dcap+0f, -0x1.bf9fb8p-3f},
     0},
    // ok, perturbed parameters
    {{0x1.4944ep+2f, 0x1.388e6ep+2f, 0x1.f679f2p-1f, 0x1.fde058p-2f},
     {-0x1.5d76b2p-2f, 0x1.5d76b2p-2f},
     0x0p+0f,
     {0x1.b11452p-4f, -0x1.97bd6ep-2f},
     0},
    // ok, default parameters
    {{0x1.4p+3f, 0x1.4p+2f, 0x1p+0f, 0x1p-1f},
     {-0x1.cfaf52p-3f, 0x1.cfaf52p-3f},
     0x0p+0f,
     {0x1.0d430ap-3f, -0x1.7e9c96p-1f},
     0},
    // ok, perturbed parameters
    {{0x1.027198p+3f, 0x1.11401cp+1f, 0x1.00b3e2p+0f, 0x1.043ec4p-1f},
     {-0x1.3d239p-2f, 0x1.3d239p-2f},
     0x0p+0f,
     {-0x1.03c5aep+0f, -0x1.48be5p+1f},
     0},
    // ok, a symmetric heel strike at default parameters
    {{0x1.4p+3f, 0x1.4p+2f, 0x1p+0f, 0x1p-1f},
     {-0x1.333334p-2f, 0x1.333334p-2f},
     0x0p+0f,
     {-0x1.333334p+0f, -0x1p-1f},
     0},
    // not_approaching: state 0 with -v0
    {{0x1.4p+3f, 0x1.4p+2f, 0x1p+0f, 0x1p-1f},
     {-0x1.a07caap-2f, 0x1.a07caap-2f},
     0x0p+0f,
     {0x1.11fe5cp+0f, -0x1.656dfcp-2f},
     1},
};

// rabbit_biped (format v2: M(q)), impact set strike (heel heel_slip): params
// m_torso m_femur m_tibia l_femur l_tibia c_torso c_femur c_tibia I_torso I_femur I_tibia
// x_contact; q x_hip y_hip th_torso th_femur1 th_tibia1 th_femur2 th_tibia2
inline constexpr State kStates_rabbit_biped[] = {
    // ok, default parameters
    {{0x1.8p+3f, 0x1.b33334p+2f, 0x1.99999ap+1f, 0x1.99999ap-2f, 0x1.99999ap-2f, 0x1.eb851ep-3f,
      0x1.c28f5cp-4f, 0x1.eb851ep-3f, 0x1.547ae2p+0f, 0x1.e147aep-2f, 0x1.99999ap-3f, 0x0p+0f},
     {-0x1.7a20cep-3f, 0x1.8e0888p-1f, -0x1.89e4dep-5f, -0x1.2c2a02p-3f, -0x1.7636e2p-2f,
      0x1.21205cp-2f, 0x1.78d7d8p-3f},
     0x0p+0f,
     {0x1.a75542p+0f, 0x1.087daep+2f, -0x1.1d404cp+0f, 0x1.8e844cp+0f, 0x1.720c3ep-2f,
      -0x1.95f66cp-1f, -0x1.bc887ap-1f},
     0},
    // ok, perturbed parameters
    {{0x1.1cbc7cp+4f, 0x1.b34758p+2f, 0x1.ae5628p-1f, 0x1.95d87cp-2f, 0x1.9ced6cp-2f,
      0x1.ea3894p-3f, 0x1.c9c2d8p-4f, 0x1.eed99p-3f, 0x1.71af5ep-1f, 0x1.784aecp-3f, 0x1.c31c4ap-2f,
      -0x1.d2c67ap-7f},
     {-0x1.0617a6p-2f, 0x1.8576bp-1f, -0x1.4df15ap-3f, -0x1.513aa2p-2f, -0x1.0d177ep-2f,
      0x1.78eb6ap-2f, 0x1.fc7882p-3f},
     0x0p+0f,
     {0x1.0fcbcp-1f, 0x1.23027ap-2f, 0x1.60cbeep-5f, -0x1.3511a6p-3f, 0x1.012c42p-3f,
      0x1.9fabbap-2f, 0x1.35e8acp-1f},
     0},
    // ok, default parameters
    {{0x1.8p+3f, 0x1.b33334p+2f, 0x1.99999ap+1f, 0x1.99999ap-2f, 0x1.99999ap-2f, 0x1.eb851ep-3f,
      0x1.c28f5cp-4f, 0x1.eb851ep-3f, 0x1.547ae2p+0f, 0x1.e147aep-2f, 0x1.99999ap-3f, 0x0p+0f},
     {-0x1.2e1a7p-2f, 0x1.7c9662p-1f, -0x1.6659ecp-3f, -0x1.2db05cp-2f, -0x1.20b254p-2f,
      0x1.68d02cp-2f, 0x1.9cf7f6p-2f},
     0x0p+0f,
     {0x1.8c687ep+0f, 0x1.49b94ap-4f, 0x1.eac65p-2f, 0x1.7f3dd8p-1f, -0x1.1e3edp-3f, 0x1.fbe0dcp-3f,
      -0x1.cb48eap+0f},
     0},
    // ok, perturbed parameters
    {{0x1.dc4a0ap+1f, 0x1.eef77cp+0f, 0x1.a296dep-1f, 0x1.9f170ap-2f, 0x1.9b3902p-2f,
      0x1.e91076p-3f, 0x1.b9b84ap-4f, 0x1.f4e116p-3f, 0x1.6b5512p-1f, 0x1.55aa78p-2f,
      0x1.17d182p-4f, 0x1.3fd35ap-6f},
     {-0x1.002482p-2f, 0x1.8456c2p-1f, -0x1.e741c4p-3f, -0x1.18ffccp-2f, -0x1.978388p-2f,
      0x1.a4ded8p-2f, 0x1.160a6ep-2f},
     0x0p+0f,
     {0x1.8482a6p+0f, -0x1.7cc216p-1f, -0x1.002a2ep-2f, 0x1.6ef01cp+0f, -0x1.46faa4p-1f,
      0x1.067f58p+0f, 0x1.33a9acp-2f},
     0},
    // ok, default parameters
    {{0x1.8p+3f, 0x1.b33334p+2f, 0x1.99999ap+1f, 0x1.99999ap-2f, 0x1.99999ap-2f, 0x1.eb851ep-3f,
      0x1.c28f5cp-4f, 0x1.eb851ep-3f, 0x1.547ae2p+0f, 0x1.e147aep-2f, 0x1.99999ap-3f, 0x0p+0f},
     {-0x1.f1a08ap-3f, 0x1.85eacp-1f, 0x1.801b12p-5f, -0x1.557128p-2f, -0x1.abcc36p-3f,
      0x1.64926cp-2f, 0x1.13f3c6p-2f},
     0x0p+0f,
     {-0x1.06a1f6p+1f, -0x1.156c68p+1f, -0x1.a3b70cp+0f, 0x1.64433cp+1f, 0x1.9c9d78p+1f,
      0x1.0d6778p-2f, -0x1.a01a9p-2f},
     0},
    // ok, perturbed parameters
    {{0x1.af1afp+3f, 0x1.2ce29cp+4f, 0x1.326eb6p+2f, 0x1.940d42p-2f, 0x1.96ca6p-2f, 0x1.e5077ep-3f,
      0x1.c8a3eep-4f, 0x1.ed22f2p-3f, 0x1.16bfecp+2f, 0x1.045044p-1f, 0x1.8f8536p-1f,
      0x1.0f9734p-6f},
     {-0x1.d95c6cp-3f, 0x1.7abc0ep-1f, -0x1.0bd768p-3f, -0x1.269464p-2f, -0x1.01a43cp-2f,
      0x1.fc1b8ap-2f, 0x1.35c0dcp-3f},
     0x0p+0f,
     {0x1.d1d7fp-2f, 0x1.ba3586p-1f, -0x1.161c3ep+0f, 0x1.bd85fcp-1f, -0x1.e4de02p-3f,
      -0x1.f63bap-2f, 0x1.ce3e6cp-3f},
     0},
    // not_approaching: state 0's configuration, the hip rising and moving back
    {{0x1.8p+3f, 0x1.b33334p+2f, 0x1.99999ap+1f, 0x1.99999ap-2f, 0x1.99999ap-2f, 0x1.eb851ep-3f,
      0x1.c28f5cp-4f, 0x1.eb851ep-3f, 0x1.547ae2p+0f, 0x1.e147aep-2f, 0x1.99999ap-3f, 0x0p+0f},
     {-0x1.7a20cep-3f, 0x1.8e0888p-1f, -0x1.89e4dep-5f, -0x1.2c2a02p-3f, -0x1.7636e2p-2f,
      0x1.21205cp-2f, 0x1.78d7d8p-3f},
     0x0p+0f,
     {-0x1p-1f, 0x1p+0f, 0x0p+0f, 0x0p+0f, 0x0p+0f, 0x0p+0f, 0x0p+0f},
     1},
};

}  // namespace cortex_m4
