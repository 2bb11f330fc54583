// @file test_lcp_solver.cpp: tests of solve_lcp (Lemke's method, lexicographic, validated).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "fixture.hpp"
#include "impactgen/lcp_solver.hpp"

namespace impactgen {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using impactgen_test::rows;
using impactgen_test::vec;

constexpr double kEps = std::numeric_limits<double>::epsilon();

// returns a matrix from a list of rows (at least one)
MatrixXd mat(std::initializer_list<std::initializer_list<double>> values) {
  return rows(static_cast<Index>(values.begin()->size()), values);
}

// returns the LCP solution w = M z + q by enumerating every complementary basis (small p;
// std::nullopt when no basis gives a solution). For PSD M, w is unique over the solution set.
std::optional<VectorXd> brute_force_w(const MatrixXd& M, const VectorXd& q) {
  const Index p = q.size();
  const double scale = std::max(1.0, q.cwiseAbs().maxCoeff());
  for (std::uint32_t mask = 0; mask < (1u << p); ++mask) {
    std::vector<Index> s;
    for (Index i = 0; i < p; ++i) {
      if (mask & (1u << i)) s.push_back(i);
    }
    const Index k = static_cast<Index>(s.size());
    MatrixXd mss(k, k);
    VectorXd rhs(k);
    for (Index a = 0; a < k; ++a) {
      rhs(a) = -q(s[static_cast<std::size_t>(a)]);
      for (Index b = 0; b < k; ++b) {
        mss(a, b) = M(s[static_cast<std::size_t>(a)], s[static_cast<std::size_t>(b)]);
      }
    }
    VectorXd z = VectorXd::Zero(p);
    if (k > 0) {
      Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod(mss);
      const VectorXd zs = cod.solve(rhs);
      if ((mss * zs - rhs).cwiseAbs().maxCoeff() > 1e-9 * scale) continue;
      for (Index a = 0; a < k; ++a) z(s[static_cast<std::size_t>(a)]) = zs(a);
    }
    const VectorXd w = M * z + q;
    if (z.minCoeff() >= -1e-9 * scale && w.minCoeff() >= -1e-9 * scale) return w;
  }
  return std::nullopt;
}

// returns max_i |min(d_i z_i, w_i)| / max(|q|, max_i d_i |z_i|) with d_i = M_ii (1 if M_ii <= 0):
// the natural residual in the units of w, computed independently of the solver's scaling
double relative_residual(const MatrixXd& M, const VectorXd& q, const LcpResult& r) {
  const VectorXd w = M * r.z + q;
  double res = 0, scale = q.cwiseAbs().maxCoeff();
  for (Index i = 0; i < q.size(); ++i) {
    const double d = M(i, i) > 0 ? M(i, i) : 1.0;
    res = std::max(res, std::abs(std::min(d * r.z(i), w(i))));
    scale = std::max(scale, d * std::abs(r.z(i)));
  }
  return scale > 0 ? res / scale : 0.0;
}

// returns a random symmetric PSD matrix A A^T with A p x rank (entries N(0, 1))
MatrixXd random_psd(std::mt19937_64& rng, Index p, Index rank) {
  std::normal_distribution<double> normal(0.0, 1.0);
  MatrixXd A(p, rank);
  for (Index i = 0; i < p; ++i) {
    for (Index j = 0; j < rank; ++j) A(i, j) = normal(rng);
  }
  return A * A.transpose();
}

// The trivial solution: q >= 0 gives z = 0 without pivoting.
TEST(LcpSolver, TrivialWhenQNonNegative) {
  const MatrixXd M = mat({{2, 1}, {1, 2}});
  const LcpResult r = solve_lcp(M, vec({0, 3}));
  EXPECT_EQ(r.status, LcpStatus::solved);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.z, VectorXd::Zero(2));
  EXPECT_EQ(r.w, vec({0, 3}));
  const LcpResult empty = solve_lcp(MatrixXd(0, 0), VectorXd(0));
  EXPECT_EQ(empty.status, LcpStatus::solved);
  EXPECT_EQ(empty.z.size(), 0);
}

// Hand-solved small problems (exact answers; the data are exact in binary, so 8 eps relative).
TEST(LcpSolver, HandSolvedProblems) {
  {
    const LcpResult r = solve_lcp(mat({{2}}), vec({-4}));
    ASSERT_EQ(r.status, LcpStatus::solved);
    EXPECT_NEAR(r.z(0), 2.0, 8 * kEps * 2);
    EXPECT_NEAR(r.w(0), 0.0, 8 * kEps * 4);
  }
  {
    // both active: z = M^-1 (5, 6) = (4/3, 7/3)
    const LcpResult r = solve_lcp(mat({{2, 1}, {1, 2}}), vec({-5, -6}));
    ASSERT_EQ(r.status, LcpStatus::solved);
    EXPECT_NEAR(r.z(0), 4.0 / 3.0, 8 * kEps * 3);
    EXPECT_NEAR(r.z(1), 7.0 / 3.0, 8 * kEps * 3);
    EXPECT_NEAR(r.w.cwiseAbs().maxCoeff(), 0.0, 8 * kEps * 6);
  }
  {
    // first active only: z = (1/2, 0), w = (0, 7/2)
    const LcpResult r = solve_lcp(mat({{2, 1}, {1, 2}}), vec({-1, 3}));
    ASSERT_EQ(r.status, LcpStatus::solved);
    EXPECT_NEAR(r.z(0), 0.5, 8 * kEps);
    EXPECT_EQ(r.z(1), 0.0);
    EXPECT_NEAR(r.w(1), 3.5, 8 * kEps * 4);
  }
}

// Random positive definite problems agree with exhaustive enumeration of the bases. M = A A^T +
// I/10 has cond <~ 1e3 for p <= 6, so w agrees to ~ cond eps (|q| + |M| |z|); the bound
// 1e3 cond eps allows for the element growth of pivoting.
TEST(LcpSolver, RandomPositiveDefiniteAgreeWithEnumeration) {
  std::mt19937_64 rng(20240601);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const Index p = 1 + trial % 6;
    const MatrixXd M = random_psd(rng, p, p) + 0.1 * MatrixXd::Identity(p, p);
    VectorXd q(p);
    for (Index i = 0; i < p; ++i) q(i) = normal(rng);
    const LcpResult r = solve_lcp(M, q);
    ASSERT_EQ(r.status, LcpStatus::solved) << "trial " << trial;
    const auto w = brute_force_w(M, q);
    ASSERT_TRUE(w.has_value());
    const Eigen::JacobiSVD<MatrixXd> svd(M);
    const double cond = svd.singularValues()(0) / svd.singularValues()(p - 1);
    const double scale = q.cwiseAbs().maxCoeff() + M.cwiseAbs().maxCoeff() * r.z.lpNorm<1>();
    EXPECT_LE((r.w - *w).cwiseAbs().maxCoeff(), 1e3 * cond * kEps * scale) << "trial " << trial;
    EXPECT_GE(r.z.minCoeff(), 0.0);
    EXPECT_LE(relative_residual(M, q, r), 64 * (p + 1) * kEps) << "trial " << trial;
  }
}

// Singular PSD problems constructed solvable: z* >= 0 and w* >= 0 complementary, q = w* - M z*.
// Lemke must find a solution; w is unique for PSD M, so w = w*. The rank-deficient M = A A^T has
// O(1) nonzero eigenvalues (up to ~p) and exact zeros; rounding of M itself is ~ p eps |M|, so
// w agrees to ~ p eps |M| |z*| (factor 1e3 for the small nonzero eigenvalues).
TEST(LcpSolver, SingularPsdSolvableProblems) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const Index p = 2 + trial % 19;
    const Index rank = 1 + static_cast<Index>(uniform(rng) * static_cast<double>(p - 1));
    const MatrixXd M = random_psd(rng, p, rank);
    VectorXd zs = VectorXd::Zero(p), ws = VectorXd::Zero(p);
    for (Index i = 0; i < p; ++i) {
      const double x = uniform(rng);
      if (x < 0.4) {
        zs(i) = uniform(rng);
      } else if (x < 0.8) {
        ws(i) = uniform(rng);
      }  // else both zero: a degenerate pair
    }
    const VectorXd q = ws - M * zs;
    const LcpResult r = solve_lcp(M, q);
    ASSERT_EQ(r.status, LcpStatus::solved) << "trial " << trial << " p " << p << " rank " << rank;
    const double scale = q.cwiseAbs().maxCoeff() + M.cwiseAbs().maxCoeff() * zs.lpNorm<1>();
    EXPECT_LE((r.w - ws).cwiseAbs().maxCoeff(), 1e3 * static_cast<double>(p) * kEps * scale)
        << "trial " << trial;
    EXPECT_GE(r.z.minCoeff(), 0.0);
    EXPECT_LE(relative_residual(M, q, r), 256 * (p + 1) * kEps) << "trial " << trial;
    EXPECT_LE(r.iterations, 50 * (p + 1));
  }
}

// Degenerate ties: duplicated rows (M = ones) and repeated or zero q entries must neither cycle
// nor fail; the solution w is exact (rounding-free data), up to a few eps.
TEST(LcpSolver, DegenerateTiesDoNotCycle) {
  {
    const MatrixXd M = MatrixXd::Ones(4, 4);
    const LcpResult r = solve_lcp(M, vec({-1, -1, -1, -1}));
    ASSERT_EQ(r.status, LcpStatus::solved);
    EXPECT_NEAR(r.z.sum(), 1.0, 16 * kEps);
    EXPECT_LE(r.w.cwiseAbs().maxCoeff(), 16 * kEps);
  }
  {
    // the Delassus matrix of a 5-ball cradle: tridiagonal (2, -1), with zero entries in q
    MatrixXd M = 2 * MatrixXd::Identity(4, 4);
    for (Index i = 0; i + 1 < 4; ++i) M(i, i + 1) = M(i + 1, i) = -1;
    const LcpResult r = solve_lcp(M, vec({-1, 0, 0, 0}));
    ASSERT_EQ(r.status, LcpStatus::solved);
    // z = M^-1 (1, 0, 0, 0) = (4, 3, 2, 1) / 5
    EXPECT_NEAR(r.z(0), 0.8, 16 * kEps);
    EXPECT_NEAR(r.z(1), 0.6, 16 * kEps);
    EXPECT_NEAR(r.z(2), 0.4, 16 * kEps);
    EXPECT_NEAR(r.z(3), 0.2, 16 * kEps);
  }
  {
    // rank one with mixed signs and many ties: M = b b^T, b = (1, -1, 1, -1, 2)
    const VectorXd b = vec({1, -1, 1, -1, 2});
    const MatrixXd M = b * b.transpose();
    const VectorXd q = vec({-1, 1, -1, 1, 0});
    const LcpResult r = solve_lcp(M, q);
    ASSERT_EQ(r.status, LcpStatus::solved);
    const auto w = brute_force_w(M, q);
    ASSERT_TRUE(w.has_value());
    EXPECT_LE((r.w - *w).cwiseAbs().maxCoeff(), 64 * kEps);
  }
}

// Infeasible PSD problems end on a ray: opposite rows pushed together, a zero row with q < 0.
TEST(LcpSolver, InfeasibleProblemsEndOnARay) {
  {
    const LcpResult r = solve_lcp(mat({{1, -1}, {-1, 1}}), vec({-1, -1}));
    EXPECT_EQ(r.status, LcpStatus::ray_termination);
    EXPECT_TRUE(r.z.allFinite());
    EXPECT_TRUE(r.w.allFinite());
  }
  {
    const LcpResult r = solve_lcp(mat({{1, 0}, {0, 0}}), vec({-1, -2}));
    EXPECT_EQ(r.status, LcpStatus::ray_termination);
  }
  {
    // z1 - z2 >= 1 and z2 - z1 >= 1 (skew part) with a PSD matrix: rows (1, -1), (-1, 1)
    const LcpResult r = solve_lcp(mat({{1, -1, 0}, {-1, 1, 0}, {0, 0, 1}}), vec({-1, -1, -1}));
    EXPECT_EQ(r.status, LcpStatus::ray_termination);
  }
}

// The iteration bound is honoured and reported.
TEST(LcpSolver, IterationLimitIsReported) {
  MatrixXd M = 2 * MatrixXd::Identity(4, 4);
  for (Index i = 0; i + 1 < 4; ++i) M(i, i + 1) = M(i + 1, i) = -1;
  LcpOptions options;
  options.max_iterations = 2;
  const LcpResult r = solve_lcp(M, vec({-1, 0, 0, 0}), options);
  EXPECT_EQ(r.status, LcpStatus::iteration_limit);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_TRUE(r.z.allFinite());
}

// Non-finite data and mismatched sizes.
TEST(LcpSolver, InvalidInputs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solve_lcp(mat({{1}}), vec({nan})).status, LcpStatus::non_finite_input);
  EXPECT_EQ(solve_lcp(mat({{std::numeric_limits<double>::infinity()}}), vec({-1})).status,
            LcpStatus::non_finite_input);
  EXPECT_THROW(solve_lcp(mat({{1, 0}}), vec({-1})), std::invalid_argument);
  EXPECT_THROW(solve_lcp(mat({{1}}), vec({-1, 1})), std::invalid_argument);
}

// Scaling q by 1e+-200 and the rows and columns by positive factors (D M D, D q) scales z and
// w exactly in exact arithmetic; the scaled solver sees the same problem, so the results agree
// to a few eps (64 eps relative).
TEST(LcpSolver, InvariantUnderScaling) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Index p = 5;
  const MatrixXd M = random_psd(rng, p, p) + MatrixXd::Identity(p, p);
  VectorXd q(p);
  for (Index i = 0; i < p; ++i) q(i) = normal(rng);
  const LcpResult base = solve_lcp(M, q);
  ASSERT_EQ(base.status, LcpStatus::solved);
  for (double s : {1e-200, 1e-10, 1e10, 1e200}) {
    const LcpResult r = solve_lcp(M, s * q);
    ASSERT_EQ(r.status, LcpStatus::solved) << s;
    EXPECT_LE((r.z / s - base.z).cwiseAbs().maxCoeff(), 64 * kEps * base.z.cwiseAbs().maxCoeff())
        << s;
  }
  const VectorXd d = vec({1e-6, 1, 1e3, 7, 1e8});
  const LcpResult r = solve_lcp(d.asDiagonal() * M * d.asDiagonal(), d.cwiseProduct(q));
  ASSERT_EQ(r.status, LcpStatus::solved);
  EXPECT_LE((d.cwiseProduct(r.z) - base.z).cwiseAbs().maxCoeff(),
            64 * kEps * base.z.cwiseAbs().maxCoeff());
}

// Ill-conditioned positive definite M (cond 1e12): Lemke plus polish stays backward stable,
// i.e. the natural residual stays at rounding level though z is only known to ~ cond eps.
TEST(LcpSolver, IllConditionedStaysBackwardStable) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Index p = 8;
  MatrixXd A(p, p);
  for (Index i = 0; i < p; ++i) {
    for (Index j = 0; j < p; ++j) A(i, j) = normal(rng);
  }
  const Eigen::HouseholderQR<MatrixXd> qr(A);
  const MatrixXd Q = qr.householderQ();
  VectorXd ev(p);
  for (Index i = 0; i < p; ++i) ev(i) = std::pow(10.0, -12.0 * static_cast<double>(i) / (p - 1));
  const MatrixXd M = Q * ev.asDiagonal() * Q.transpose();
  for (int trial = 0; trial < 20; ++trial) {
    VectorXd q(p);
    for (Index i = 0; i < p; ++i) q(i) = normal(rng);
    const LcpResult r = solve_lcp(M, q);
    ASSERT_EQ(r.status, LcpStatus::solved) << trial;
    EXPECT_GE(r.z.minCoeff(), 0.0);
    EXPECT_LE(r.residual, 256 * (p + 1) * kEps) << trial;
  }
}

// Disabling the polish still gives a valid solution (the refinements only sharpen it).
TEST(LcpSolver, PolishCanBeDisabled) {
  std::mt19937_64 rng(3);
  const Index p = 6;
  const MatrixXd M = random_psd(rng, p, 3);
  const VectorXd q = vec({-1, 0.5, -0.25, 1, -2, 0});
  LcpOptions options;
  options.polish = false;
  const LcpResult a = solve_lcp(M, q, options);
  const LcpResult b = solve_lcp(M, q);
  ASSERT_NE(a.status, LcpStatus::non_finite_input);
  if (a.status == LcpStatus::solved && b.status == LcpStatus::solved) {
    EXPECT_FALSE(a.polished);
    EXPECT_LE((a.w - b.w).cwiseAbs().maxCoeff(), 1e3 * p * kEps * (1 + M.norm() * a.z.norm()));
  } else {
    EXPECT_EQ(a.status, b.status);
  }
}

// Regressions from the multi-contact stress runs: Delassus matrices of jammed contacts (rank 2
// and 3 with 5 and 4 contacts) whose solution set is degenerate. (a) every w_i is 0 at the
// solution but the active block is ill-conditioned: only the refinement over the tight rows
// brings the residual to rounding level; (b) z0 and a w tie within rounding (the ratio test
// must see the tie and let z0 leave); (c) z0 reaches its rounding level before leaving
// (degenerate termination), while the only remaining pivot entries are noise.
TEST(LcpSolver, JammedContactRegressions) {
  struct Case {
    MatrixXd M;
    VectorXd q;
  };
  std::vector<Case> cases;
  cases.push_back({mat({{4.2489017480436484, -1.7029757039739069, -3.2130218590933701,
                         0.099456308130679738, 1.6003169432874582},
                        {-1.7029757039739069, 1.7288808745315816, 1.2369942015663702,
                         0.72750728235362716, -0.63557671485237721},
                        {-3.2130218590933701, 1.2369942015663702, 2.4321550103851823,
                         -0.11246328253455629, -1.210443901724598},
                        {0.099456308130679738, 0.72750728235362716, -0.11246328253455629,
                         0.56511501603980596, 0.041739797916983734},
                        {1.6003169432874582, -0.63557671485237721, -1.210443901724598,
                         0.041739797916983734, 0.60277991614984106}}),
                   vec({1.5857349173391326, 0.21580659279502401, -1.2404662933358912,
                        0.66151442624261325, 0.60200405225182008})});
  cases.push_back(
      {mat({{4.0585491782982412, -0.53079629823034513, -1.8319326116998331, -3.3185231055753017},
            {-0.53079629823034513, 0.47331176510228334, -0.73884762263547388, 0.67208861020443844},
            {-1.8319326116998331, -0.73884762263547388, 3.1971744243463283, 0.92115490921452592},
            {-3.3185231055753017, 0.67208861020443844, 0.92115490921452592, 2.8552456050924717}}),
       vec({-1.0235627770930209, -0.29147905011013253, 1.4921354688817114, 0.77799187147811188})});
  cases.push_back(
      {mat({{5.1527352890156379, 0.084371615357409446, 1.0283886183006603, 0.036228615989632514},
            {0.084371615357409446, 0.34397298549025423, 0.44196584757538238, 0.016714222031807384},
            {1.0283886183006603, 0.44196584757538238, 0.73279320859256214, 0.027235348469510486},
            {0.036228615989632514, 0.016714222031807384, 0.027235348469510486,
             0.0010133129422556708}}),
       vec({-1.7450430000331616, -0.39654208869290231, -0.80489522423085791,
            -0.029584460510127791})});
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const LcpResult r = solve_lcp(cases[k].M, cases[k].q);
    ASSERT_EQ(r.status, LcpStatus::solved) << "case " << k;
    EXPECT_GE(r.z.minCoeff(), 0.0);
    EXPECT_LE(r.residual, 256 * 6 * kEps) << "case " << k;
    // independent check in the units of w: rounding of M z with |z| up to ~1e2 (case b)
    EXPECT_LE(relative_residual(cases[k].M, cases[k].q, r), 1e3 * kEps) << "case " << k;
  }
}

}  // namespace
}  // namespace impactgen
