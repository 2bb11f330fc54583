// @file test_hard_cases.cpp: accuracy over the hard-case families (tests/support/hard_cases.hpp),
// one test suite instance per family, every case in double and in float, every method measured
// against the 50-digit reference fed with the exact value of each input actually used.
//
// Bounds (the reasoning of tests/models/test_model_properties.cpp, whose file comment derives
// them; nothing here is tuned to the measurements). From the reference's exact data:
// cond(J), J = C M^-1/2, cond(a) = cond(J)^2, the normal ratio nr = |P b|_M^2 / (b^T M^-1 b)
// and the Hadamard ratio det(a) / prod a_aa. With u the unit roundoff of the case's precision
// and n the number of coordinates, err = |v - v_ref|_M / |v0|_M is held to tol = 16 n kappa u:
//   generated cofactor            kappa_cof = (cond(a) + 1) / sqrt(nr)
//   generated qr, generic QR      kappa_qr  = (cond(J) + 1) / sqrt(nr)
//   dense KKT (FullPivLU)         kappa_kkt = cond(a) + 1 / nr
//   generated default (auto)      its strategy's kappa
// A not_approaching result is held to the same bound as v = v0 (a grazing case whose b.v0 is
// below the rounding of its evaluation: the impulse it skips is ~ u |v0|_M / sqrt(nr)).
//
// The default routine is also held to the target, err <= 10 cond u with
// cond = max(cond(J), 1 / sqrt(nr)) wherever cond <= 1e6 (double). cond(J) alone cannot bound
// the normal_in_span family, where cond(J) = 1: there no method can beat u / sqrt(nr), because
// rounding b (or v0) by u moves the tangent part of b by u / sqrt(nr) relative to its size.
//
// Status of the generated routines. A routine's conditioning is 1 / (d sqrt(nr)) (cofactor) or
// 1 / sqrt(d nr) (qr), d = det(a) / prod a_aa (the bounds' cond(a) and cond(J) up to a small
// factor), and the status is degenerate exactly when n * conditioning * eps >= 1. With the
// same formula on the exact ratios (x = n cond_true eps), the test demands degenerate where
// x >= 4 and ok where x <= 1/4, with the returned conditioning within a factor 2 of cond_true
// there (a rounding error of d or nr of a few units of u, relative to ratios of at least
// (4 n eps)^2, moves it by far less). In the band between, either status is right. Every ok result
// of every method has finite outputs.
//
// Grazing (the two grazing families): v stays accurate (the bounds above hold), and so does
// gamma+ in absolute terms, |gamma+ - gamma+_ref| <= (tol + n u) |M^-1/2 b| |v0|_M (the error
// of v seen through b, plus the rounding of b.v); relative to |gamma+| = |b.v0| that is
// ~ u / approach ratio: gamma+ is not accurate relatively, and at approach ratios near u its
// sign is not either (theory.md section 4). The test prints that relative error.
//
// Format v2 (generalized coordinates, dense M(q): double_pendulum_angles). Derived, not tuned.
// Every method factors M first: the generated code M = L D L^T (unrolled), the runtime's
// mass-matrix overloads S M S = L L^T (Cholesky, S a power of two per coordinate, exact). Both
// are backward stable in M's diagonal scaling (Higham, ASNA, Thm 10.3; LDL^T is Cholesky with
// the roots moved into D): the computed factors are exact for M + dM, |dM_ij| <= gamma_{n+1}
// sqrt(M_ii M_jj), i.e. dH = D^-1/2 dM D^-1/2 with H = D^-1/2 M D^-1/2 (D = diag(M), unit
// diagonal) has |dH_ij| <= gamma_{n+1}, |dH|_2 <= n gamma_{n+1}; the triangular solves forming
// L^-1 C, L^-1 b, L^T v0 and v = L^-T u are backward stable in the same scaling (Thm 8.5). In
// the coordinates w = M^1/2 v the computed routine then solves the problem with the metric
// I + E, E = M^-1/2 dM M^-1/2, |E|_2 = |H^-1/2 dH H^-1/2|_2 <= |dH|_2 / lambda_min(H) <=
// n gamma_{n+1} cond(H) (lambda_max(H) >= 1: H has a unit diagonal). A metric I + E is the
// change of variables w' = (I + E)^1/2 w, which perturbs the transformed data J = C M^-1/2 and
// c = M^-1/2 b by |E| / 2 relative, and the v1 argument above (test_model_properties.cpp) turns
// a relative data perturbation into err <= 4 kappa_v1 x (perturbation), kappa_v1 computed from
// J, c (what the reference's exact data gives: cond(J), cond(a), nr with M(q)^-1). The data
// perturbation is (n + 3) u (v1's, the strategy on the computed transformed data) plus
// n gamma_{n+1} cond(H) / 2 (the factorization); for n = 2 that is 5 u + 3 cond(H) u <=
// 8 cond(H) u = 4 n cond(H) u, v1's budget (n + 3 <= 4 n) times cond(H). So, per method,
//   generated cofactor            kappa = cond(H) (cond(a) + 1) / sqrt(nr)
//   generated qr, householder     kappa = cond(H) (cond(J) + 1) / sqrt(nr)
//   generic QR (fixed, dynamic)   kappa = cond(H) (cond(J) + 1) / sqrt(nr)
//   dense KKT (kkt_impact: Cholesky, then FullPivLU of the unit-mass KKT)
//                                 kappa = cond(H) (cond(a) + 1 / nr)
// with the same C = 16: tol = 16 n cond(H) kappa_v1 u (for k = 0, kappa_v1 = 2 for all: tol =
// 64 cond(H) u). A first-order bound: it says nothing where cond(H) u ~ 1. It is sharp in
// nearly_straight: every method measures err = 0.04 .. 1.1 cond(H) u over the sweep (double,
// down to err 0.23 at cond(H) = 3.6e15), i.e. err / tol <= 0.018. For v1 models H = I:
// cond(H) = 1 and the bounds above are used unchanged. The target uses
// cond = cond(H) max(cond(J), 1 / sqrt(nr)) for v2 (the same factor). Status: the generated
// conditioning has M's factor kappa_M = |H|_F tr(H^-1) outside any root, so the exact
// conditioning of the status check is kappa_M / (d_a sqrt(nr)) (cofactor) and
// kappa_M / sqrt(d_a nr) (qr, householder), d_a = det(a) / prod a_aa; cond(H) <= kappa_M <=
// n^1.5 cond(H) (docs/theory.md), as the bound has it. The band rule (degenerate for x >= 4, ok
// with the estimate within a factor 2 for x <= 1/4) is held unchanged, and the test
// MassConditioningWithinAModestFactor holds the returned conditioning of every ok v2 result to
// [1/2, 2 n^1.5] times cond(H) d-part (the factor 2: the band rule's rounding allowance).
//
// Finding (issue 20, 7): the generated M factor was 1 / det(H) = prod M_ii / D_i, a product of n
// pivot ratios, which grows exponentially with a chain's length while cond(H) does not (a
// 20-link chain at cond(H) ~ 500 degenerate at a third of its states in double, float never ok
// from 12 links up: tests/models/chains/test_chain_conditioning.cpp). For n = 2, 1 / det(H) is
// within [1, 4] of cond(H), which is why these families did not show it.
//
// Finding (v2, fixed in the generator): the orthogonal strategies first had h once in d, under
// the root of 1 / sqrt(d nr). Since h comes from LDL^T's Schur complements (here D_2 = M_22 -
// M_21^2 / M_11), which cancel, the computed h has an absolute error of a few u: their check
// n eps / sqrt(h) >= 1 needed h <= (n eps)^2 to fire, so for h ~ u the status was rounding
// (double, bend 1e-8 .. 1e-10: degenerate where x = 3e-8 demanded ok; float, bend <= 1e-8: ok
// with conditioning 2158 from a computed h = 2.1e-7 of pure rounding), and where they answered
// ok they understated the error by ~ 1 / sqrt(h) (float, bend 3.16e-4, h = 1e-7: ok at
// n conditioning eps = 7.5e-4 with err 0.38; double, bend 3.16e-8: x = 1.3e-8, err 0.23).
//
// IMPACTGEN_TEST_VERBOSE=1 prints, per family, method and precision: the worst err / tol, the
// worst err / (cond(J) u) and err / (cond u) over ok results with cond(J) <= 1e6.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hard_cases.hpp"

namespace {

using impactgen::ImpactStatus;
using namespace impactgen_hard;

constexpr double kC = 16;               // tol = kC n kappa u (test_model_properties.cpp)
constexpr double kTargetFactor = 10;    // the target: 10 cond u
constexpr double kTargetMaxCond = 1e6;  // ... wherever cond <= 1e6
constexpr double kBand = 4;             // status: degenerate for x >= 4, ok for x <= 1/4

bool verbose() { return std::getenv("IMPACTGEN_TEST_VERBOSE") != nullptr; }

double epsilon(Precision p) { return 2 * unit_roundoff(p); }

double kappa_cof(const CaseEvaluation& e) { return (e.cond_a + 1) / std::sqrt(e.normal_ratio); }
double kappa_qr(const CaseEvaluation& e) { return (e.cond_j + 1) / std::sqrt(e.normal_ratio); }
double kappa_kkt(const CaseEvaluation& e) { return e.cond_a + 1 / e.normal_ratio; }

bool uses_cofactor(const CaseEvaluation& e, Method m) {
  return m == Method::generated_cofactor ||
         (m == Method::generated_default && e.default_strategy == "cofactor");
}

bool is_generated(Method m) {
  return m == Method::generated_cofactor || m == Method::generated_qr ||
         m == Method::generated_householder || m == Method::generated_default;
}

// the method's stated bound tol = kC n kappa u (v2: kappa times cond(H), see the file comment)
double tolerance(const CaseEvaluation& e, Method m) {
  double kappa = kappa_qr(e);
  if (uses_cofactor(e, m)) kappa = kappa_cof(e);
  if (m == Method::dense_kkt_lu) kappa = kappa_kkt(e);
  if (e.mass_matrix) kappa *= e.cond_h;
  return kC * static_cast<double>(e.n) * kappa * unit_roundoff(e.input.precision);
}

// the strategy's part of the conditioning a generated routine should report, from the exact
// ratios: 1 / (d sqrt(nr)) (cofactor) or 1 / sqrt(d nr)
double exact_projection_conditioning(const CaseEvaluation& e, Method m) {
  const double nr = e.normal_ratio;
  return uses_cofactor(e, m) ? 1 / (e.det_ratio * std::sqrt(nr)) : 1 / std::sqrt(e.det_ratio * nr);
}

// the conditioning a generated routine should report, from the exact ratios (v2: times
// kappa_M = |H|_F tr(H^-1), outside the root)
double exact_conditioning(const CaseEvaluation& e, Method m) {
  const double mass = e.mass_matrix ? e.mass_condition_bound : 1;
  return mass * exact_projection_conditioning(e, m);
}

// max(cond(J), 1 / sqrt(nr)): the conditioning of the projection of b (v2: times cond(H))
double target_conditioning(const CaseEvaluation& e) {
  const double projection = std::max(e.cond_j, 1 / std::sqrt(e.normal_ratio));
  return e.mass_matrix ? e.cond_h * projection : projection;
}

std::string describe(const CaseEvaluation& e) {
  std::ostringstream out;
  out.precision(6);
  out << e.input.model << "/" << e.input.family << " parameter " << e.input.parameter << " ("
      << to_string(e.input.precision) << "): cond(J) " << e.cond_j << ", nr " << e.normal_ratio
      << ", det ratio " << e.det_ratio << ", approach ratio " << e.approach_ratio;
  if (e.mass_matrix) out << ", cond(H) " << e.cond_h << ", det(H) " << e.mass_det_ratio;
  out << ", reference " << impactgen::to_string(e.reference_status);
  return out.str();
}

std::string describe(const CaseEvaluation& e, const MethodRun& r) {
  std::ostringstream out;
  out.precision(6);
  out << to_string(r.method) << " " << impactgen::to_string(r.status) << " err " << r.rel_error
      << " conditioning " << r.conditioning << " at " << describe(e);
  return out.str();
}

// The family's cases in both precisions, evaluated once per test program.
const std::vector<CaseEvaluation>& evaluations(std::size_t family) {
  static std::map<std::size_t, std::vector<CaseEvaluation>> cache;
  auto it = cache.find(family);
  if (it == cache.end()) {
    const HardFamily& f = hard_families()[family];
    std::vector<CaseEvaluation> out;
    for (Precision p : {Precision::double_, Precision::float_})
      for (double parameter : f.sweep) out.push_back(evaluate(f.make(parameter, p)));
    it = cache.emplace(family, std::move(out)).first;
  }
  return it->second;
}

// The worst of observed / bound per (method, precision), for the summary.
struct Worst {
  double ratio = 0;
  std::string where;
  void add(double observed, double bound, const std::string& what) {
    const double r = observed == 0 ? 0.0 : observed / bound;
    if (r > ratio || std::isnan(r)) {
      ratio = std::isnan(r) ? std::numeric_limits<double>::infinity() : r;
      where = what;
    }
  }
};

class HardCaseFamily : public ::testing::TestWithParam<std::size_t> {
 protected:
  const HardFamily& family() const { return hard_families()[GetParam()]; }
  const std::vector<CaseEvaluation>& cases() const { return evaluations(GetParam()); }
};

// The states are what hard_cases.hpp promises: on the manifold and tangent to working
// precision (4 u relative: the rounding of q, of the lengths and of v0, each <= u relative,
// enter f = |p - p'|^2 - l^2 and C v0 at most twice), approaching (the reference's b.v0 < 0)
// except where the approach ratio is below 8 u and rounding decides, and in double never
// exactly singular. In float, rounding may land a nearly singular state on the singular set
// (a contact normal rounded into the rod's direction, a rod of a far-off pendulum rounded to
// length 0): the reference is degenerate there, and so must every method be.
TEST_P(HardCaseFamily, StatesAreAdmissible) {
  int singular = 0;
  for (const CaseEvaluation& e : cases()) {
    const double u = unit_roundoff(e.input.precision);
    EXPECT_LE(e.manifold_residual, 4 * u) << describe(e);
    EXPECT_LE(e.tangency_residual, 4 * u) << describe(e);
    if (e.input.precision == Precision::double_) {
      EXPECT_NE(e.reference_status, ImpactStatus::degenerate) << describe(e);
      EXPECT_TRUE(std::isfinite(e.cond_j)) << describe(e);
    }
    singular += e.reference_status == ImpactStatus::degenerate || !std::isfinite(e.cond_j);
    if (e.reference_status == ImpactStatus::not_approaching) {
      EXPECT_LE(e.approach_ratio, 8 * u) << describe(e);
    }
  }
  if (verbose() && singular > 0)
    std::printf("  %-44s %d float states exactly singular\n",
                (family().model + "/" + family().family).c_str(), singular);
}

// Every method: an ok (or not_approaching) result within its stated bound, with finite outputs;
// gamma+ within its absolute bound.
TEST_P(HardCaseFamily, EveryMethodWithinItsBound) {
  std::map<std::pair<Method, Precision>, Worst> worst;
  int compared = 0;
  for (const CaseEvaluation& e : cases()) {
    const double u = unit_roundoff(e.input.precision);
    for (const MethodRun& r : e.runs) {
      EXPECT_NE(r.status, ImpactStatus::non_finite_input) << describe(e, r);  // inputs finite
      if (r.status == ImpactStatus::ok) {
        EXPECT_TRUE(r.outputs_finite) << describe(e, r);
      }
      if (e.reference_status == ImpactStatus::degenerate) {
        EXPECT_NE(r.status, ImpactStatus::ok) << describe(e, r);
      }
      if (r.status != ImpactStatus::ok && r.status != ImpactStatus::not_approaching) continue;
      if (e.reference_status == ImpactStatus::degenerate) continue;
      ++compared;
      if (e.reference_status == ImpactStatus::not_approaching &&
          r.status == ImpactStatus::not_approaching) {  // both v = v0 (also for singular data)
        EXPECT_EQ(r.rel_error, 0.0) << describe(e, r);
        continue;
      }
      const double tol = tolerance(e, r.method);
      EXPECT_LE(r.rel_error, tol) << describe(e, r) << ", bound " << tol;
      const double gamma_tol = tol + static_cast<double>(e.n) * u;
      EXPECT_LE(r.gamma_after_error, gamma_tol) << describe(e, r) << ", gamma+ bound " << gamma_tol;
      worst[{r.method, e.input.precision}].add(r.rel_error, tol, describe(e, r));
    }
  }
  EXPECT_GT(compared, 0);
  if (verbose())
    for (const auto& [key, w] : worst)
      std::printf("  %-44s %-20s %-6s worst err/tol %.3g\n",
                  (family().model + "/" + family().family).c_str(), to_string(key.first),
                  to_string(key.second), w.ratio);
}

// The default generated routine within 10 cond u where cond <= 1e6 (double).
TEST_P(HardCaseFamily, DefaultWithinTargetUpToCondOneMillion) {
  Worst by_cond_j, by_cond;
  int checked = 0;
  for (const CaseEvaluation& e : cases()) {
    if (e.input.precision != Precision::double_) continue;
    const double cond = target_conditioning(e), u = unit_roundoff(e.input.precision);
    if (!(cond <= kTargetMaxCond) || e.reference_status != ImpactStatus::ok) continue;
    const MethodRun& r = e.run(Method::generated_default);
    ASSERT_TRUE(r.status == ImpactStatus::ok || r.status == ImpactStatus::not_approaching)
        << describe(e, r);
    ++checked;
    EXPECT_LE(r.rel_error, kTargetFactor * cond * u) << describe(e, r);
    by_cond.add(r.rel_error, cond * u, describe(e, r));
    by_cond_j.add(r.rel_error, e.cond_j * u, describe(e, r));
  }
  EXPECT_GT(checked, 0);
  if (verbose())
    std::printf("  %-44s default (%s): max err/(cond(J) u) %.3g, max err/(cond u) %.3g over %d\n",
                (family().model + "/" + family().family).c_str(),
                cases().front().default_strategy.c_str(), by_cond_j.ratio, by_cond.ratio, checked);
}

// The status rule on the generated runs of the family: degenerate where
// x = n * conditioning * eps >= 4 (exact conditioning), ok with the returned conditioning within
// a factor 2 of the exact one where x <= 1/4. Returns the number of ok results checked.
int check_status_band(const std::vector<CaseEvaluation>& cases, int& degenerate) {
  int ok = 0;
  for (const CaseEvaluation& e : cases) {
    if (e.reference_status != ImpactStatus::ok) continue;
    for (const MethodRun& r : e.runs) {
      if (!is_generated(r.method) || r.status == ImpactStatus::not_approaching) continue;
      const double cond = exact_conditioning(e, r.method);
      const double x = static_cast<double>(e.n) * cond * epsilon(e.input.precision);
      if (x >= kBand) {
        EXPECT_EQ(r.status, ImpactStatus::degenerate)
            << describe(e, r) << ", x = " << x
            << (r.conditioning < 0 ? " (a negative conditioning: the computed det(a) < 0 passed "
                                     "the check n * conditioning * eps < 1)"
                                   : "");
        degenerate += r.status == ImpactStatus::degenerate;
      } else if (x <= 1 / kBand) {
        EXPECT_EQ(r.status, ImpactStatus::ok) << describe(e, r) << ", x = " << x;
        if (r.status != ImpactStatus::ok) continue;
        ++ok;
        EXPECT_LE(r.conditioning, 2 * cond) << describe(e, r) << ", exact " << cond;
        EXPECT_GE(r.conditioning, cond / 2) << describe(e, r) << ", exact " << cond;
      }
    }
  }
  return ok;
}

// Generated routines: degenerate exactly where n * conditioning * eps >= 1 (up to the band),
// and an accurate conditioning estimate where the result is trustworthy.
TEST_P(HardCaseFamily, GeneratedStatusFiresWhereTheEstimateReachesOne) {
  int degenerate = 0;
  const int ok = check_status_band(cases(), degenerate);
  EXPECT_GT(ok, 0);
  if (verbose())
    std::printf("  %-44s generated: %d ok, %d degenerate outside the band\n",
                (family().model + "/" + family().family).c_str(), ok, degenerate);
}

// Format v2: M's share of the returned conditioning is within a modest factor of the true
// cond(H): conditioning / (cond(H) x the strategy's exact part) in [1/2, 2 n^1.5] for every ok
// generated result (cond(H) <= kappa_M <= n^1.5 cond(H), and the band rule's factor 2 for the
// rounding of the computed ratios); kappa_M itself within [1, n^1.5] of cond(H) exactly.
TEST_P(HardCaseFamily, MassConditioningWithinAModestFactor) {
  if (!cases().front().mass_matrix) GTEST_SKIP() << "format v1: M is diagonal";
  double worst = 0;
  int checked = 0;
  for (const CaseEvaluation& e : cases()) {
    if (e.reference_status != ImpactStatus::ok) continue;
    const double spread = std::pow(static_cast<double>(e.n), 1.5);
    // (both rounded to double once: 2 eps apart at most)
    EXPECT_GE(e.mass_condition_bound, e.cond_h * (1 - 2 * std::numeric_limits<double>::epsilon()))
        << describe(e);
    EXPECT_LE(e.mass_condition_bound, spread * e.cond_h) << describe(e);
    for (const MethodRun& r : e.runs) {
      if (!is_generated(r.method) || r.status != ImpactStatus::ok) continue;
      const double truth = e.cond_h * exact_projection_conditioning(e, r.method);
      ++checked;
      EXPECT_GE(r.conditioning, truth / 2) << describe(e, r);
      EXPECT_LE(r.conditioning, 2 * spread * truth) << describe(e, r);
      worst = std::max(worst, r.conditioning / truth);
    }
  }
  EXPECT_GT(checked, 0);
  if (verbose())
    std::printf("  %-44s generated conditioning / truth <= %.3g over %d ok results\n",
                (family().model + "/" + family().family).c_str(), worst, checked);
}

// Grazing: v within its bound at every approach ratio (also asserted, with gamma+ in absolute
// terms, by EveryMethodWithinItsBound); the relative error of gamma+ is printed.
TEST_P(HardCaseFamily, GrazingKeepsVelocitiesAccurate) {
  if (family().family != "grazing") GTEST_SKIP() << "not a grazing family";
  int checked = 0;
  for (const CaseEvaluation& e : cases()) {
    const double u = unit_roundoff(e.input.precision);
    for (const MethodRun& r : e.runs) {
      if (r.status != ImpactStatus::ok || e.reference_status != ImpactStatus::ok) continue;
      ++checked;
      EXPECT_LE(r.rel_error, tolerance(e, r.method)) << describe(e, r);
      if (verbose() &&
          (r.method == Method::generated_default || r.method == Method::generic_qr_dynamic))
        std::printf(
            "  %-36s %-6s ratio %8.2e %-20s err(v) %8.2e rel err(gamma+) %8.2e (u/ratio %8.2e)\n",
            (family().model + "/grazing").c_str(), to_string(e.input.precision), e.input.parameter,
            to_string(r.method), r.rel_error, r.gamma_after_rel_error, u / e.approach_ratio);
    }
  }
  EXPECT_GT(checked, 0);
}

std::string family_name(const ::testing::TestParamInfo<std::size_t>& info) {
  const HardFamily& f = hard_families()[info.param];
  return f.model + "_" + f.family;
}

INSTANTIATE_TEST_SUITE_P(Families, HardCaseFamily,
                         ::testing::Range<std::size_t>(0, hard_families().size()), family_name);

}  // namespace
