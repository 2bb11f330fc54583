// @file embedded_make_states.cpp: writes examples/cortex_m4/states.hpp, the impact states the
// Cortex-M4 firmware and the host comparison share, as exact float constants.
//
// Each random state is built in double from the generated model and then rounded to float:
// parameters near the defaults (rounded first, so the rest is built for the float values);
// positions (anywhere, or around a walking posture for the bipeds) by minimum-norm
// Gauss-Newton steps onto {f = 0, phi_j = 0 for the closed contacts}; velocities projected onto
// {C v + c = 0} at the rounded positions and, for one contact, shifted along the projected
// contact normal until the contact approaches. Rounding leaves relative
// residuals of about FLT_EPSILON / 2, which embedded_compare checks. A few hand-made states add
// the other statuses (not_approaching, non_finite_input, degenerate), the README's cradle and a
// symmetric heel strike of the compass gait. Which parameters are masses (scaled by up to 4, the
// others moved by 2 %) is listed per routine and checked against the masses, or for a model in
// generalized coordinates (format v2) against M(q): see check_mass_parameters.
//
// Usage: embedded_make_states > examples/cortex_m4/states.hpp
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "compass_gait_angles.hpp"
#include "double_pendulum_wall.hpp"
#include "model_adapter.hpp"  // for_each_parameter, mass_parameters
#include "model_eval.hpp"
#include "newtons_cradle.hpp"
#include "paddle_ball.hpp"
#include "pendulum_slanted_wall.hpp"
#include "rabbit_biped.hpp"
#include "skate_wall.hpp"

namespace {

using embedded_test::Eval;

// the array sizes of cortex_m4::State: parameters (rabbit_biped has 12), coordinates
constexpr std::size_t kMaxParameters = 12, kMaxCoordinates = 8;
constexpr float kFloatEps = std::numeric_limits<float>::epsilon();

// ImpactStatus values (the firmware compares the int)
constexpr int kOk = 0, kNotApproaching = 1, kDegenerate = 2, kNonFinite = 3;

// One state as it is written out: float values, the expected status and a comment.
struct FloatState {
  std::vector<float> params, q, v0;
  float t = 0;
  int expected = kOk;
  std::string note;
};

// Portable random numbers: mt19937_64 is fully specified, the <random> distributions are not.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  // uniform in [lo, hi)
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  // standard normal (Box-Muller)
  double normal() {
    const double r = std::sqrt(-2.0 * std::log1p(-uniform(0, 1)));
    return r * std::cos(6.283185307179586 * uniform(0, 1));
  }

 private:
  std::mt19937_64 engine_;
};

// x rounded to float and back: the value both platforms compute with
double to_float(double x) { return static_cast<double>(static_cast<float>(x)); }

// Eigen vector of x[0..n)
Eigen::VectorXd vec(const double* x, std::size_t n) {
  return Eigen::Map<const Eigen::VectorXd>(x, static_cast<Eigen::Index>(n));
}

// the rows [f; phi_j] and their Jacobian [G; b_j] at (q, t)
template <typename Model>
void position_rows(const std::vector<std::size_t>& contacts, const Eigen::VectorXd& q, double t,
                   const typename Eval<Model>::Params& p, Eigen::VectorXd& F,
                   Eigen::MatrixXd& jac) {
  using E = Eval<Model>;
  constexpr std::size_t n = E::n, k = E::holonomic;
  const auto m = static_cast<Eigen::Index>(k + contacts.size());
  F.resize(m);
  jac.resize(m, static_cast<Eigen::Index>(n));
  const std::array<double, k + 1> f = E::residuals(q.data(), t, p);
  std::array<double, E::rows * n + 1> C{};
  std::array<double, E::rows + 1> c{};
  E::bilateral(q.data(), t, p, C.data(), c.data());  // the first k rows are the gradients
  for (std::size_t a = 0; a < k; ++a) {
    F(static_cast<Eigen::Index>(a)) = f[a];
    jac.row(static_cast<Eigen::Index>(a)) = vec(&C[a * n], n).transpose();
  }
  for (std::size_t j = 0; j < contacts.size(); ++j) {
    std::array<double, n> b{};
    E::gradient(contacts[j], q.data(), t, p, b.data());
    F(static_cast<Eigen::Index>(k + j)) = E::phi(contacts[j], q.data(), t, p);
    jac.row(static_cast<Eigen::Index>(k + j)) = vec(b.data(), n).transpose();
  }
}

// the minimum-norm least-squares solution x of A x = r
Eigen::VectorXd min_norm_solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& r) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(A, Eigen::ComputeThinU | Eigen::ComputeThinV).solve(r);
}

// projects q onto the closed contacts' manifold; false when Gauss-Newton does not converge
template <typename Model>
bool project_positions(const std::vector<std::size_t>& contacts, Eigen::VectorXd& q, double t,
                       const typename Eval<Model>::Params& p) {
  Eigen::VectorXd F;
  Eigen::MatrixXd jac;
  for (int it = 0; it < 50; ++it) {
    position_rows<Model>(contacts, q, t, p, F, jac);
    const double scale = std::max(q.norm(), 1.0) * jac.rowwise().norm().maxCoeff();
    if (!std::isfinite(F.norm()) || !(q.norm() < 1e3)) return false;
    if (F.cwiseAbs().maxCoeff() <= 1e-15 * scale) return true;
    q += min_norm_solve(jac, -F);
  }
  return false;
}

// One model's routine: which contacts it closes and which parameters are masses (or inertias).
struct Spec {
  const char* array;  // the name of its states array
  const char* title;  // comment over the array
  std::vector<std::size_t> contacts;
  std::vector<std::size_t> mass_parameters;
  std::uint64_t seed;
  std::size_t count;  // random admissible states
  // the positions are drawn around `posture` (0 where empty) with this standard deviation
  std::vector<double> posture = {};
  double spread = 1.5;
};

// exits unless every parameter that `spec` lists as a mass is one by the typed suites' test
// (model_adapter.hpp, mass_parameters): it changes masses(params), or for a format v2 model
// M(q), and none of the constraints and contacts. The list may leave out a length that the test
// counts (compass_gait_angles' a, rabbit_biped's c_*: they place masses only, the contacts do
// not see them): such lengths are moved by 2 % like the others, not scaled like masses.
template <typename Model>
void check_mass_parameters(const Spec& spec) {
  const auto is_mass = impactgen_test::mass_parameters<impactgen_test::TestModel<Model>>();
  for (const std::size_t j : spec.mass_parameters) {
    if (j < is_mass.size() && is_mass[j]) continue;
    std::fprintf(stderr, "%s: parameter %zu is not a mass of the model\n", spec.array, j);
    std::exit(1);
  }
}

// `spec.count` random admissible states of the model (see the file comment)
template <typename Model>
std::vector<FloatState> random_states(const Spec& spec) {
  check_mass_parameters<Model>(spec);
  using E = Eval<Model>;
  constexpr std::size_t n = E::n, rows = E::rows;
  Random rng(spec.seed);
  std::vector<FloatState> out;
  for (int attempt = 0; out.size() < spec.count && attempt < 1000; ++attempt) {
    FloatState s;
    const bool perturbed = out.size() % 2 == 1;
    typename E::Params p{};
    std::size_t index = 0;
    impactgen_test::for_each_parameter<Model::kNumParameters>(p, [&](double& x) {
      bool mass = false;
      for (const std::size_t j : spec.mass_parameters) mass = mass || j == index;
      ++index;
      if (perturbed && mass) x *= std::exp(rng.uniform(-std::log(4.0), std::log(4.0)));
      if (perturbed && !mass)
        x = x != 0 ? x * (1 + rng.uniform(-0.02, 0.02)) : rng.uniform(-0.02, 0.02);
      x = to_float(x);
      s.params.push_back(static_cast<float>(x));
    });
    const double t = Model::kUsesTime ? to_float(rng.uniform(0, 1)) : 0;
    s.t = static_cast<float>(t);
    // positions
    Eigen::VectorXd q(n);
    for (std::size_t i = 0; i < n; ++i)
      q(static_cast<Eigen::Index>(i)) =
          (i < spec.posture.size() ? spec.posture[i] : 0) + spec.spread * rng.normal();
    if (!project_positions<Model>(spec.contacts, q, t, p)) continue;
    for (auto& x : q) x = to_float(x);
    bool penetrating = false;  // another contact of the model must not be violated
    for (std::size_t j = 0; j < Model::kNumContacts; ++j)
      if (std::find(spec.contacts.begin(), spec.contacts.end(), j) == spec.contacts.end())
        penetrating = penetrating || E::phi(j, q.data(), t, p) < 0;
    if (penetrating) continue;
    // velocities: onto C v + c = 0 at the rounded positions
    std::array<double, rows * n + 1> Cd{};
    std::array<double, rows + 1> cd{};
    E::bilateral(q.data(), t, p, Cd.data(), cd.data());
    const Eigen::MatrixXd C =
        Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            Cd.data(), static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(n));
    const Eigen::VectorXd c = vec(cd.data(), rows);
    const double speed = std::exp(rng.uniform(-1, 1));
    Eigen::VectorXd v(n);
    for (std::size_t i = 0; i < n; ++i) v(static_cast<Eigen::Index>(i)) = speed * rng.normal();
    if (rows > 0) {
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(C);
      const Eigen::VectorXd& sv = svd.singularValues();
      if (!(sv(sv.size() - 1) > 1e-2 * sv(0))) continue;  // keep cond(C) <= 100
      v -= min_norm_solve(C, C * v + c);
    }
    // the contacts' normal velocities
    std::vector<double> gamma;
    std::vector<Eigen::VectorXd> normals;
    for (const std::size_t j : spec.contacts) {
      std::array<double, n> b{};
      const double offset = E::gradient(j, q.data(), t, p, b.data());
      normals.push_back(vec(b.data(), n));
      gamma.push_back(normals.back().dot(v) + offset);
    }
    if (spec.contacts.size() == 1) {
      // shift along the normal's admissible part Pb (C Pb = 0, b . Pb = |Pb|^2)
      Eigen::VectorXd Pb = normals[0];
      if (rows > 0) Pb -= min_norm_solve(C, C * Pb);
      if (!(Pb.norm() > 0.1 * normals[0].norm())) continue;  // hardly strikeable: skip
      if (gamma[0] > -0.2 * Pb.norm() * v.norm())
        v -= ((gamma[0] + 0.5 * Pb.norm() * v.norm()) / Pb.squaredNorm()) * Pb;
    } else {
      bool approaching = false;
      for (const double g : gamma) approaching = approaching || g < 0;
      if (!approaching) v = -v;  // the cradle has no offsets: -v approaches where v separated
    }
    for (auto& x : v) x = to_float(x);
    const embedded_test::Admissibility a =
        embedded_test::admissibility<Model>(spec.contacts, q.data(), t, v.data(), p);
    if (!(a.positions <= 2 * kFloatEps) || !(a.velocities <= 2 * kFloatEps) ||
        !(a.approach < -1e-3))
      continue;
    for (std::size_t i = 0; i < n; ++i) {
      s.q.push_back(static_cast<float>(q(static_cast<Eigen::Index>(i))));
      s.v0.push_back(static_cast<float>(v(static_cast<Eigen::Index>(i))));
    }
    s.note = std::string("ok, ") + (perturbed ? "perturbed" : "default") + " parameters";
    out.push_back(s);
  }
  if (out.size() < spec.count) {
    std::fprintf(stderr, "%s: only %zu admissible states\n", spec.array, out.size());
    std::exit(1);
  }
  return out;
}

// the default parameters of the model, as floats
template <typename Model>
std::vector<float> default_parameters() {
  std::vector<float> out;
  typename Model::template Parameters<float> p{};
  impactgen_test::for_each_parameter<Model::kNumParameters>(p, [&](float& x) { out.push_back(x); });
  return out;
}

// a float as an exact C++ literal (hexadecimal), NaN by name
std::string literal(float x) {
  if (std::isnan(x)) return "std::numeric_limits<float>::quiet_NaN()";
  char text[64];
  std::snprintf(text, sizeof text, "%af", static_cast<double>(x));
  return text;
}

// "{a, b, ...}" of the values, packed as clang-format packs them (ColumnLimit 100): the list
// opens at column 5 of print_array's lines, its values wrap greedily to column 6 (12 parameters
// do not fit one line), and a list ends with "},"
std::string list(const std::vector<float>& values) {
  constexpr std::size_t kColumnLimit = 100, kFirstColumn = 6;
  std::string s = "{";
  std::size_t column = kFirstColumn;  // where the next character goes
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string item = literal(values[i]);
    const std::size_t trail = i + 1 < values.size() ? 1 : 2;  // "," or "},"
    if (i > 0 && column + 2 + item.size() + trail > kColumnLimit) {
      s += ",\n" + std::string(kFirstColumn, ' ');
      column = kFirstColumn;
    } else if (i > 0) {
      s += ", ";
      column += 2;
    }
    s += item;
    column += item.size();
  }
  return s + "}";
}

// prints one states array (a title of several lines holds "\n// " between them)
void print_array(const Spec& spec, const std::vector<FloatState>& states) {
  std::printf("\n// %s\ninline constexpr State %s[] = {\n", spec.title, spec.array);
  for (const FloatState& s : states) {
    if (s.params.size() > kMaxParameters || s.q.size() > kMaxCoordinates) std::exit(1);
    std::printf("    // %s\n    {%s,\n     %s,\n     %s,\n     %s,\n     %d},\n", s.note.c_str(),
                list(s.params).c_str(), list(s.q).c_str(), literal(s.t).c_str(), list(s.v0).c_str(),
                s.expected);
  }
  std::printf("};\n");
}

// The routines' states: array name, comment, closed contacts, mass parameters, seed, count.
const Spec kDoublePendulum{
    "kStates_double_pendulum_wall",
    "double_pendulum_wall, contact wall: params m1 m2 l1 l2 d; q x1 y1 x2 y2",
    {0},
    {0, 1},
    1,
    6};
const Spec kSlantedWall{"kStates_pendulum_slanted_wall",
                        "pendulum_slanted_wall, contact wall: params m l nx ny c; q x y",
                        {0},
                        {0},
                        2,
                        6};
const Spec kCradle{"kStates_newtons_cradle",
                   "newtons_cradle, impact set cradle (c01 c12 c23 c34): params m r; q x0..x4",
                   {0, 1, 2, 3},
                   {0},
                   3,
                   5};
const Spec kSkate{"kStates_skate_wall",
                  "skate_wall, contact wall: params m1 m2 l d; q x1 y1 x2 y2",
                  {0},
                  {0, 1},
                  4,
                  6};
const Spec kPaddle{
    "kStates_paddle_ball", "paddle_ball, contact paddle: params m h0 w; q x y; t", {0}, {0}, 5, 6};
const Spec kCompassGait{
    "kStates_compass_gait_angles",
    "compass_gait_angles (format v2: M(q)), contact heel: params mh m l a; q th_st th_sw",
    {0},
    {0, 1},
    6,
    6,
    {-0.3, 0.3},  // the stance leg behind the hip, the swing leg ahead
    0.1};
const Spec kRabbit{"kStates_rabbit_biped",
                   "rabbit_biped (format v2: M(q)), impact set strike (heel heel_slip): params\n"
                   "// m_torso m_femur m_tibia l_femur l_tibia c_torso c_femur c_tibia I_torso "
                   "I_femur I_tibia\n// x_contact; q x_hip y_hip th_torso th_femur1 th_tibia1 "
                   "th_femur2 th_tibia2",
                   {0, 1},
                   {0, 1, 2, 8, 9, 10},
                   7,
                   6,
                   // the torso leaning forward, the stance leg (1) behind the hip, the swing
                   // foot (2) ahead of it at x = x_hip + 0.27 on the ground
                   {-0.27, 0.75, -0.1, -0.3, -0.35, 0.45, 0.25},
                   0.1};

}  // namespace

// writes states.hpp to stdout
int main() {
  std::printf(
      "// @file states.hpp: the impact states of the Cortex-M4 example, shared by the firmware\n"
      "// (impacts.cpp) and the host comparison (tests/embedded/embedded_compare.cpp) as exact\n"
      "// float constants, so that both compute from bit-identical inputs. Written by\n"
      "// tests/embedded/embedded_make_states (build target embedded_make_states): do not edit.\n"
      "#pragma once\n\n#include <limits>\n\nnamespace cortex_m4 {\n\n"
      "// One input of a routine: its model's parameters (model-file order), positions q, time t\n"
      "// (models that use it), velocities v0, and the ImpactStatus value it must return. Random\n"
      "// states are admissible up to the rounding to float (relative residuals <= FLT_EPSILON).\n"
      "struct State {\n  float params[%zu];\n  float q[%zu];\n  float t;\n  float v0[%zu];\n"
      "  int expected;\n};\n",
      kMaxParameters, kMaxCoordinates, kMaxCoordinates);

  // double pendulum: random states, then the other statuses
  std::vector<FloatState> states = random_states<double_pendulum_wall::Model>(kDoublePendulum);
  FloatState s = states[0];  // moving away from the wall
  for (float& x : s.v0) x = -x;
  s.expected = kNotApproaching;
  s.note = "not_approaching: state 0 with -v0";
  states.push_back(s);
  s = states[0];
  s.q[0] = std::numeric_limits<float>::quiet_NaN();
  s.expected = kNonFinite;
  s.note = "non_finite_input: state 0 with x1 = NaN";
  states.push_back(s);
  // both rods along x, the lower bob on the wall x = d = 3: the wall's normal lies in the span
  // of the rods' normals, no admissible velocity can strike it; v0 is not admissible
  s.params = default_parameters<double_pendulum_wall::Model>();
  s.params[4] = 3;
  s.q = {1, 0, 3, 0};
  s.v0 = {0, 0, 1, 0};
  s.expected = kDegenerate;
  s.note = "degenerate: the wall's normal in the span of the rods' (v0 not admissible)";
  states.push_back(s);
  print_array(kDoublePendulum, states);

  print_array(kSlantedWall, random_states<pendulum_slanted_wall::Model>(kSlantedWall));

  // the cradle: the README's worked example (exact in float), random states, all separating
  FloatState readme;
  readme.params = default_parameters<newtons_cradle::Model>();
  readme.q = {0, 2, 4, 6, 8};
  readme.v0 = {1, 0, 0, 0, 0};
  readme.note = "ok, the README's cradle: the first ball moving at 1";
  states = {readme};
  for (const FloatState& r : random_states<newtons_cradle::Model>(kCradle)) states.push_back(r);
  readme.v0 = {0, 0.25f, 0.5f, 0.75f, 1};
  readme.expected = kNotApproaching;
  readme.note = "not_approaching: every contact separating";
  states.push_back(readme);
  print_array(kCradle, states);

  print_array(kSkate, random_states<skate_wall::Model>(kSkate));
  print_array(kPaddle, random_states<paddle_ball::Model>(kPaddle));

  // the compass gait: random states, a symmetric heel strike (th_sw = -th_st: phi = 0 exactly;
  // the hip moving forward, th_st decreasing, and the swing leg retracting), and state 0
  // separating
  states = random_states<compass_gait_angles::Model>(kCompassGait);
  FloatState strike;
  strike.params = default_parameters<compass_gait_angles::Model>();
  strike.q = {-0.3f, 0.3f};
  strike.v0 = {-1.2f, -0.5f};
  strike.note = "ok, a symmetric heel strike at default parameters";
  states.push_back(strike);
  s = states[0];
  for (float& x : s.v0) x = -x;
  s.expected = kNotApproaching;
  s.note = "not_approaching: state 0 with -v0";
  states.push_back(s);
  print_array(kCompassGait, states);

  // RABBIT: random states, then both contacts separating (the hip rising and moving back)
  states = random_states<rabbit_biped::Model>(kRabbit);
  s = states[0];
  s.v0 = {-0.5f, 1, 0, 0, 0, 0, 0};
  s.expected = kNotApproaching;
  s.note = "not_approaching: state 0's configuration, the hip rising and moving back";
  states.push_back(s);
  print_array(kRabbit, states);
  std::printf("\n}  // namespace cortex_m4\n");
  return 0;
}
