// @file running_error.hpp: a scalar that carries, with each double value, a bound on its rounding
// error (running error analysis, Higham, "Accuracy and Stability of Numerical Algorithms",
// 2nd ed., sec. 3.3). A generated routine instantiated with Bounded computes in `value` exactly
// what its double instantiation computes (same operations, same order) and in `error` a bound on
// |value - the exact value of the same expression at the same double inputs|. The bound is the
// conditioning of the evaluation times the unit roundoff times the magnitudes of the
// intermediate terms, accumulated operation by operation; it is rigorous up to terms of order
// u^2 (the u / (1 - u) factor covers the rounding of each operation itself).
//
// Supported: + - * / (also unary -), construction from an int or a double (an exact input or
// constant), sqrt, sin, cos, exp, log. A generated routine that calls another function fails to
// compile here: add it with its own propagation rule.
#pragma once

#include <cmath>
#include <limits>

namespace impactgen_test {

class Bounded {
 public:
  Bounded() = default;
  // an exact input (a state coordinate, a parameter, the time) or an exact constant Scalar(2)
  explicit Bounded(double x) : value_(x) {}
  // an integer constant of the generated code (Scalar(2)): exact
  explicit Bounded(int x) : value_(x) {}
  // a transcendental constant of the generated code, printed as a long double literal
  // (Scalar(3.14159...L)): rounded to double as the double instantiation rounds it, with the
  // error of that rounding plus the literal's own, at most the long double unit roundoff relative
  explicit Bounded(long double x)
      : value_(static_cast<double>(x)),
        error_(static_cast<double>(std::abs(static_cast<long double>(value_) - x)) +
               static_cast<double>(std::numeric_limits<long double>::epsilon() / 2) *
                   std::abs(value_)) {}
  // a computed value with a known error bound
  static Bounded with_error(double value, double error) {
    Bounded b(value);
    b.error_ = error;
    return b;
  }

  double value() const { return value_; }
  double error() const { return error_; }

  // u / (1 - u): |fl(x op y) - (x op y)| <= ur |fl(x op y)| for a correctly rounded operation
  static constexpr double ur() {
    constexpr double u = std::numeric_limits<double>::epsilon() / 2;
    return u / (1 - u);
  }

  // sums and differences: the operands' errors add, plus the rounding of the result
  friend Bounded operator+(const Bounded& x, const Bounded& y) {
    const double v = x.value_ + y.value_;
    return with_error(v, x.error_ + y.error_ + ur() * std::abs(v));
  }
  friend Bounded operator-(const Bounded& x, const Bounded& y) {
    const double v = x.value_ - y.value_;
    return with_error(v, x.error_ + y.error_ + ur() * std::abs(v));
  }
  // negation is exact
  friend Bounded operator-(const Bounded& x) { return with_error(-x.value_, x.error_); }
  // x y - x* y* = x dy + y dx - dx dy for x = x* + dx, y = y* + dy
  friend Bounded operator*(const Bounded& x, const Bounded& y) {
    const double v = x.value_ * y.value_;
    return with_error(v, std::abs(x.value_) * y.error_ + std::abs(y.value_) * x.error_ +
                             x.error_ * y.error_ + ur() * std::abs(v));
  }
  // x / y - x* / y* = (dx - (x / y) dy) / y*, with |y*| >= |y| - dy (infinite when y may be 0)
  friend Bounded operator/(const Bounded& x, const Bounded& y) {
    const double v = x.value_ / y.value_;
    const double margin = std::abs(y.value_) - y.error_;
    const double propagated = margin > 0 ? (x.error_ + std::abs(v) * (1 + ur()) * y.error_) / margin
                                         : std::numeric_limits<double>::infinity();
    return with_error(v, propagated + ur() * std::abs(v));
  }

 private:
  double value_ = 0;
  double error_ = 0;
};

// |sqrt(x) - sqrt(x*)| = |x - x*| / (sqrt(x) + sqrt(x*)) <= dx / sqrt(x); sqrt is correctly
// rounded
inline Bounded sqrt(const Bounded& x) {
  const double v = std::sqrt(x.value());
  const double propagated = v > 0 ? x.error() / v : std::sqrt(x.error());
  return Bounded::with_error(v, propagated + Bounded::ur() * v);
}

// |x| with the sign of s, exactly; the sign is taken as computed: where it differs from the exact
// sign, both choices are valid (a Householder reflector's sign) and the outputs agree
inline Bounded copysign(const Bounded& x, const Bounded& s) {
  return Bounded::with_error(std::copysign(x.value(), s.value()), x.error());
}

// sin and cos are 1-Lipschitz; the library result is within 1 ulp (2 u relative)
inline Bounded sin(const Bounded& x) {
  const double v = std::sin(x.value());
  return Bounded::with_error(v, x.error() + 2 * Bounded::ur() * std::abs(v));
}
inline Bounded cos(const Bounded& x) {
  const double v = std::cos(x.value());
  return Bounded::with_error(v, x.error() + 2 * Bounded::ur() * std::abs(v));
}

// |exp(x) - exp(x*)| <= exp(x) (exp(dx) - 1); the library result within 1 ulp
inline Bounded exp(const Bounded& x) {
  const double v = std::exp(x.value());
  return Bounded::with_error(v, v * std::expm1(x.error()) + 2 * Bounded::ur() * v);
}

// |log(x) - log(x*)| <= dx / (x - dx) (infinite when x may be <= 0); the library within 1 ulp
inline Bounded log(const Bounded& x) {
  const double v = std::log(x.value());
  const double margin = x.value() - x.error();
  const double propagated =
      margin > 0 ? x.error() / margin : std::numeric_limits<double>::infinity();
  return Bounded::with_error(v, propagated + 2 * Bounded::ur() * std::abs(v));
}

}  // namespace impactgen_test
