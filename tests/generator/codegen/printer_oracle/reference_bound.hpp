// @file reference_bound.hpp: the printer oracle's reference: an expression's value at 50 digits
// at an exact point, with a bound on the rounding error of ANY straight-line evaluation of it
// that the printer may write, in double and in long double (a running error analysis over the
// GiNaC tree, Higham, "Accuracy and Stability of Numerical Algorithms", 2nd ed., sec. 3.3).
//
// The rules, per node, with u the unit roundoff of the precision (2^-53, 2^-64), v the exact
// value and e the bound of each operand (errors are absolute):
//   input (exact at the point)            e = 0
//   literal c: Scalar(n), |n| <= 2^24     e = 0
//              (Scalar(p) / Scalar(q))    e = u |c|                (one rounded division)
//              Scalar(<36 digits>L)       e = (u + u_ld + 1e-35) |c| (decimal, then the Scalar)
//   pi                                    e = (u + u_ld + 1e-35) pi
//   sum of k terms (any order)            e = sum e_i + (k - 1) u sum (|v_i| + e_i)
//   product of n factors (any order)      e = sum_i e_i prod_{j != i} (|v_j| + e_j)
//                                             + (n - 1) u prod (|v_j| + e_j)
//   b^n, n > 0 integer (n - 1 products)   the product rule over n copies of b
//   b^(n + 1/2) (b^n * sqrt(b))           sqrt: e = e_b / (sqrt(b - e_b) + sqrt(b)) + u (...)
//   b^r, b^y otherwise (pow)              e = |b^y| expm1(|y| rho + e_y (|log b| + rho))
//                                             + libm, rho = e_b / (b - e_b)
//   1 / D (negative powers, divisions)    e = e_D / (|D| (|D| - e_D)) + u (...)
//   f(x), libm                            e = L e_x + 2 c u (|f| + L e_x), L a Lipschitz
//                                             constant of f on [x - e_x, x + e_x]
// (the printer's product a / (b * b) rounds no more often than the product a * (1 / (b * b))
// the rule counts; x + x -> 2 x, folded coefficients and flattened products only remove
// roundings). c = kLibmUlps: glibc's manual ("Known Maximum Errors in Math Functions") lists at
// most 3 ulp for these functions in double and long double on x86_64; 1 ulp <= 2 u |f|.
// Each propagation term holds for every error within the operand's bound when the operand stays
// at least half its distance from the function's singularity (checked: otherwise the point is
// refused, "near a pole or branch cut"); the rounding terms take (k - 1) u for gamma_{k-1} =
// (k - 1) u / (1 - (k - 1) u), first order: the safety factor kSafetyFactor of the test covers
// that and the bound's own double arithmetic.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <map>
#include <optional>

namespace printer_oracle {

inline constexpr std::size_t kPrecisions = 2;  // double, long double
inline constexpr std::array<double, kPrecisions> kUnitRoundoff = {0x1p-53, 0x1p-64};
inline constexpr double kLibmUlps = 4;
inline constexpr int kReferenceDigits = 50;

// a value at kReferenceDigits and its error bound in each precision
struct BoundedValue {
  GiNaC::numeric value;
  std::array<double, kPrecisions> error{};
};

// Evaluates expressions at one point: `point` maps every input symbol to an exact rational,
// `definitions` maps intermediate symbols to their formulas (evaluated once each, as the
// printed code computes them once). Sets GiNaC::Digits for its calls.
class ReferenceEvaluator {
 public:
  ReferenceEvaluator(const GiNaC::exmap& point, const GiNaC::exmap& definitions)
      : point_(point), definitions_(definitions) {}
  // nullopt when the point is not admissible for `e`: a value is not real or not finite, huge
  // (above 1e12) or tiny (non-zero below 1e-100), or an operand is within twice its error bound of
  // a pole or branch cut
  std::optional<BoundedValue> evaluate(const GiNaC::ex& e);

 private:
  BoundedValue node(const GiNaC::ex& e);
  BoundedValue uncached(const GiNaC::ex& e);
  BoundedValue power(const GiNaC::ex& e);
  BoundedValue function(const GiNaC::ex& e);

  const GiNaC::exmap& point_;
  const GiNaC::exmap& definitions_;
  std::map<GiNaC::ex, BoundedValue, GiNaC::ex_is_less> memo_;
};

}  // namespace printer_oracle
