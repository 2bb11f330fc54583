// @file test_multi_contact.cpp: tests of multi_contact_impact (the generic two-phase law).
// Long on purpose (~980 lines): the exact textbook cases, the properties over random scenes and
// the failure statuses of one routine, sharing one set of scene builders.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fixture.hpp"
#include "impactgen/generic_impact.hpp"
#include "impactgen/multi_contact.hpp"

namespace impactgen {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using impactgen_test::rows;
using impactgen_test::vec;

constexpr double kEps = std::numeric_limits<double>::epsilon();

// returns |v|_M = sqrt(v^T M v)
double mnorm(const VectorXd& m, const VectorXd& v) { return std::sqrt(m.dot(v.cwiseAbs2())); }

// ---------------------------------------------------------------------------------------------
// The exact cases file.

// returns the value of an exact number written "p/q" or "p" (correctly rounded: one division)
double fraction(const std::string& s) {
  const auto slash = s.find('/');
  if (slash == std::string::npos) return static_cast<double>(std::stoll(s));
  return static_cast<double>(std::stoll(s.substr(0, slash))) /
         static_cast<double>(std::stoll(s.substr(slash + 1)));
}

// returns a flat vector of the fractions in a JSON array (nested arrays are flattened in order:
// point i, coordinate j -> q[dim i + j])
VectorXd fractions(const nlohmann::json& j) {
  std::vector<double> out;
  // appends the fractions of x in order
  std::function<void(const nlohmann::json&)> walk = [&](const nlohmann::json& x) {
    if (x.is_array()) {
      for (const auto& y : x) walk(y);
    } else {
      out.push_back(fraction(x.get<std::string>()));
    }
  };
  walk(j);
  return Eigen::Map<VectorXd>(out.data(), static_cast<Index>(out.size()));
}

// returns the parsed exact cases file
nlohmann::json load_cases() {
  std::ifstream in(std::string(IMPACTGEN_TEST_DATA_DIR) + "/exact_impacts.json");
  EXPECT_TRUE(in.good()) << "cannot open exact_impacts.json";
  return nlohmann::json::parse(in);
}

// Bilateral rows C, offsets c, contact rows B and offsets b0 of a case, derived by hand from its
// 'bilateral' / 'unilateral' expressions at its 'positions' (gradients exactly as written, so
// that kappa and lambda multiply them as in the file).
struct HandModel {
  MatrixXd C;
  VectorXd c;
  MatrixXd B;
  VectorXd b0;
};

// returns the hand-derived model of the named case, or std::nullopt if the case is unknown
std::optional<HandModel> hand_model(const std::string& name) {
  HandModel h;
  if (name == "a_ball_floor") {
    // phi = q1 >= 0: B = [0, 1]
    h.C = MatrixXd(0, 2);
    h.B = rows(2, {{0, 1}});
  } else if (name == "b_pendulum_wall") {
    // f = q0^2 + q1^2 - 1 at (3/5, -4/5): grad f = (6/5, -8/5);
    // phi = -12 q0/13 + 5 q1/13 + 56/65: B = [-12/13, 5/13]
    h.C = rows(2, {{6.0 / 5, -8.0 / 5}});
    h.B = rows(2, {{-12.0 / 13, 5.0 / 13}});
  } else if (name == "d_dumbbell_one_end") {
    // f = (q2 - q0)^2 + (q3 - q1)^2 - 1 at P1 = (0, 0), P2 = (4/5, 3/5):
    // grad f = (-2 dx, -2 dy, 2 dx, 2 dy) with (dx, dy) = (4/5, 3/5); phi = q1: B = [0, 1, 0, 0]
    h.C = rows(4, {{-8.0 / 5, -6.0 / 5, 8.0 / 5, 6.0 / 5}});
    h.B = rows(4, {{0, 1, 0, 0}});
  } else if (name == "f_cradle_3_100") {
    // phi1 = -q0 + q1 - 2, phi2 = -q1 + q2 - 2
    h.C = MatrixXd(0, 3);
    h.B = rows(3, {{-1, 1, 0}, {0, -1, 1}});
  } else if (name == "g_sphere_plane") {
    // f = |q|^2 - 25 at (3, 0, 4): grad f = (6, 0, 8); phi = q0 + 2 q2 - 11: B = [1, 0, 2]
    h.C = rows(3, {{6, 0, 8}});
    h.B = rows(3, {{1, 0, 2}});
  } else if (name == "h_paddle") {
    // phi = q1 - t: B = [0, 1], b0 = dphi/dt = -1
    h.C = MatrixXd(0, 2);
    h.B = rows(2, {{0, 1}});
    h.b0 = vec({-1});
  } else if (name == "i_obtuse_corner") {
    // phi1 = -3 q0/5 + 4 q1/5, phi2 = q1
    h.C = MatrixXd(0, 2);
    h.B = rows(2, {{-3.0 / 5, 4.0 / 5}, {0, 1}});
  } else {
    return std::nullopt;
  }
  h.c = VectorXd::Zero(h.C.rows());
  if (h.b0.size() == 0) h.b0 = VectorXd::Zero(h.B.rows());
  return h;
}

// returns B P B^T by the normal equations (test-only, exact scenes are well conditioned)
MatrixXd delassus(const HandModel& h, const VectorXd& m) {
  const MatrixXd minv = m.cwiseInverse().asDiagonal();
  MatrixXd P = minv;
  if (h.C.rows() > 0) {
    const MatrixXd a = h.C * minv * h.C.transpose();
    P -= minv * h.C.transpose() * a.fullPivLu().solve(h.C * minv);
  }
  return h.B * P * h.B.transpose();
}

// expects |actual - expected|_inf <= tol
void expect_close(const VectorXd& actual, const VectorXd& expected, double tol,
                  const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  if (actual.size() == 0) return;
  EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), tol)
      << what << "\n actual   " << actual.transpose() << "\n expected " << expected.transpose();
}

// returns the tolerance for a result of the exact scenes: the scenes are well conditioned
// (cond(J) = 1 for one bilateral row, cond(D) <= 9, sin^2 of every contact angle to span C
// >= 0.03, i.e. kappa = cond(J) / sin <= 6) and every input carries one rounding, so results
// are correct to a few kappa eps of their magnitude; 64 eps max(1, |x|) leaves a margin.
double exact_tol(const VectorXd& expected) {
  return 64 * kEps * std::max(1.0, expected.size() ? expected.cwiseAbs().maxCoeff() : 0.0);
}

// Every case of exact_impacts.json against its "two_phase_lcp" block (and "moreau_e1").
TEST(MultiContactExact, AllCasesOfTheFile) {
  const nlohmann::json data = load_cases();
  ASSERT_EQ(data.at("schema").at("version").get<int>(), 1);
  int checked = 0;
  for (const auto& kase : data.at("cases")) {
    const std::string name = kase.at("name").get<std::string>();
    SCOPED_TRACE(name);
    const auto h = hand_model(name);
    ASSERT_TRUE(h.has_value()) << "no hand-derived model for case " << name;
    const Index dim = kase.at("dim").get<Index>();
    const VectorXd point_masses = fractions(kase.at("masses"));
    VectorXd m(point_masses.size() * dim);
    for (Index i = 0; i < point_masses.size(); ++i)
      m.segment(dim * i, dim).setConstant(point_masses(i));
    const VectorXd v0 = fractions(kase.at("v0"));
    ASSERT_EQ(v0.size(), m.size());
    ASSERT_EQ(h->B.rows(), static_cast<Index>(kase.at("unilateral").size()));
    ASSERT_EQ(h->C.rows(), static_cast<Index>(kase.at("bilateral").size()));

    // the hand derivation against the file's gamma0 and Delassus matrix
    const VectorXd gamma0 = fractions(kase.at("gamma0"));
    expect_close(h->B * v0 + h->b0, gamma0, exact_tol(gamma0), "gamma0 (hand-derived B, b0)");
    const VectorXd g_file = fractions(kase.at("delassus_G"));
    const MatrixXd g = delassus(*h, m);
    expect_close(Eigen::Map<const VectorXd>(g.data(), g.size()), g_file, exact_tol(g_file),
                 "delassus_G (hand-derived B, C)");

    const MultiContactImpact r = multi_contact_impact(h->C, h->c, h->B, h->b0, m, v0, 1.0);
    ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
    const auto& t = kase.at("two_phase_lcp");
    // expects a vector result to match the block's field
    const auto check = [&](const VectorXd& actual, const char* key) {
      const VectorXd expected = fractions(t.at(key));
      expect_close(actual, expected, exact_tol(expected), key);
    };
    check(r.velocities_after, "v_plus");
    check(r.u, "u_inelastic");
    check(r.lambda_phase1, "lambda_phase1");
    check(r.lambda_phase2, "lambda_phase2_correction");
    check(r.lambda_total, "lambda_unilateral_total");
    check(r.kappa, "kappa_bilateral_total");
    check(r.gamma_after, "gamma_plus");
    // expects a scalar result to match the block's field
    const auto scalar = [&](double actual, const char* key) {
      const double expected = fraction(t.at(key).get<std::string>());
      EXPECT_NEAR(actual, expected, 64 * kEps * std::max(1.0, std::abs(expected))) << key;
    };
    scalar(r.energy_before, "T0");
    scalar(r.energy_phase1, "T_u");
    scalar(r.energy_release, "T_w_release");
    scalar(r.energy_after, "T_plus");
    if (t.at("moreau_e1_equals_release_state_w").get<bool>()) {
      const VectorXd moreau = fractions(kase.at("moreau_e1").at("v_plus"));
      expect_close(r.w, moreau, exact_tol(moreau), "moreau_e1 v_plus = w");
    }
    ++checked;
  }
  EXPECT_EQ(checked, 7);
}

// The file's "two_phase_bilateral" differs from the LCP law only at the obtuse corner, where
// holding both contacts bilateral pulls (negative impulse); the LCP law never pulls.
TEST(MultiContactExact, ObtuseCornerDoesNotPull) {
  const auto h = hand_model("i_obtuse_corner");
  ASSERT_TRUE(h.has_value());
  const MultiContactImpact r =
      multi_contact_impact(h->C, h->c, h->B, h->b0, vec({1, 1}), vec({1, 0}), 1.0);
  ASSERT_EQ(r.status, ImpactStatus::ok);
  EXPECT_GE(r.lambda_total.minCoeff(), 0.0);
  EXPECT_TRUE(r.carried_impulse[0]);
  EXPECT_FALSE(r.carried_impulse[1]);
}

// ---------------------------------------------------------------------------------------------
// Hand-solved scenes.

// Newton's cradle, 5 equal balls, the first moving at 1: phase 1 moves all at 1/5 with
// Lambda1 = (4, 3, 2, 1)/5; w = 2u - v0 = (-3/5, 2/5, 2/5, 2/5, 2/5) separates every contact,
// so phase 2 is idle. (A real cradle gives (0, 0, 0, 0, 1), the sequential answer.)
TEST(MultiContactScenes, NewtonsCradleFiveBalls) {
  MatrixXd B = MatrixXd::Zero(4, 5);
  for (Index j = 0; j < 4; ++j) {
    B(j, j) = -1;
    B(j, j + 1) = 1;
  }
  const VectorXd m = VectorXd::Ones(5);
  const MultiContactImpact r = multi_contact_impact(MatrixXd(0, 5), VectorXd(0), B,
                                                    VectorXd::Zero(4), m, vec({1, 0, 0, 0, 0}));
  ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
  // exact data, cond(D) = (2 - 2 cos(4 pi/5)) / (2 - 2 cos(pi/5)) = 9.5: a few eps
  const double tol = 64 * kEps;
  expect_close(r.velocities_after, vec({-0.6, 0.4, 0.4, 0.4, 0.4}), tol, "v+");
  expect_close(r.u, VectorXd::Constant(5, 0.2), tol, "u");
  expect_close(r.lambda_phase1, vec({0.8, 0.6, 0.4, 0.2}), tol, "lambda1");
  expect_close(r.lambda_phase2, VectorXd::Zero(4), tol, "lambda2");
  expect_close(r.lambda_total, vec({1.6, 1.2, 0.8, 0.4}), tol, "lambda total");
  EXPECT_NEAR(r.energy_after, 0.5, tol);
  EXPECT_NEAR(r.energy_phase1, 0.1, tol);
  for (bool carried : r.carried_impulse) EXPECT_TRUE(carried);
  EXPECT_EQ(r.kappa.size(), 0);
}

// A cradle of 3 whose second contact is separating (v0 = (2, 0, 1/2)) but is closed by the
// inelastic phase: u = (5/6, 5/6, 5/6), Lambda1 = (7/6, 1/3); w = 2u - v0 = (-1/3, 5/3, 7/6)
// approaches at contact 2 (B w = (2, -1/2)), so the Mayer phase acts: Lambda2 = (0, 1/4),
// v+ = (-1/3, 17/12, 17/12); T0 = 17/8 > T+ = 33/16 (energy lost: a contact was separating).
TEST(MultiContactScenes, MayerPhaseActsWhenAContactWasSeparating) {
  const MatrixXd B = rows(3, {{-1, 1, 0}, {0, -1, 1}});
  const MultiContactImpact r = multi_contact_impact(
      MatrixXd(0, 3), VectorXd(0), B, VectorXd::Zero(2), VectorXd::Ones(3), vec({2, 0, 0.5}));
  ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
  const double tol = 64 * 2 * kEps;  // exact data, cond(D) = 3, magnitudes <= 2
  expect_close(r.u, VectorXd::Constant(3, 5.0 / 6), tol, "u");
  expect_close(r.lambda_phase1, vec({7.0 / 6, 1.0 / 3}), tol, "lambda1");
  expect_close(r.w, vec({-1.0 / 3, 5.0 / 3, 7.0 / 6}), tol, "w");
  expect_close(r.lambda_phase2, vec({0, 0.25}), tol, "lambda2");
  expect_close(r.velocities_after, vec({-1.0 / 3, 17.0 / 12, 17.0 / 12}), tol, "v+");
  expect_close(r.gamma_after, vec({7.0 / 4, 0}), tol, "gamma+");
  EXPECT_NEAR(r.energy_before, 17.0 / 8, tol);
  EXPECT_NEAR(r.energy_release, 17.0 / 8, tol);
  EXPECT_NEAR(r.energy_after, 33.0 / 16, tol);
  EXPECT_GT(r.iterations_phase2, 0);
}

// Per-contact restitution: the 3-cradle of the file with e = (0, 1). Lambda1 = (2/3, 1/3),
// w = u + B^T (0, 1/3) = (1/3, 0, 2/3) approaches at contact 1 (B w = (-1/3, 2/3)); phase 2:
// Lambda2 = (1/6, 0), v+ = (1/6, 1/6, 2/3), T+ = 1/4.
TEST(MultiContactScenes, PerContactRestitution) {
  const MatrixXd B = rows(3, {{-1, 1, 0}, {0, -1, 1}});
  const MultiContactImpact r =
      multi_contact_impact(MatrixXd(0, 3), VectorXd(0), B, VectorXd::Zero(2), VectorXd::Ones(3),
                           vec({1, 0, 0}), vec({0, 1}));
  ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
  const double tol = 64 * kEps;
  expect_close(r.lambda_phase1, vec({2.0 / 3, 1.0 / 3}), tol, "lambda1");
  expect_close(r.w, vec({1.0 / 3, 0, 2.0 / 3}), tol, "w");
  expect_close(r.lambda_phase2, vec({1.0 / 6, 0}), tol, "lambda2");
  expect_close(r.velocities_after, vec({1.0 / 6, 1.0 / 6, 2.0 / 3}), tol, "v+");
  expect_close(r.lambda_total, vec({2.0 / 3 + 1.0 / 6, 2.0 / 3}), tol, "lambda total");
  EXPECT_NEAR(r.energy_after, 0.25, tol);
}

// A moving bilateral constraint (bead on the line x = t, C = [1, 0], c = -1) and the floor:
// v0 = (1, -2) is admissible, v+ = (1, 2), kappa = 0. An inadmissible v0 = (3, -2) is first
// projected (u_free = (1, -2)); only the contact impulse is released: v+ = (1, 2),
// M (v+ - v0) = (-4, 8) = C^T kappa + B^T Lambda with kappa = -4, Lambda = 8 (m = 2).
TEST(MultiContactScenes, MovingBilateralConstraint) {
  const MatrixXd C = rows(2, {{1, 0}});
  const MatrixXd B = rows(2, {{0, 1}});
  const VectorXd m = vec({2, 2});
  const double tol = 64 * 8 * kEps;
  {
    const MultiContactImpact r = multi_contact_impact(C, vec({-1}), B, vec({0}), m, vec({1, -2}));
    ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
    expect_close(r.velocities_after, vec({1, 2}), tol, "v+");
    expect_close(r.kappa, vec({0}), tol, "kappa");
    expect_close(r.lambda_total, vec({8}), tol, "lambda");
  }
  {
    const MultiContactImpact r = multi_contact_impact(C, vec({-1}), B, vec({0}), m, vec({3, -2}));
    ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
    expect_close(r.u, vec({1, 0}), tol, "u");
    expect_close(r.w, vec({1, 2}), tol, "w");
    expect_close(r.velocities_after, vec({1, 2}), tol, "v+");
    expect_close(r.kappa, vec({-4}), tol, "kappa");
    expect_close(r.lambda_total, vec({8}), tol, "lambda");
  }
}

// ---------------------------------------------------------------------------------------------
// Random problems.

// A random problem: C (r x n), B (p x n), masses, an admissible v0 (C v0 + c = 0).
struct Problem {
  MatrixXd C;
  VectorXd c;
  MatrixXd B;
  VectorXd b0;
  VectorXd m;
  VectorXd v0;
};

// returns the M-orthogonal projection of v on {C v + c = 0} (complete orthogonal decomposition)
VectorXd project_bilateral(const MatrixXd& C, const VectorXd& c, const VectorXd& m,
                           const VectorXd& v) {
  if (C.rows() == 0) return v;
  const VectorXd s = m.cwiseSqrt();
  const MatrixXd J = C * s.cwiseInverse().asDiagonal();
  const Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod(J);
  const VectorXd y = s.cwiseProduct(v);
  return (y - cod.solve(J * y + c)).cwiseQuotient(s);
}

// returns argmin |v - target|_M over K = {C v + c = 0, B v + b0 >= 0} by enumerating the active
// sets (the minimiser is the projection on the affine set of its own active set, and every
// feasible projection is at least as far): independent of the LCP solver
std::optional<VectorXd> brute_force_projection(const Problem& P, const VectorXd& target) {
  const Index n = target.size(), r = P.C.rows(), p = P.B.rows();
  const VectorXd s = P.m.cwiseSqrt();
  const VectorXd yt = s.cwiseProduct(target);
  const double scale = mnorm(P.m, target) + P.c.cwiseAbs().sum() + P.b0.cwiseAbs().sum() + 1e-300;
  std::optional<VectorXd> best;
  double best_dist = std::numeric_limits<double>::infinity();
  for (std::uint32_t mask = 0; mask < (1u << p); ++mask) {
    std::vector<Index> act;
    for (Index j = 0; j < p; ++j) {
      if (mask & (1u << j)) act.push_back(j);
    }
    const Index k = r + static_cast<Index>(act.size());
    MatrixXd A(k, n);
    VectorXd off(k);
    A.topRows(r) = P.C;
    off.head(r) = P.c;
    for (std::size_t a = 0; a < act.size(); ++a) {
      A.row(r + static_cast<Index>(a)) = P.B.row(act[a]);
      off(r + static_cast<Index>(a)) = P.b0(act[a]);
    }
    VectorXd y = yt;
    if (k > 0) {
      const MatrixXd Ay = A * s.cwiseInverse().asDiagonal();
      const Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod(Ay);
      y = yt - cod.solve(Ay * yt + off);
      if ((Ay * y + off).cwiseAbs().maxCoeff() > 1e-9 * scale) continue;
    }
    const VectorXd v = y.cwiseQuotient(s);
    if (p > 0 && (P.B * v + P.b0).minCoeff() < -1e-9 * scale) continue;
    const double dist = (y - yt).norm();
    if (dist < best_dist) {
      best_dist = dist;
      best = v;
    }
  }
  return best;
}

// returns a random problem with n coordinates, r bilateral rows, p contacts; moving = nonzero
// offsets c, b0 (chosen so that a random admissible v* satisfies every contact: K is not
// empty); approaching = every contact oriented so that gamma0 <= 0
Problem random_problem(std::mt19937_64& rng, Index n, Index r, Index p, bool moving,
                       bool approaching) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Problem P;
  P.C = MatrixXd(r, n);
  P.B = MatrixXd(p, n);
  P.m = VectorXd(n);
  for (Index i = 0; i < n; ++i) P.m(i) = std::pow(10.0, uniform(rng));
  for (Index a = 0; a < r; ++a) {
    for (Index i = 0; i < n; ++i) P.C(a, i) = normal(rng);
  }
  for (Index j = 0; j < p; ++j) {
    for (Index i = 0; i < n; ++i) P.B(j, i) = normal(rng);
  }
  P.c = moving ? VectorXd(VectorXd::NullaryExpr(r, [&] { return normal(rng); }))
               : VectorXd(VectorXd::Zero(r));
  VectorXd v(n), vstar(n);
  for (Index i = 0; i < n; ++i) {
    v(i) = normal(rng);
    vstar(i) = normal(rng);
  }
  P.v0 = project_bilateral(P.C, P.c, P.m, v);
  vstar = project_bilateral(P.C, P.c, P.m, vstar);
  P.b0 = VectorXd::Zero(p);
  for (Index j = 0; j < p; ++j) {
    if (moving) {
      // gamma_j(v*) = slack * |b_j.(v* - v0)| >= 0; approaching: gamma_j(v0) < 0 as well
      if (approaching && P.B.row(j).dot(vstar - P.v0) < 0) P.B.row(j) *= -1;
      const double gap = std::abs(P.B.row(j).dot(vstar - P.v0));
      P.b0(j) = -P.B.row(j).dot(vstar) + 0.9 * (0.5 + 0.5 * uniform(rng)) * gap;
    } else if (approaching && P.B.row(j).dot(P.v0) > 0) {
      P.B.row(j) *= -1;
    }
  }
  return P;
}

// returns the problem's data at full precision (to reproduce a failure)
std::string describe(const Problem& P) {
  std::ostringstream os;
  const Eigen::IOFormat f(17);
  os << "C\n"
     << P.C.format(f) << "\nc " << P.c.transpose().format(f) << "\nB\n"
     << P.B.format(f) << "\nb0 " << P.b0.transpose().format(f) << "\nm "
     << P.m.transpose().format(f) << "\nv0 " << P.v0.transpose().format(f) << "\n";
  return os.str();
}

// Residuals used by the property checks, all dimensionless (velocity-like quantities over the
// velocity scale |E_j| |v0|_M, E_j = B_j M^-1/2, which bounds |gamma_j|).
struct PhaseCheck {
  double complementarity = 0;  // max_j |min(Lambda_j |E_j|, g_j)| / scale_j
  double penetration = 0;      // max_j max(0, -g_j) / scale_j
};

// returns the complementarity and penetration residuals of one phase (impulses lambda,
// normal velocities g at its end)
PhaseCheck phase_check(const Problem& P, const VectorXd& lambda, const VectorXd& g, double vscale) {
  PhaseCheck out;
  const VectorXd inv_sqrt_m = P.m.cwiseSqrt().cwiseInverse();
  for (Index j = 0; j < P.B.rows(); ++j) {
    const double e = P.B.row(j).cwiseProduct(inv_sqrt_m.transpose()).norm();
    const double scale = e * vscale + std::abs(P.b0(j));
    out.complementarity =
        std::max(out.complementarity, std::abs(std::min(lambda(j) * e, g(j))) / scale);
    out.penetration = std::max(out.penetration, std::max(0.0, -g(j)) / scale);
    EXPECT_GE(lambda(j), 0.0);
  }
  return out;
}

// Properties over random problems (fixed seed): complementarity in both phases, no penetration,
// bilateral rows held, the impulse balance, agreement with a brute-force projection, energy
// never increasing for fixed constraints (any e), conserved for e = 1 when no contact was
// separating (then every contact that carried impulse reverses its normal velocity), and
// e = 0 giving v+ = u. Sizes n = 2..8, r < n, p = 1..5, so p > n - r happens (singular D).
//
// Tolerances. The LCPs are solved to a scaled natural residual <= 256 (p + 1) eps and the
// bilateral step is backward stable, but the residuals here are measured in velocity units and
// inherit the conditioning of the impulses: jammed configurations (contacts positively spanning
// a low-dimensional tangent space, p > n - r) need impulses much larger than the velocity change
// they cause, and their cancellation costs eps |D| |Lambda|. Measured worst cases: ~1e3 eps over
// the 2000 trials of this seed (printed below), ~4e5 eps over 2e5 trials of other seeds and
// sizes up to n = 14, p = 10; the bound 1e6 eps (2.2e-10) covers both. The brute-force
// projection is exact only to its 1e-9 feasibility filter (worst gap measured 8e-9 over 2e5
// trials), so it is compared at 1e-7 relative.
TEST(MultiContactProperties, RandomProblems) {
  std::mt19937_64 rng(20240917);
  std::uniform_int_distribution<int> pick(0, 1 << 20);
  const double tol = 1e6 * kEps;
  double worst_comp = 0, worst_pen = 0, worst_energy = 0, worst_bf = 0;
  int cases = 0, conserved_cases = 0, phase2_active = 0, relaxed = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Index n = 2 + pick(rng) % 7;
    const Index r = pick(rng) % n;
    const Index p = 1 + pick(rng) % 5;
    const bool moving = trial % 4 == 3;
    const bool approaching = trial % 2 == 0;
    const Problem P = random_problem(rng, n, r, p, moving, approaching);
    const double e = std::array<double, 3>{0.0, 0.5, 1.0}[static_cast<std::size_t>(trial % 3)];
    const MultiContactImpact res = multi_contact_impact(P.C, P.c, P.B, P.b0, P.m, P.v0, e);
    const VectorXd gamma0 = P.B * P.v0 + P.b0;
    if ((gamma0.array() >= 0).all()) {
      EXPECT_EQ(res.status, ImpactStatus::not_approaching);
      EXPECT_EQ(res.velocities_after, P.v0);
      continue;
    }
    ASSERT_EQ(res.status, ImpactStatus::ok) << res.message << "\n" << describe(P) << "e " << e;
    ++cases;
    const double vscale = mnorm(P.m, P.v0) + mnorm(P.m, res.velocities_after) +
                          P.b0.cwiseAbs().sum() + P.c.cwiseAbs().sum();
    const VectorXd g1 = P.B * res.u + P.b0;
    const PhaseCheck c1 = phase_check(P, res.lambda_phase1, g1, vscale);
    const PhaseCheck c2 = phase_check(P, res.lambda_phase2, res.gamma_after, vscale);
    worst_comp = std::max({worst_comp, c1.complementarity, c2.complementarity});
    worst_pen = std::max({worst_pen, c1.penetration, c2.penetration});
    EXPECT_LE(c1.complementarity, tol);
    EXPECT_LE(c2.complementarity, tol);
    EXPECT_LE(c1.penetration, tol);
    EXPECT_LE(c2.penetration, tol);
    if (r > 0) {
      const double bil = (P.C * res.velocities_after + P.c).cwiseAbs().maxCoeff() /
                         (P.C.cwiseAbs().maxCoeff() * vscale / P.m.cwiseSqrt().minCoeff());
      EXPECT_LE(bil, tol);
    }
    // impulse balance M (v+ - v0) = C^T kappa + B^T Lambda_total, in the M^-1 norm
    const VectorXd imbalance = P.m.cwiseProduct(res.velocities_after - P.v0) -
                               P.C.transpose() * res.kappa - P.B.transpose() * res.lambda_total;
    const double impulse_scale = mnorm(P.m, res.velocities_after - P.v0) +
                                 mnorm(P.m.cwiseInverse(), P.C.transpose() * res.kappa) +
                                 mnorm(P.m.cwiseInverse(), P.B.transpose() * res.lambda_total) +
                                 vscale * kEps;
    EXPECT_LE(mnorm(P.m.cwiseInverse(), imbalance) / impulse_scale, tol);
    // brute force: u = proj_K(v0), w = u + e (u - v0), v+ = proj_K(w)
    const auto u_bf = brute_force_projection(P, P.v0);
    ASSERT_TRUE(u_bf.has_value());
    const VectorXd w_bf = *u_bf + e * (*u_bf - P.v0);
    const auto v_bf = brute_force_projection(P, w_bf);
    ASSERT_TRUE(v_bf.has_value());
    const double bf_u = mnorm(P.m, res.u - *u_bf) / vscale;
    const double bf_v = mnorm(P.m, res.velocities_after - *v_bf) / vscale;
    worst_bf = std::max({worst_bf, bf_u, bf_v});
    EXPECT_LE(bf_u, 1e-7);
    EXPECT_LE(bf_v, 1e-7);
    if (res.lambda_phase2.maxCoeff() > 0) ++phase2_active;
    relaxed += res.relaxed_phase1 || res.relaxed_phase2;
    if (e == 0) {
      EXPECT_LE(mnorm(P.m, res.velocities_after - res.u) / vscale, tol);
    }
    if (!moving) {
      const double t0 = res.energy_before;
      worst_energy = std::max(worst_energy, (res.energy_after - t0) / t0);
      EXPECT_LE(res.energy_after, t0 * (1 + tol));
      EXPECT_LE(res.energy_release, t0 * (1 + tol));
      if (e == 1 && (gamma0.array() <= 0).all()) {
        ++conserved_cases;
        EXPECT_NEAR(res.energy_after, t0, tol * t0);
        const VectorXd inv_sqrt_m = P.m.cwiseSqrt().cwiseInverse();
        for (Index j = 0; j < p; ++j) {
          if (!res.carried_impulse[static_cast<std::size_t>(j)]) continue;
          const double scale = P.B.row(j).cwiseProduct(inv_sqrt_m.transpose()).norm() * vscale;
          EXPECT_NEAR(res.gamma_after(j), -gamma0(j), tol * scale) << "contact " << j;
        }
      }
    }
  }
  std::printf(
      "random: %d impacts (%d energy-conserving, %d with an active Mayer phase, %d "
      "relaxed); worst complementarity %.2e, penetration %.2e, energy gain %.2e, "
      "brute-force gap %.2e\n",
      cases, conserved_cases, phase2_active, relaxed, worst_comp, worst_pen, worst_energy,
      worst_bf);
  EXPECT_GT(conserved_cases, 50);
  EXPECT_GT(phase2_active, 10);
}

// One contact: the law equals the one-contact routines, generic_impact (e = 1, QR) and
// two_phase_impact (any e, KKT), for an approaching contact with a moving offset. Tolerance:
// 64 n eps kappa with kappa = cond(J) / sqrt(tangent_ratio) from generic_impact (the
// one-contact conditioning; the KKT route squares it).
TEST(MultiContactProperties, OneContactEqualsGenericImpact) {
  std::mt19937_64 rng(99);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Index n = 2 + trial % 7;
    const Index k = trial % n;
    Problem P = random_problem(rng, n, k, 1, false, true);
    const double off = 0.3 * normal(rng);
    VectorXd b = P.B.row(0).transpose();
    double offset = off;
    if (b.dot(P.v0) + offset > 0) {
      b = -b;
      offset = -offset;
    }
    if (!(b.dot(P.v0) + offset < 0)) continue;
    const GenericImpact<double> g = generic_impact(P.C, b, P.m, P.v0, offset);
    ASSERT_EQ(g.status, ImpactStatus::ok);
    const MultiContactImpact r =
        multi_contact_impact(P.C, P.c, b.transpose(), vec({offset}), P.m, P.v0, 1.0);
    ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
    const double kappa = g.cond_j / std::sqrt(g.tangent_ratio);
    const double tol = 64 * static_cast<double>(n) * kEps * kappa;
    const double vscale = mnorm(P.m, P.v0) + mnorm(P.m, g.velocities_after);
    EXPECT_LE(mnorm(P.m, r.velocities_after - g.velocities_after), tol * vscale);
    // Lambda_total = -mu, kappa = -lambda (generic_impact: M (v - v0) + G^T lambda + mu b = 0)
    EXPECT_NEAR(r.lambda_total(0), -g.mu, tol * std::abs(g.mu));
    if (k > 0) {
      EXPECT_LE((r.kappa + g.multipliers).norm(),
                tol * (g.multipliers.norm() + std::abs(g.mu) * b.norm() / P.C.norm()));
    }
    const double e = uniform(rng);
    const TwoPhaseImpact<double> t = two_phase_impact(P.C, b, P.m, P.v0, e, offset);
    if (t.status != ImpactStatus::ok) continue;  // the KKT baseline may flag ill-conditioning
    const MultiContactImpact re =
        multi_contact_impact(P.C, P.c, b.transpose(), vec({offset}), P.m, P.v0, e);
    ASSERT_EQ(re.status, ImpactStatus::ok);
    EXPECT_LE(mnorm(P.m, re.velocities_after - t.velocities_after), tol * kappa * vscale);
    EXPECT_LE(mnorm(P.m, re.u - t.velocities_inelastic), tol * kappa * vscale);
  }
}

// ---------------------------------------------------------------------------------------------
// Degenerate inputs.

// returns a pendulum-like scene: a point (m = 2, 3, 1.5 per coordinate) on the sphere through
// x0 = (1, 2, 2), velocity tangent, plus the plane contact b
struct SpherePoint {
  MatrixXd C = rows(3, {{2, 4, 4}});
  VectorXd m = vec({2, 3, 1.5});
  VectorXd v0 = vec({2, -1, 0});  // C v0 = 0
};

// Duplicated contacts (the same row 2 and 3 times, and a positive multiple): D is singular and
// the impulses are not unique, but the velocities equal the single-contact result (to
// 64 eps kappa, the single contact's conditioning ~ 3 here).
TEST(MultiContactDegenerate, DuplicatedContacts) {
  const SpherePoint s;
  const VectorXd b = vec({-1, 0.5, -1});
  const MultiContactImpact one =
      multi_contact_impact(s.C, vec({0}), b.transpose(), vec({0}), s.m, s.v0);
  ASSERT_EQ(one.status, ImpactStatus::ok) << one.message;
  const double tol = 64 * 4 * kEps * mnorm(s.m, s.v0);
  for (int copies : {2, 3}) {
    MatrixXd B(copies, 3);
    for (int j = 0; j < copies; ++j) B.row(j) = b.transpose();
    const MultiContactImpact r =
        multi_contact_impact(s.C, vec({0}), B, VectorXd::Zero(copies), s.m, s.v0);
    ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
    EXPECT_LE(mnorm(s.m, r.velocities_after - one.velocities_after), tol);
    EXPECT_LE(mnorm(s.m, r.u - one.u), tol);
    EXPECT_NEAR(r.lambda_total.sum(), one.lambda_total(0), 64 * kEps * one.lambda_total(0));
  }
  {
    MatrixXd B(2, 3);
    B.row(0) = b.transpose();
    B.row(1) = 2.5 * b.transpose();
    const MultiContactImpact r =
        multi_contact_impact(s.C, vec({0}), B, VectorXd::Zero(2), s.m, s.v0);
    ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
    EXPECT_LE(mnorm(s.m, r.velocities_after - one.velocities_after), tol);
    EXPECT_NEAR(r.lambda_total(0) + 2.5 * r.lambda_total(1), one.lambda_total(0),
                64 * kEps * one.lambda_total(0));
  }
  {
    // a cradle of 3 with its two contacts duplicated: still (-1/3, 2/3, 2/3)
    const MatrixXd B = rows(3, {{-1, 1, 0}, {0, -1, 1}, {-1, 1, 0}, {0, -1, 1}});
    const MultiContactImpact r = multi_contact_impact(
        MatrixXd(0, 3), VectorXd(0), B, VectorXd::Zero(4), VectorXd::Ones(3), vec({1, 0, 0}));
    ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
    expect_close(r.velocities_after, vec({-1.0 / 3, 2.0 / 3, 2.0 / 3}), 64 * kEps, "v+");
  }
}

// A contact normal in the span of the bilateral rows cannot be struck. Not approaching (gamma
// = 0 up to rounding since C v0 = 0): it is dropped and the other contact is computed as if
// alone. Approaching (a moving contact, b0 < 0): degenerate, unstrikeable_contact.
TEST(MultiContactDegenerate, ContactNormalInBilateralSpan) {
  const SpherePoint s;
  const VectorXd b = vec({-1, 0.5, -1});
  const MultiContactImpact one =
      multi_contact_impact(s.C, vec({0}), b.transpose(), vec({0}), s.m, s.v0);
  ASSERT_EQ(one.status, ImpactStatus::ok);
  MatrixXd B(2, 3);
  B.row(0) = 0.3 * s.C.row(0);  // normal along the bilateral row
  B.row(1) = b.transpose();
  {
    const MultiContactImpact r =
        multi_contact_impact(s.C, vec({0}), B, VectorXd::Zero(2), s.m, s.v0);
    ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
    EXPECT_TRUE(r.in_bilateral_span[0]);
    EXPECT_FALSE(r.in_bilateral_span[1]);
    EXPECT_EQ(r.lambda_total(0), 0.0);
    EXPECT_FALSE(r.carried_impulse[0]);
    EXPECT_TRUE(r.carried_impulse[1]);
    EXPECT_LE(mnorm(s.m, r.velocities_after - one.velocities_after),
              64 * 4 * kEps * mnorm(s.m, s.v0));
  }
  {
    const MultiContactImpact r = multi_contact_impact(s.C, vec({0}), B, vec({-0.5, 0}), s.m, s.v0);
    EXPECT_EQ(r.status, ImpactStatus::degenerate);
    EXPECT_EQ(r.detail, MultiContactDetail::unstrikeable_contact);
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(r.velocities_after, s.v0);
    EXPECT_TRUE(r.lambda_total.allFinite());
  }
  {
    // also when it is the only contact (generic_impact says degenerate as well)
    const MultiContactImpact r =
        multi_contact_impact(s.C, vec({0}), B.topRows(1), vec({-0.5}), s.m, s.v0);
    EXPECT_EQ(r.status, ImpactStatus::degenerate);
    EXPECT_EQ(r.detail, MultiContactDetail::unstrikeable_contact);
  }
}

// Redundant bilateral rows (a duplicate, a combination, more rows than coordinates) give the
// same velocities and the same bilateral impulse C^T kappa; kappa itself is the minimum-norm
// one. Conflicting offsets on redundant rows are reported (bilateral_inconsistent).
TEST(MultiContactDegenerate, RedundantBilateralRows) {
  // a point in 3-D on two planes (a line), hitting a wall
  const MatrixXd C = rows(3, {{1, 1, 0}, {0, 1, -1}});
  const VectorXd m = vec({1, 2, 4});
  const VectorXd v0 = vec({1, -1, -1});  // C v0 = 0
  const MatrixXd B = rows(3, {{-1, 0.25, 0}});
  const MultiContactImpact base = multi_contact_impact(C, vec({0, 0}), B, vec({0}), m, v0);
  ASSERT_EQ(base.status, ImpactStatus::ok) << base.message;
  EXPECT_EQ(base.bilateral_rank, 2);
  const double tol = 64 * 8 * kEps * mnorm(m, v0);
  std::vector<MatrixXd> variants;
  variants.push_back(rows(3, {{1, 1, 0}, {0, 1, -1}, {1, 1, 0}}));
  variants.push_back(rows(3, {{1, 1, 0}, {0, 1, -1}, {0.5, 1.5, -1}}));
  variants.push_back(rows(3, {{1, 1, 0}, {0, 1, -1}, {2, 2, 0}, {1, 2, -1}, {-1, 0, -1}}));
  for (const MatrixXd& Cr : variants) {
    const MultiContactImpact r =
        multi_contact_impact(Cr, VectorXd::Zero(Cr.rows()), B, vec({0}), m, v0);
    ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
    EXPECT_EQ(r.bilateral_rank, 2);
    EXPECT_LE(mnorm(m, r.velocities_after - base.velocities_after), tol);
    EXPECT_LE((Cr.transpose() * r.kappa - C.transpose() * base.kappa).norm(),
              tol * (1 + (C.transpose() * base.kappa).norm()));
  }
  {
    // duplicate row with a conflicting offset: C v + c = 0 has no solution
    const MatrixXd Cr = rows(3, {{1, 1, 0}, {0, 1, -1}, {1, 1, 0}});
    const MultiContactImpact r = multi_contact_impact(Cr, vec({0, 0, 1}), B, vec({0}), m, v0);
    EXPECT_EQ(r.status, ImpactStatus::degenerate);
    EXPECT_EQ(r.detail, MultiContactDetail::bilateral_inconsistent);
    EXPECT_FALSE(r.solver_failure);
    EXPECT_FALSE(r.message.empty());
  }
  {
    // a zero bilateral row is harmless with a zero offset
    const MatrixXd Cr = rows(3, {{1, 1, 0}, {0, 1, -1}, {0, 0, 0}});
    const MultiContactImpact r = multi_contact_impact(Cr, vec({0, 0, 0}), B, vec({0}), m, v0);
    ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
    EXPECT_LE(mnorm(m, r.velocities_after - base.velocities_after), tol);
  }
}

// Tiny approach velocities (1e-12 .. 1e-16 of |v0|) are impacts like any other: v+ is accurate
// to a few eps of |v0| (gamma0 is formed directly and the bilateral step leaves an admissible
// v0 untouched, so the reversal is exact in relative terms for the lone contact), no NaN, and
// with a second, resting contact as well.
TEST(MultiContactDegenerate, TinyApproachVelocities) {
  for (double s : {1e-12, 1e-13, 1e-14, 1e-15, 1e-16}) {
    SCOPED_TRACE(s);
    {
      // ball on the floor
      const MultiContactImpact r = multi_contact_impact(
          MatrixXd(0, 2), VectorXd(0), rows(2, {{0, 1}}), vec({0}), vec({2, 2}), vec({1, -s}));
      ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
      EXPECT_EQ(r.velocities_after(0), 1.0);
      EXPECT_NEAR(r.velocities_after(1), s, 4 * kEps * s);
      EXPECT_NEAR(r.gamma_after(0), s, 4 * kEps * s);
      EXPECT_TRUE(r.lambda_total.allFinite());
    }
    {
      // 4 coordinates, one bilateral row (a 3-D tangent space): a tiny approach at b and a
      // resting contact (normal orthogonal to v0)
      const MatrixXd C = rows(4, {{1, 2, -1, 1}});
      const VectorXd m = vec({2, 3, 1.5, 1});
      const VectorXd base = vec({1, 0, 1, 0});  // C base = 0
      const VectorXd b = vec({-1, 0.5, -1, 0.25});
      const VectorXd t = vec({0, 1, 2, 0});  // C t = 0
      const VectorXd v0 = base + ((-s * base.norm() - b.dot(base)) / b.dot(t)) * t;
      const VectorXd e4 = vec({0, 0, 0, 1});
      const VectorXd rest = e4 - (e4.dot(v0) / v0.squaredNorm()) * v0;
      MatrixXd B(2, 4);
      B.row(0) = b.transpose();
      B.row(1) = rest.transpose();
      const MultiContactImpact r = multi_contact_impact(C, vec({0}), B, VectorXd::Zero(2), m, v0);
      if ((r.gamma_before.array() >= 0).all()) {
        EXPECT_EQ(r.status, ImpactStatus::not_approaching);
        continue;
      }
      ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
      EXPECT_TRUE(r.velocities_after.allFinite());
      EXPECT_FALSE(r.relaxed_phase1);
      // fixed constraints, no contact separating: energy conserved to rounding
      EXPECT_NEAR(r.energy_after, r.energy_before, 64 * kEps * r.energy_before);
      // the velocity change is ~ s |v0| (the contacts are far from opposed here)
      EXPECT_LE(mnorm(m, r.velocities_after - v0),
                1e2 * s * mnorm(m, v0) + 64 * kEps * mnorm(m, v0));
      EXPECT_GE(r.gamma_after.minCoeff(), -64 * kEps * B.norm() * v0.norm());
      const GenericImpact<double> g = generic_impact(C, b, m, v0);
      if (g.status == ImpactStatus::ok && r.lambda_total(1) == 0) {
        EXPECT_LE(mnorm(m, r.velocities_after - g.velocities_after), 64 * kEps * mnorm(m, v0));
      }
    }
  }
}

// A ball pinned between two opposite walls (normals b and -0.3 b: opposite only up to rounding,
// so the two normal velocities are consistent only up to rounding and the exact-arithmetic LCP
// is feasible only with q relaxed by its rounding level): the normal velocity is stopped, both
// phases reduce to the projection on b.v = 0, so v+ = u = v0 - (b.v0) M^-1 b / (b^T M^-1 b).
TEST(MultiContactDegenerate, PinnedBetweenOppositeWalls) {
  std::mt19937_64 rng(17);
  std::normal_distribution<double> normal(0.0, 1.0);
  int relaxed = 0;
  for (int trial = 0; trial < 50; ++trial) {
    VectorXd b(3), v0(3), m(3);
    for (Index i = 0; i < 3; ++i) {
      b(i) = normal(rng);
      v0(i) = normal(rng);
      m(i) = 1 + std::abs(normal(rng));
    }
    MatrixXd B(2, 3);
    B.row(0) = b.transpose();
    B.row(1) = -0.3 * b.transpose();
    const MultiContactImpact r =
        multi_contact_impact(MatrixXd(0, 3), VectorXd(0), B, VectorXd::Zero(2), m, v0);
    ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
    relaxed += r.relaxed_phase1 || r.relaxed_phase2;
    const VectorXd minv_b = b.cwiseQuotient(m);
    const VectorXd expected = v0 - (b.dot(v0) / b.dot(minv_b)) * minv_b;
    // the projection is perfectly conditioned (one contact direction): 64 eps |v0|_M
    EXPECT_LE(mnorm(m, r.velocities_after - expected), 64 * kEps * mnorm(m, v0)) << trial;
    EXPECT_LE(mnorm(m, r.u - expected), 64 * kEps * mnorm(m, v0)) << trial;
  }
  std::printf("pinned: %d of 50 needed the relaxed retry\n", relaxed);
}

// A thin wedge: floor y >= 0 and a wall at angle theta above it, the point at the apex moving
// into the closed side, v0 = (-1, 0). Exactly, the point is stopped (u = 0) and reversed,
// v+ = (1, 0), for every theta > 0. D = [[1, -cos], [-cos, 1]] has cond ~ 4 / theta^2, so the
// Delassus formulation resolves the wedge while theta^2 >> eps (error ~ eps / theta^2). For
// theta^2 < eps (theta = 1e-9, 1e-12) cos(theta) rounds to 1, D is exactly singular in double
// and the LCP infeasible at working precision although theta itself is well resolved by the
// contact rows: reported ill_conditioned (the limit of the Delassus form, which squares the
// conditioning). For theta below the rounding level of q (1e-17) the data are an
// eps-perturbation of a slot (theta = 0) where v0 is admissible, and the relaxed retry returns
// that exact answer for the perturbed data, v+ = v0, flagged relaxed_phase1.
TEST(MultiContactDegenerate, ThinWedge) {
  const VectorXd m = vec({1, 1});
  const VectorXd v0 = vec({-1, 0});
  for (double theta : {1e-2, 1e-4, 1e-6, 1e-9, 1e-12, 1e-17}) {
    SCOPED_TRACE(theta);
    const MatrixXd B = rows(2, {{0, 1}, {std::sin(theta), -std::cos(theta)}});
    const MultiContactImpact r =
        multi_contact_impact(MatrixXd(0, 2), VectorXd(0), B, VectorXd::Zero(2), m, v0);
    EXPECT_FALSE(r.velocities_after.hasNaN());
    if (theta >= 1e-6) {
      ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
      expect_close(r.velocities_after, vec({1, 0}), 64 * kEps / (theta * theta), "v+");
      expect_close(r.u, vec({0, 0}), 64 * kEps / (theta * theta), "u");
    } else if (theta >= 1e-12) {
      if (r.status == ImpactStatus::ok) {
        expect_close(r.velocities_after, vec({1, 0}), 1e-6, "v+");
      } else {
        EXPECT_EQ(r.status, ImpactStatus::degenerate);
        EXPECT_EQ(r.detail, MultiContactDetail::ill_conditioned) << r.message;
        EXPECT_EQ(r.failed_phase, 1);
      }
    } else {
      ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
      EXPECT_TRUE(r.relaxed_phase1);
      expect_close(r.velocities_after, v0, 4 * kEps, "v+");
    }
  }
}

// Incompatible contacts: opposite normals b and -b closing together with moving offsets that
// cannot both be met (b.v >= 1 and b.v <= -1): phase 1 ends on a Lemke ray -> degenerate,
// infeasible, with a message; never NaN.
TEST(MultiContactDegenerate, InfeasibleContactsAreReported) {
  {
    const MultiContactImpact r = multi_contact_impact(
        MatrixXd(0, 1), VectorXd(0), rows(1, {{1}, {-1}}), vec({-1, -1}), vec({1}), vec({0}));
    EXPECT_EQ(r.status, ImpactStatus::degenerate);
    EXPECT_EQ(r.detail, MultiContactDetail::infeasible);
    EXPECT_EQ(r.failed_phase, 1);
    EXPECT_TRUE(r.solver_failure);
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(r.velocities_after, vec({0}));
    EXPECT_TRUE(r.lambda_total.allFinite());
    EXPECT_GT(r.iterations, 0);
  }
  {
    // in 3-D with a bilateral row and a third, compatible contact
    const SpherePoint s;
    const VectorXd b = vec({-1, 0.5, -1});
    MatrixXd B(3, 3);
    B.row(0) = b.transpose();
    B.row(1) = -b.transpose();
    B.row(2) = vec({0, 1, -1}).transpose();
    const double bv = b.dot(s.v0);
    // gamma = (b.v0 - bv - 1, -b.v0 + bv - 1, ...) = (-1, -1, ...)
    const MultiContactImpact r =
        multi_contact_impact(s.C, vec({0}), B, vec({-bv - 1, bv - 1, 0}), s.m, s.v0);
    EXPECT_EQ(r.status, ImpactStatus::degenerate);
    EXPECT_EQ(r.detail, MultiContactDetail::infeasible);
    EXPECT_TRUE(r.velocities_after.allFinite());
  }
  {
    // compatible offsets (b.v >= -1 and b.v <= 1): an ordinary impact
    const MultiContactImpact r = multi_contact_impact(
        MatrixXd(0, 1), VectorXd(0), rows(1, {{1}, {-1}}), vec({1, 1}), vec({1}), vec({-3}));
    ASSERT_EQ(r.status, ImpactStatus::ok) << r.message;
    // phase 1: u = -1 (gamma1 = 0); w = 2u - v0 = 1; gamma(w) = (2, 0): v+ = 1
    EXPECT_NEAR(r.velocities_after(0), 1.0, 16 * kEps);
  }
}

// Status precedence and invalid inputs.
TEST(MultiContactDegenerate, StatusesAndInvalidInputs) {
  const MatrixXd B = rows(2, {{0, 1}});
  const VectorXd m = vec({1, 1});
  {
    const MultiContactImpact r =
        multi_contact_impact(MatrixXd(0, 2), VectorXd(0), B, vec({0}), m, vec({1, 2}));
    EXPECT_EQ(r.status, ImpactStatus::not_approaching);
    EXPECT_EQ(r.velocities_after, vec({1, 2}));
    EXPECT_EQ(r.lambda_total, vec({0}));
    EXPECT_EQ(r.detail, MultiContactDetail::none);
    EXPECT_EQ(r.energy_after, r.energy_before);
  }
  {
    // no contacts at all
    const MultiContactImpact r = multi_contact_impact(MatrixXd(0, 0), VectorXd(0), MatrixXd(0, 0),
                                                      VectorXd(0), m, vec({1, 2}));
    EXPECT_EQ(r.status, ImpactStatus::not_approaching);
  }
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const MultiContactImpact r =
        multi_contact_impact(MatrixXd(0, 2), VectorXd(0), B, vec({0}), m, vec({1, nan}));
    EXPECT_EQ(r.status, ImpactStatus::non_finite_input);
    EXPECT_EQ(
        multi_contact_impact(MatrixXd(0, 2), VectorXd(0), B, vec({0}), m, vec({1, -1}), nan).status,
        ImpactStatus::non_finite_input);
  }
  {
    const MultiContactImpact r =
        multi_contact_impact(MatrixXd(0, 2), VectorXd(0), B, vec({0}), vec({1, 0}), vec({1, -1}));
    EXPECT_EQ(r.status, ImpactStatus::degenerate);
    EXPECT_EQ(r.detail, MultiContactDetail::non_positive_mass);
  }
  EXPECT_THROW(multi_contact_impact(MatrixXd(0, 2), VectorXd(0), B, vec({0}), m, vec({1, -1}), 1.5),
               std::invalid_argument);
  EXPECT_THROW(multi_contact_impact(MatrixXd(0, 2), VectorXd(0), B, vec({0, 0}), m, vec({1, -1})),
               std::invalid_argument);
  EXPECT_THROW(multi_contact_impact(MatrixXd(1, 3), VectorXd(1), B, vec({0}), m, vec({1, -1})),
               std::invalid_argument);
  EXPECT_STREQ(to_string(MultiContactDetail::infeasible), "infeasible");
}

// Scale invariance and extreme magnitudes: masses x 1e-20 and velocities x 1e20 give the same
// normalised answer (every step is homogeneous); values near the overflow limit give either an
// answer or non_finite_result, never NaN.
TEST(MultiContactDegenerate, ExtremeMagnitudes) {
  const MatrixXd B = rows(3, {{-1, 1, 0}, {0, -1, 1}});
  const MultiContactImpact base = multi_contact_impact(
      MatrixXd(0, 3), VectorXd(0), B, VectorXd::Zero(2), vec({1, 2, 3}), vec({1, 0, 0}));
  ASSERT_EQ(base.status, ImpactStatus::ok);
  const MultiContactImpact scaled =
      multi_contact_impact(MatrixXd(0, 3), VectorXd(0), B, VectorXd::Zero(2),
                           1e-20 * vec({1, 2, 3}), 1e20 * vec({1, 0, 0}));
  ASSERT_EQ(scaled.status, ImpactStatus::ok);
  expect_close(scaled.velocities_after / 1e20, base.velocities_after, 64 * kEps, "v+");
  const MultiContactImpact huge =
      multi_contact_impact(MatrixXd(0, 3), VectorXd(0), B, VectorXd::Zero(2),
                           1e300 * vec({1, 2, 3}), 1e200 * vec({1, 0, 0}));
  EXPECT_TRUE(huge.status == ImpactStatus::ok ||
              huge.detail == MultiContactDetail::non_finite_result);
  EXPECT_FALSE(huge.velocities_after.hasNaN());
  EXPECT_FALSE(huge.lambda_total.hasNaN());
}

}  // namespace
}  // namespace impactgen
