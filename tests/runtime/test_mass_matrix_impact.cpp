// @file test_mass_matrix_impact.cpp: tests of the impact routines with a dense mass matrix M
// (mass_matrix_impact.hpp) and of the checks in the M metric (impact_checks.hpp).
//
// Error bounds used below (u = eps / 2 of double, n coordinates). The change of variables
// w = L^T v is backward stable componentwise in the diagonal scaling of M: Cholesky gives
// L L^T = M + dM with |dM| <= gamma_{n+1} |L| |L^T| (Higham, ASNA, Thm 10.3) and the triangular
// solves and products that form G L^-T, L^-1 b, L^T v0 and L^-T w are backward stable
// componentwise (Thm 8.5, 3.5). Those are relative perturbations of H = D^-1 M D^-1
// (D = diag(M)^1/2) of size ~ (n + 1) u, amplified by at most cond(H) in the M metric. The inner
// unit-mass routine adds its own bound, ~ max(n, k) u cond(J) / sin(angle) (the kappa of
// test_generic_impact.cpp). Hence, in the M metric and relative to |v0|_M,
//   |v - v_exact|_M <= 16 n u (cond(H) + cond_j / sqrt(tangent_ratio)),
// the factor 16 covering the first-order constants (2 for the reflection v = 2u - v0, 2 for the
// perturbation of a projector, the two maps L^T and L^-T, one more rounding of each output).
// The energy, the normal reversal and the bilateral rows are linear or quadratic in v with
// unit-size coefficients in the M metric, so the same bound holds for their scaled residuals.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "impactgen/impact_checks.hpp"
#include "impactgen/mass_matrix_impact.hpp"
#include "seeds.hpp"

namespace impactgen {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using LMat = Eigen::MatrixX<long double>;
using LVec = Eigen::VectorX<long double>;

constexpr double kU = std::numeric_limits<double>::epsilon() / 2;

// returns an n x m matrix of standard normal entries
MatrixXd gaussian(Eigen::Index n, Eigen::Index m, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  MatrixXd a(n, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) a(i, j) = normal(rng);
  }
  return a;
}

// returns M = Q diag(lambda) Q^T (rounded to double) with lambda log-spaced in [scale,
// scale * cond] and Q a random orthogonal matrix: cond(M) = cond up to rounding
MatrixXd spd_matrix(Eigen::Index n, double cond, double scale, std::mt19937_64& rng) {
  const LMat q = Eigen::HouseholderQR<LMat>(gaussian(n, n, rng).cast<long double>()).householderQ();
  LVec lambda(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const long double t = n > 1 ? static_cast<long double>(i) / static_cast<long double>(n - 1) : 0;
    lambda(i) = scale * std::pow(static_cast<long double>(cond), t);
  }
  const LMat m = q * lambda.asDiagonal() * q.transpose();
  return (0.5L * (m + m.transpose())).cast<double>();
}

// returns cond_2 of H = D^-1 M D^-1, D = diag(M)^1/2 (the condition number the bounds use)
double scaled_condition(const MatrixXd& M) {
  const LVec d = M.diagonal().cast<long double>().cwiseSqrt().cwiseInverse();
  const LMat h = d.asDiagonal() * M.cast<long double>() * d.asDiagonal();
  const LVec ev = Eigen::SelfAdjointEigenSolver<LMat>(h).eigenvalues();
  return static_cast<double>(ev.maxCoeff() / ev.minCoeff());
}

// returns |w|_M in long double
long double m_norm(const MatrixXd& M, const LVec& w) {
  return std::sqrt(w.dot(M.cast<long double>() * w));
}

// returns |p|_{M^-1} in long double
long double inverse_m_norm(const MatrixXd& M, const LVec& p) {
  return std::sqrt(p.dot(Eigen::LLT<LMat>(M.cast<long double>()).solve(p)));
}

// returns x - (rows^T (rows rows^T)^-1 rows) x: x projected on null(rows) in long double
LVec null_projection(const LMat& rows, const LVec& x) {
  if (rows.rows() == 0) return x;
  const LMat gram = rows * rows.transpose();
  return x - rows.transpose() * gram.fullPivLu().solve(rows * x);
}

// A random one-contact problem: G v0 = 0 (to the rounding of v0) and gamma0 = b.v0 < 0.
struct Problem {
  MatrixXd G, M;
  VectorXd b, v0;
};

// returns a random problem with n coordinates, k bilateral rows and cond(M) = cond
Problem random_problem(Eigen::Index n, Eigen::Index k, double cond, std::mt19937_64& rng) {
  Problem p;
  p.M = spd_matrix(n, cond, 1.0, rng);
  p.G = gaussian(k, n, rng);
  p.b = gaussian(n, 1, rng);
  LVec v0 = null_projection(p.G.cast<long double>(), gaussian(n, 1, rng).cast<long double>());
  if (p.b.cast<long double>().dot(v0) > 0) v0 = -v0;
  p.v0 = v0.cast<double>();
  return p;
}

// returns the Section 2 two-phase impact solved in long double from the KKT system
// [M G^T b; G 0 0; b^T 0 0] (u - v0, l, nu) = (0, 0, -gamma0): v = v0 + (1 + e)(u - v0)
LVec reference_velocities(const Problem& p, long double e) {
  const Eigen::Index n = p.b.size(), k = p.G.rows();
  LMat kkt = LMat::Zero(n + k + 1, n + k + 1);
  kkt.topLeftCorner(n, n) = p.M.cast<long double>();
  kkt.block(0, n, n, k) = p.G.transpose().cast<long double>();
  kkt.block(n, 0, k, n) = p.G.cast<long double>();
  kkt.block(0, n + k, n, 1) = p.b.cast<long double>();
  kkt.block(n + k, 0, 1, n) = p.b.transpose().cast<long double>();
  LVec rhs = LVec::Zero(n + k + 1);
  rhs(n + k) = -p.b.cast<long double>().dot(p.v0.cast<long double>());
  const LVec x = kkt.fullPivLu().solve(rhs);
  return p.v0.cast<long double>() + (1 + e) * x.head(n);
}

// returns |v - v_ref|_M / |v0|_M
double m_distance(const MatrixXd& M, const VectorXd& v, const LVec& v_ref, const VectorXd& v0) {
  return static_cast<double>(m_norm(M, v.cast<long double>() - v_ref) /
                             m_norm(M, v0.cast<long double>()));
}

// returns 16 n u (cond(H) + cond_j / sqrt(tangent_ratio)): the bound of the file comment
double tolerance(const Problem& p, double cond_j, double tangent_ratio) {
  const double n = static_cast<double>(p.b.size());
  return 16.0 * n * kU * (scaled_condition(p.M) + cond_j / std::sqrt(tangent_ratio));
}

// ---------------------------------------------------------------------------------------------
// A diagonal M against the masses overload.

// Masses that are powers of 4: sqrt(m) is a power of two, so L = diag(sqrt m) and every scaling
// of the change of variables (G L^-T, L^-1 b, L^T v0, L^-T w) is exact, the unit-mass routine
// sees the masses routine's J, c and M^1/2 v0 bit for bit: the results must be identical.
TEST(MassMatrixImpact, PowerOfFourDiagonalEqualsMassesExactly) {
  std::mt19937_64 rng(impactgen_test::name_seed("mass_matrix/power_of_four"));
  std::uniform_int_distribution<int> exponent(-6, 6);
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Index n = 2 + trial % 5, k = trial % std::min<Eigen::Index>(4, n);
    Problem p = random_problem(n, k, 1.0, rng);
    VectorXd m(n);
    for (Eigen::Index i = 0; i < n; ++i) m(i) = std::ldexp(1.0, 2 * exponent(rng));
    const MatrixXd M = m.asDiagonal();
    const auto a = generic_impact(p.G, p.b, m, p.v0);
    const auto c = generic_impact(p.G, p.b, M, p.v0);
    ASSERT_EQ(a.status, ImpactStatus::ok);
    ASSERT_EQ(c.status, a.status);
    EXPECT_EQ(c.velocities_after, a.velocities_after) << "trial " << trial;
    EXPECT_EQ(c.multipliers, a.multipliers);
    EXPECT_EQ(c.mu, a.mu);
    EXPECT_EQ(c.cond_j, a.cond_j);
    EXPECT_EQ(c.tangent_ratio, a.tangent_ratio);
    EXPECT_EQ(c.normal_velocity_after, a.normal_velocity_after);
  }
}

// General diagonal masses: the inputs of the inner QR differ from the masses routine's by the
// rounding of sqrt and of one division per entry (<= 2 u relative, componentwise), so the two
// results agree within the bound of the file comment with cond(H) = 1.
TEST(MassMatrixImpact, DiagonalAgreesWithMasses) {
  std::mt19937_64 rng(impactgen_test::name_seed("mass_matrix/diagonal"));
  std::uniform_real_distribution<double> log_mass(-6, 6);
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Index n = 2 + trial % 5, k = trial % std::min<Eigen::Index>(4, n);
    Problem p = random_problem(n, k, 1.0, rng);
    VectorXd m(n);
    for (Eigen::Index i = 0; i < n; ++i) m(i) = std::pow(10.0, log_mass(rng));
    p.M = m.asDiagonal();
    const auto a = generic_impact(p.G, p.b, m, p.v0);
    const auto c = generic_impact(p.G, p.b, p.M, p.v0);
    ASSERT_EQ(a.status, ImpactStatus::ok);
    ASSERT_EQ(c.status, ImpactStatus::ok);
    const double tol = tolerance(p, a.cond_j, a.tangent_ratio);
    EXPECT_LE(m_distance(p.M, c.velocities_after, a.velocities_after.cast<long double>(), p.v0),
              tol)
        << "trial " << trial;
    EXPECT_LE(std::abs(c.mu - a.mu), tol * std::abs(a.mu));
  }
}

// ---------------------------------------------------------------------------------------------
// Dense SPD M: the theorem's properties and the long double reference.

// checks one generic_impact result against the reference and the theorem's properties
void check_dense(const Problem& p, const GenericImpact<double>& r, double cond_m,
                 const std::string& where) {
  ASSERT_EQ(r.status, ImpactStatus::ok) << where;
  const double tol = tolerance(p, r.cond_j, r.tangent_ratio);
  ASSERT_LT(tol, 1e-2) << where << ": the bound says nothing at this conditioning";
  EXPECT_LE(scaled_condition(p.M), static_cast<double>(p.b.size()) * cond_m * 1.01) << where;
  const LVec ref = reference_velocities(p, 1);
  EXPECT_LE(m_distance(p.M, r.velocities_after, ref, p.v0), tol) << where;
  EXPECT_LE(energy_residual(p.M, p.v0, r.velocities_after), tol) << where;
  // normal reversal (1.8), in the M metric: |b.v + b.v0| / (|b|_{M^-1} (|v0|_M + |v|_M))
  const LVec v = r.velocities_after.cast<long double>(), v0 = p.v0.cast<long double>();
  const LVec b = p.b.cast<long double>();
  const long double reversal = std::abs(b.dot(v) + b.dot(v0)) /
                               (inverse_m_norm(p.M, b) * (m_norm(p.M, v0) + m_norm(p.M, v)));
  EXPECT_LE(static_cast<double>(reversal), tol) << where;
  EXPECT_LE(std::abs(r.normal_velocity_after + r.normal_velocity_before),
            tol * static_cast<double>(inverse_m_norm(p.M, b) * 2 * m_norm(p.M, v0)))
      << where;
  EXPECT_LE(bilateral_velocity_residual(p.G, p.M, p.v0, r.velocities_after), tol) << where;
  EXPECT_LE(kkt_residual(p.G, p.b, p.M, p.v0, r.velocities_after, r.multipliers, r.mu), tol)
      << where;
}

// checks the minimum property in the M metric: a competitor v* = v + z with G z = 0, b.z = 0 has
// gap (D(v*) - D(v)) / D(v) = 1/2 |z|_M^2 / D(v) exactly; the computed gap carries the error of
// v through the cross term z^T M (v - v0), <= |z|_M tol |v0|_M, over D(v)
void check_minimum_property(const Problem& p, const VectorXd& v, double tol, std::mt19937_64& rng,
                            const std::string& where) {
  LMat rows(p.G.rows() + 1, p.b.size());
  rows << p.G.cast<long double>(), p.b.transpose().cast<long double>();
  const LVec dv = v.cast<long double>() - p.v0.cast<long double>();
  LVec z = null_projection(rows, gaussian(p.b.size(), 1, rng).cast<long double>());
  if (m_norm(p.M, z) == 0) return;  // k + 1 = n: v is the only admissible velocity
  z *= m_norm(p.M, dv) / m_norm(p.M, z);
  const VectorXd v_star = (v.cast<long double>() + z).cast<double>();
  double violation = 0;
  const double gap = minimum_property_gap(p.G, p.b, p.M, p.v0, v, v_star, 0.0, &violation);
  const long double d = 0.5L * m_norm(p.M, dv) * m_norm(p.M, dv);
  const double expected = static_cast<double>(0.5L * z.dot(p.M.cast<long double>() * z) / d);
  const double bound =
      static_cast<double>(2 * m_norm(p.M, z) * tol * m_norm(p.M, p.v0.cast<long double>()) / d) +
      16 * kU * (1 + expected);
  EXPECT_NEAR(gap, expected, bound) << where;
  EXPECT_GT(gap, 0.0) << where;
  EXPECT_LE(violation, tol) << where;
}

// Dense M, well and badly conditioned, k = 0..3: generic_impact against the long double KKT
// solution, energy, normal reversal, bilateral rows, the KKT residual and the minimum property.
TEST(MassMatrixImpact, DenseGenericMatchesReferenceAndTheorem) {
  std::mt19937_64 rng(impactgen_test::name_seed("mass_matrix/dense_generic"));
  for (const double cond_m : {10.0, 1e6, 1e10}) {
    for (int trial = 0; trial < 30; ++trial) {
      const Eigen::Index n = 4 + trial % 4, k = trial % 4;
      const Problem p = random_problem(n, k, cond_m, rng);
      const std::string where =
          "cond " + std::to_string(cond_m) + " trial " + std::to_string(trial);
      const auto r = generic_impact(p.G, p.b, p.M, p.v0);
      check_dense(p, r, cond_m, where);
      if (r.status != ImpactStatus::ok) continue;
      check_minimum_property(p, r.velocities_after, tolerance(p, r.cond_j, r.tangent_ratio), rng,
                             where);
    }
  }
}

// two_phase_impact with e in [0, 1] against the reference v0 + (1 + e)(u - v0); the inelastic
// velocities close the contact (b.u = 0) and the released normal velocity is -e gamma0.
TEST(MassMatrixImpact, DenseTwoPhaseMatchesReference) {
  std::mt19937_64 rng(impactgen_test::name_seed("mass_matrix/dense_two_phase"));
  for (const double e : {0.0, 0.3, 1.0}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Index n = 3 + trial % 4, k = trial % 3;
      const Problem p = random_problem(n, k, 100.0, rng);
      const auto g = generic_impact(p.G, p.b, p.M, p.v0);  // for its conditioning estimates
      const auto r = two_phase_impact(p.G, p.b, p.M, p.v0, e);
      ASSERT_EQ(r.status, ImpactStatus::ok);
      // the KKT form squares the conditioning (generic_impact.hpp, kkt_threshold)
      const double kappa = tolerance(p, g.cond_j, g.tangent_ratio) / (16 * n * kU);
      const double tol = 16 * n * kU * kappa * kappa;
      const std::string where = "e " + std::to_string(e) + " trial " + std::to_string(trial);
      EXPECT_LE(m_distance(p.M, r.velocities_after, reference_velocities(p, e), p.v0), tol)
          << where;
      EXPECT_LE(m_distance(p.M, r.velocities_inelastic, reference_velocities(p, 0), p.v0), tol)
          << where;
      const double scale =
          static_cast<double>(inverse_m_norm(p.M, p.b.cast<long double>()) *
                              m_norm(p.M, p.v0.cast<long double>()));
      EXPECT_LE(std::abs(r.normal_velocity_inelastic), tol * scale) << where;
      EXPECT_LE(std::abs(r.normal_velocity_after + e * r.normal_velocity_before), tol * scale)
          << where;
      EXPECT_EQ(r.restitution, e);
    }
  }
}

// kkt_impact (the baseline) against the reference, with the squared conditioning of the KKT
// form; and a fixed-size instantiation (N = 4, K = 1) against the dynamic one.
TEST(MassMatrixImpact, DenseKktAndFixedSize) {
  std::mt19937_64 rng(impactgen_test::name_seed("mass_matrix/dense_kkt"));
  for (int trial = 0; trial < 20; ++trial) {
    const Problem p = random_problem(4, 1, 100.0, rng);
    const auto g = generic_impact(p.G, p.b, p.M, p.v0);
    const auto r = kkt_impact(p.G, p.b, p.M, p.v0);
    ASSERT_EQ(r.status, ImpactStatus::ok);
    const double kappa = tolerance(p, g.cond_j, g.tangent_ratio) / (16 * 4 * kU);
    EXPECT_LE(m_distance(p.M, r.velocities_after, reference_velocities(p, 1), p.v0),
              16 * 4 * kU * kappa * kappa);
    EXPECT_NEAR(r.tangent_ratio, g.tangent_ratio, 16 * 4 * kU * kappa * kappa);
    const Eigen::Matrix<double, 1, 4> G = p.G;
    const Eigen::Vector4d b = p.b, v0 = p.v0;
    const Eigen::Matrix4d M = p.M;
    const auto f = generic_impact(G, b, M, v0);
    ASSERT_EQ(f.status, ImpactStatus::ok);
    EXPECT_LE(m_distance(p.M, f.velocities_after, g.velocities_after.cast<long double>(), p.v0),
              tolerance(p, g.cond_j, g.tangent_ratio));
  }
}

// ---------------------------------------------------------------------------------------------
// Several contacts.

// The same two-contact system in two sets of coordinates: x with M = diag(m) (the masses
// routine) and q with v_x = T v_q, so M_q = T^T diag(m) T, C_q = C_x T, B_q = B_x T. The
// impacts must agree: T v_q+ = v_x+, the same impulses. Bound: 16 n u (cond(H_q) + cond(T)
// + cond of the Delassus matrix B P B^T in the M^-1 metric), the LCP's sensitivity entering
// through the Delassus matrix as the projection's does through cond_j.
TEST(MassMatrixImpact, MultiContactDenseAgreesWithDiagonalAfterChangeOfVariables) {
  std::mt19937_64 rng(impactgen_test::name_seed("mass_matrix/multi_contact"));
  std::uniform_real_distribution<double> mass(1, 3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Index n = 4 + trial % 3, r = trial % 2, p = 2;
    VectorXd m(n);
    for (Eigen::Index i = 0; i < n; ++i) m(i) = mass(rng);
    const MatrixXd T = MatrixXd::Identity(n, n) + 0.3 * gaussian(n, n, rng);
    const MatrixXd Cx = gaussian(r, n, rng), Bx = gaussian(p, n, rng);
    const VectorXd vx0 = -Bx.transpose() * VectorXd::Ones(p) +  // approaching both contacts
                         0.1 * gaussian(n, 1, rng);
    const VectorXd c = -Cx * vx0, b0 = VectorXd::Zero(p);  // C v0 + c = 0
    const MatrixXd Mq = T.transpose() * m.asDiagonal() * T;
    const MatrixXd Cq = Cx * T, Bq = Bx * T;
    const VectorXd vq0 = T.fullPivLu().solve(vx0);
    const VectorXd cq = -Cq * vq0;  // the same offsets up to the rounding of vq0
    const MultiContactImpact x = multi_contact_impact(Cx, c, Bx, b0, m, vx0, 0.5);
    const MultiContactImpact q = multi_contact_impact(Cq, cq, Bq, b0, Mq, vq0, 0.5);
    const std::string where = "trial " + std::to_string(trial);
    ASSERT_EQ(x.status, q.status) << where << ": " << q.message;
    if (x.status != ImpactStatus::ok) continue;
    // Delassus matrix in the M^-1 metric, long double
    const LVec inv_m = m.cast<long double>().cwiseInverse();
    LMat P = inv_m.asDiagonal();
    if (r > 0) {
      const LMat cm = Cx.cast<long double>() * inv_m.asDiagonal();
      P -= cm.transpose() * (cm * Cx.transpose().cast<long double>()).inverse() * cm;
    }
    const LMat D = Bx.cast<long double>() * P * Bx.transpose().cast<long double>();
    const LVec dev = Eigen::SelfAdjointEigenSolver<LMat>(D).eigenvalues();
    const Eigen::JacobiSVD<MatrixXd> svd(T);
    const double cond_t = svd.singularValues()(0) / svd.singularValues()(n - 1);
    const double tol = 16.0 * static_cast<double>(n) * kU *
                       (scaled_condition(Mq) + cond_t + static_cast<double>(dev.maxCoeff() /
                                                                             dev.minCoeff()));
    const LVec vx = x.velocities_after.cast<long double>();
    const LVec mapped = T.cast<long double>() * q.velocities_after.cast<long double>();
    const MatrixXd Mx = m.asDiagonal();
    EXPECT_LE(m_distance(Mx, mapped.cast<double>(), vx, vx0), tol) << where;
    EXPECT_LE((q.lambda_total - x.lambda_total).norm(), tol * x.lambda_total.norm()) << where;
    EXPECT_NEAR(q.energy_after, x.energy_after, tol * x.energy_before) << where;
    EXPECT_NEAR(q.energy_before, x.energy_before, tol * x.energy_before) << where;
    EXPECT_LE((q.gamma_after - x.gamma_after).norm(),
              tol * (Bx.norm() * static_cast<double>(m_norm(Mx, vx0.cast<long double>())) /
                     std::sqrt(m.minCoeff())))
        << where;
  }
}

// ---------------------------------------------------------------------------------------------
// Statuses.

// returns M with a NaN, an indefinite M and two singular ones (exactly, and to rounding)
std::vector<std::pair<std::string, MatrixXd>> bad_mass_matrices(std::mt19937_64& rng) {
  MatrixXd nan = spd_matrix(3, 10, 1, rng);
  nan(1, 0) = nan(0, 1) = std::numeric_limits<double>::quiet_NaN();
  MatrixXd indefinite(3, 3);
  indefinite << 2, 0, 1, 0, 1, 0, 1, 0, -1;
  MatrixXd exactly_singular(3, 3);
  exactly_singular << 1, 2, 0, 2, 4, 0, 0, 0, 1;
  const LMat q =
      Eigen::HouseholderQR<LMat>(gaussian(3, 3, rng).cast<long double>()).householderQ();
  const LMat s = q * LVec(LVec::Constant(3, 1.0L).cwiseProduct(LVec::LinSpaced(3, 1, 0))).asDiagonal() *
                 q.transpose();
  const MatrixXd rounded_singular = (0.5L * (s + s.transpose())).cast<double>();
  return {{"nan", nan},
          {"indefinite", indefinite},
          {"exactly_singular", exactly_singular},
          {"rounded_singular", rounded_singular}};
}

// NaN in M -> non_finite_input; indefinite or singular M -> degenerate; v0 returned exactly and
// the multipliers zero, by every routine
TEST(MassMatrixImpact, BadMassMatrixStatuses) {
  std::mt19937_64 rng(impactgen_test::name_seed("mass_matrix/bad"));
  const MatrixXd G = gaussian(1, 3, rng), B = gaussian(2, 3, rng);
  const VectorXd b = B.row(0).transpose(), v0 = -b;
  for (const auto& [name, M] : bad_mass_matrices(rng)) {
    const ImpactStatus expected =
        name == "nan" ? ImpactStatus::non_finite_input : ImpactStatus::degenerate;
    const auto g = generic_impact(G, b, M, v0);
    EXPECT_EQ(g.status, expected) << name;
    EXPECT_EQ(g.velocities_after, v0) << name;
    EXPECT_EQ(g.multipliers, VectorXd::Zero(1)) << name;
    EXPECT_EQ(g.mu, 0.0) << name;
    const auto t = two_phase_impact(G, b, M, v0, 0.5);
    EXPECT_EQ(t.status, expected) << name;
    EXPECT_EQ(t.velocities_after, v0) << name;
    EXPECT_EQ(t.velocities_inelastic, v0) << name;
    const auto k = kkt_impact(G, b, M, v0);
    EXPECT_EQ(k.status, expected) << name;
    EXPECT_EQ(k.velocities_after, v0) << name;
    const MultiContactImpact mc = multi_contact_impact(G, VectorXd::Zero(1), B,
                                                       VectorXd::Zero(2), M, v0, 1.0);
    EXPECT_EQ(mc.status, expected) << name;
    EXPECT_EQ(mc.velocities_after, v0) << name;
    EXPECT_EQ(mc.detail, name == "nan" ? MultiContactDetail::none
                                       : MultiContactDetail::non_positive_mass)
        << name;
  }
}

// The masses overloads are still chosen, unambiguously, with this header included: a vector of
// masses (fixed and dynamic sizes) and an Eigen expression for the masses of the multi-contact
// law; a badly scaled diagonal M (masses 1e-9..1e9) is not taken for a singular one.
TEST(MassMatrixImpact, OverloadsStayUnambiguous) {
  const Eigen::Vector3d b(0, 1, 0), m(1, 2, 3), v0(1, -1, 0);
  const Eigen::Matrix<double, 0, 3> G;
  EXPECT_EQ(generic_impact(G, b, m, v0).status, ImpactStatus::ok);
  EXPECT_EQ(generic_impact(G, b, Eigen::Matrix3d(m.asDiagonal()), v0).status, ImpactStatus::ok);
  const MultiContactImpact r = multi_contact_impact(
      MatrixXd(0, 3), VectorXd(0), MatrixXd(b.transpose()), VectorXd::Zero(1), VectorXd::Ones(3),
      VectorXd(v0), 1.0);
  EXPECT_EQ(r.status, ImpactStatus::ok);
  const VectorXd scaled = (VectorXd(3) << 1e-9, 1, 1e9).finished();
  const auto s = generic_impact(MatrixXd(0, 3), VectorXd(b), MatrixXd(scaled.asDiagonal()),
                                VectorXd(v0));
  EXPECT_EQ(s.status, ImpactStatus::ok);
  EXPECT_EQ(kinetic_energy(MatrixXd(scaled.asDiagonal()), VectorXd(v0)),
            kinetic_energy(scaled, VectorXd(v0)));
}

}  // namespace
}  // namespace impactgen
