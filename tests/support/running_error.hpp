// @file running_error.hpp: a scalar that carries, with each floating-point value, a bound on its
// rounding error (running error analysis, Higham, "Accuracy and Stability of Numerical
// Algorithms", 2nd ed., sec. 3.3). A generated routine instantiated with RunningError<T> computes
// in `value` exactly what its T instantiation computes (same operations, same order) and in
// `error` a bound on |value - the exact value of the same expression at the same T inputs|. The
// bound is the conditioning of the evaluation times the unit roundoff of T times the magnitudes
// of the intermediate terms, accumulated operation by operation; it is rigorous up to terms of
// order u^2 (the u / (1 - u) factor covers the rounding of each operation itself).
// Bounded = RunningError<double>; RunningError<long double> bounds the long double instantiation.
//
// Supported: + - * / (also unary -), construction from an int, a double or a long double (an
// exact input or constant, or a long double literal rounded to T), and every function the
// printer emits (expression_dag.cpp): sqrt, sin, cos, tan, asin, acos, atan, sinh, cosh, tanh,
// exp, log, abs, atan2, copysign, pow. sqrt, sin, cos, exp and log are taken within 1 ulp of the
// exact result, the others within kLibraryUlps (glibc's libm-test-ulps lists at most 3 ulps for
// them on x86_64, double and long double). A function whose argument interval reaches a pole,
// a branch cut or the edge of its domain gets an infinite bound.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace impactgen_test {

template <typename T>
class RunningError {
 public:
  RunningError() = default;
  // an exact input (a state coordinate, a parameter, the time) or an exact constant Scalar(2)
  explicit RunningError(double x) : value_(static_cast<T>(x)) {}
  // an integer constant of the generated code (Scalar(2)): exact
  explicit RunningError(int x) : value_(static_cast<T>(x)) {}
  // a transcendental constant of the generated code, printed as a long double literal
  // (Scalar(3.14159...L)): rounded to T as the T instantiation rounds it, with the error of that
  // rounding plus the literal's own, at most the long double unit roundoff relative
  explicit RunningError(long double x)
      : value_(static_cast<T>(x)),
        error_(static_cast<T>(std::abs(static_cast<long double>(value_) - x)) +
               static_cast<T>(std::numeric_limits<long double>::epsilon() / 2) * std::abs(value_)) {
  }
  // a computed value with a known error bound
  static RunningError with_error(T value, T error) {
    RunningError b;
    b.value_ = value;
    b.error_ = error;
    return b;
  }

  T value() const { return value_; }
  T error() const { return error_; }

  // u / (1 - u): |fl(x op y) - (x op y)| <= ur |fl(x op y)| for a correctly rounded operation
  static constexpr T ur() {
    constexpr T u = std::numeric_limits<T>::epsilon() / 2;
    return u / (1 - u);
  }

  // sums and differences: the operands' errors add, plus the rounding of the result
  friend RunningError operator+(const RunningError& x, const RunningError& y) {
    const T v = x.value_ + y.value_;
    return with_error(v, x.error_ + y.error_ + ur() * std::abs(v));
  }
  friend RunningError operator-(const RunningError& x, const RunningError& y) {
    const T v = x.value_ - y.value_;
    return with_error(v, x.error_ + y.error_ + ur() * std::abs(v));
  }
  // negation is exact
  friend RunningError operator-(const RunningError& x) { return with_error(-x.value_, x.error_); }
  // x y - x* y* = x dy + y dx - dx dy for x = x* + dx, y = y* + dy
  friend RunningError operator*(const RunningError& x, const RunningError& y) {
    const T v = x.value_ * y.value_;
    return with_error(v, std::abs(x.value_) * y.error_ + std::abs(y.value_) * x.error_ +
                             x.error_ * y.error_ + ur() * std::abs(v));
  }
  // x / y - x* / y* = (dx - (x / y) dy) / y*, with |y*| >= |y| - dy (infinite when y may be 0)
  friend RunningError operator/(const RunningError& x, const RunningError& y) {
    const T v = x.value_ / y.value_;
    const T margin = std::abs(y.value_) - y.error_;
    const T propagated = margin > 0 ? (x.error_ + std::abs(v) * (1 + ur()) * y.error_) / margin
                                    : std::numeric_limits<T>::infinity();
    return with_error(v, propagated + ur() * std::abs(v));
  }

 private:
  T value_ = 0;
  T error_ = 0;
};

using Bounded = RunningError<double>;

// the library error allowed for the functions without a 1 ulp rule below
inline constexpr int kLibraryUlps = 4;

namespace running_error_detail {

// lo <= x* <= hi for every exact value x* within x's error (outward rounded)
template <typename T>
T lower(const RunningError<T>& x) {
  return std::nextafter(x.value() - x.error(), -std::numeric_limits<T>::infinity());
}
template <typename T>
T upper(const RunningError<T>& x) {
  return std::nextafter(x.value() + x.error(), std::numeric_limits<T>::infinity());
}

// f(x) for an f monotone on [lower(x), upper(x)]: f(x*) lies between the values at the ends, so
// |f(x) - f(x*)| <= the larger distance from f(x) to them; each of the three library values is
// within kLibraryUlps of the exact one
template <typename T, typename F>
RunningError<T> monotone(const RunningError<T>& x, F f) {
  const T v = f(x.value());
  const T lo = f(lower(x)), hi = f(upper(x));
  const T slack = 2 * kLibraryUlps * RunningError<T>::ur();
  const T spread = std::max(std::abs(lo - v), std::abs(hi - v)) * (1 + 2 * RunningError<T>::ur());
  const T error = spread + slack * (std::abs(v) + std::max(std::abs(lo), std::abs(hi)));
  return RunningError<T>::with_error(
      v, std::isnan(error) ? std::numeric_limits<T>::infinity() : error);
}

// an infinite bound: the argument's interval reaches a pole, a cut or the edge of the domain
template <typename T>
RunningError<T> unbounded(T value) {
  return RunningError<T>::with_error(value, std::numeric_limits<T>::infinity());
}

}  // namespace running_error_detail

// |sqrt(x) - sqrt(x*)| = |x - x*| / (sqrt(x) + sqrt(x*)) <= dx / sqrt(x); sqrt is correctly
// rounded
template <typename T>
RunningError<T> sqrt(const RunningError<T>& x) {
  const T v = std::sqrt(x.value());
  const T propagated = v > 0 ? x.error() / v : std::sqrt(x.error());
  return RunningError<T>::with_error(v, propagated + RunningError<T>::ur() * v);
}

// |x| with the sign of s, exactly; the sign is taken as computed: where it differs from the exact
// sign, both choices are valid (a Householder reflector's sign) and the outputs agree
template <typename T>
RunningError<T> copysign(const RunningError<T>& x, const RunningError<T>& s) {
  return RunningError<T>::with_error(std::copysign(x.value(), s.value()), x.error());
}

// |x| is 1-Lipschitz and exact
template <typename T>
RunningError<T> abs(const RunningError<T>& x) {
  return RunningError<T>::with_error(std::abs(x.value()), x.error());
}

// sin and cos are 1-Lipschitz; the library result is within 1 ulp (2 u relative)
template <typename T>
RunningError<T> sin(const RunningError<T>& x) {
  const T v = std::sin(x.value());
  return RunningError<T>::with_error(v, x.error() + 2 * RunningError<T>::ur() * std::abs(v));
}
template <typename T>
RunningError<T> cos(const RunningError<T>& x) {
  const T v = std::cos(x.value());
  return RunningError<T>::with_error(v, x.error() + 2 * RunningError<T>::ur() * std::abs(v));
}

// |exp(x) - exp(x*)| <= exp(x) (exp(dx) - 1); the library result within 1 ulp
template <typename T>
RunningError<T> exp(const RunningError<T>& x) {
  const T v = std::exp(x.value());
  return RunningError<T>::with_error(v, v * std::expm1(x.error()) + 2 * RunningError<T>::ur() * v);
}

// |log(x) - log(x*)| <= dx / (x - dx) (infinite when x may be <= 0); the library within 1 ulp
template <typename T>
RunningError<T> log(const RunningError<T>& x) {
  const T v = std::log(x.value());
  const T margin = x.value() - x.error();
  const T propagated = margin > 0 ? x.error() / margin : std::numeric_limits<T>::infinity();
  return RunningError<T>::with_error(v, propagated + 2 * RunningError<T>::ur() * std::abs(v));
}

// tan is increasing between two poles: monotone while cos keeps its sign over the interval
// (which is shorter than pi)
template <typename T>
RunningError<T> tan(const RunningError<T>& x) {
  using running_error_detail::lower, running_error_detail::upper;
  const T c = std::cos(x.value());
  if (!(x.error() < 1) || !(std::cos(lower(x)) * c > 0) || !(std::cos(upper(x)) * c > 0))
    return running_error_detail::unbounded(std::tan(x.value()));
  return running_error_detail::monotone(x, [](T y) { return std::tan(y); });
}

namespace running_error_detail {

// f monotone on [-1, 1] (asin, acos): an interval beyond it has no bound
template <typename T, typename F>
RunningError<T> on_unit_interval(const RunningError<T>& x, F f) {
  if (!(lower(x) >= -1) || !(upper(x) <= 1)) return unbounded(f(x.value()));
  return monotone(x, f);
}

}  // namespace running_error_detail

// asin and acos are monotone on [-1, 1]
template <typename T>
RunningError<T> asin(const RunningError<T>& x) {
  return running_error_detail::on_unit_interval(x, [](T y) { return std::asin(y); });
}
template <typename T>
RunningError<T> acos(const RunningError<T>& x) {
  return running_error_detail::on_unit_interval(x, [](T y) { return std::acos(y); });
}

// atan, sinh and tanh are increasing everywhere
template <typename T>
RunningError<T> atan(const RunningError<T>& x) {
  return running_error_detail::monotone(x, [](T y) { return std::atan(y); });
}
template <typename T>
RunningError<T> sinh(const RunningError<T>& x) {
  return running_error_detail::monotone(x, [](T y) { return std::sinh(y); });
}
template <typename T>
RunningError<T> tanh(const RunningError<T>& x) {
  return running_error_detail::monotone(x, [](T y) { return std::tanh(y); });
}

// cosh is monotone on either side of 0; an interval around 0 also reaches cosh(0) = 1
template <typename T>
RunningError<T> cosh(const RunningError<T>& x) {
  RunningError<T> out = running_error_detail::monotone(x, [](T y) { return std::cosh(y); });
  if (running_error_detail::lower(x) < 0 && running_error_detail::upper(x) > 0)
    out = RunningError<T>::with_error(
        out.value(),
        std::max(out.error(), std::abs(out.value() - 1) + 2 * kLibraryUlps * RunningError<T>::ur() *
                                                              std::abs(out.value())));
  return out;
}

// |d atan2(y, x)| <= (|x| dy + |y| dx) / r^2 <= (dx + dy) / r_min, r_min = r - (dx + dy) the
// least radius over the error box; the box must miss the origin and, for x < 0, the cut y = 0
template <typename T>
RunningError<T> atan2(const RunningError<T>& y, const RunningError<T>& x) {
  const T v = std::atan2(y.value(), x.value());
  const T reach = x.error() + y.error();
  const T r_min = std::hypot(x.value(), y.value()) * (1 - 2 * RunningError<T>::ur()) - reach;
  const bool on_cut = running_error_detail::lower(x) < 0 && std::abs(y.value()) <= y.error();
  if (!(r_min > 0) || on_cut) return running_error_detail::unbounded(v);
  return RunningError<T>::with_error(
      v, reach / r_min + 2 * kLibraryUlps * RunningError<T>::ur() * std::abs(v));
}

// x^y = exp(y log x) for x > 0 is monotone in x for each fixed y and in y for each fixed x, so
// over the error box its values lie between those at the four corners; a box reaching x <= 0 has
// no bound
template <typename T>
RunningError<T> pow(const RunningError<T>& x, const RunningError<T>& y) {
  using running_error_detail::lower, running_error_detail::upper;
  const T v = std::pow(x.value(), y.value());
  if (!(lower(x) > 0)) return running_error_detail::unbounded(v);
  T spread = 0, largest = std::abs(v);
  for (const T a : {lower(x), upper(x)}) {
    for (const T b : {lower(y), upper(y)}) {
      const T corner = std::pow(a, b);
      spread = std::max(spread, std::abs(corner - v));
      largest = std::max(largest, std::abs(corner));
    }
  }
  const T error = spread * (1 + 2 * RunningError<T>::ur()) +
                  2 * kLibraryUlps * RunningError<T>::ur() * (std::abs(v) + largest);
  return RunningError<T>::with_error(
      v, std::isnan(error) ? std::numeric_limits<T>::infinity() : error);
}

}  // namespace impactgen_test
