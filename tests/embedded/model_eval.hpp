// @file model_eval.hpp: double-precision evaluation of a generated model's configuration-level
// routines through its `struct Model`, with or without time, the kinetic metric M(q) of a state
// and the admissibility residuals of an impact state; shared by the state generator and the
// comparison of the embedded test.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "model_adapter.hpp"  // TestModel: M(q) of either format

namespace embedded_test {

// The model's rows at one (q, t, params) in double; time is passed only to models that use it.
template <typename Model>
struct Eval {
  static constexpr std::size_t n = Model::kNumCoordinates;
  static constexpr std::size_t holonomic = Model::kNumConstraints;
  static constexpr std::size_t rows = Model::kNumBilateralRows;
  using Params = typename Model::template Parameters<double>;
  using Contact = typename Model::Contact;

  // f_a(q, t): the holonomic constraint residuals
  static std::array<double, holonomic + 1> residuals(const double* q, double t, const Params& p) {
    std::array<double, holonomic + 1> f{};
    if constexpr (Model::kUsesTime) {
      Model::constraint_residuals(q, t, p, f.data());
    } else {
      (void)t;
      Model::constraint_residuals(q, p, f.data());
    }
    return f;
  }

  // the velocity-level rows C (row-major) and offsets c: admissible velocities have C v + c = 0
  static void bilateral(const double* q, double t, const Params& p, double* C, double* c) {
    if constexpr (Model::kUsesTime) {
      Model::bilateral_rows(q, t, p, C);
      Model::bilateral_offsets(q, t, p, c);
    } else {
      (void)t;
      Model::bilateral_rows(q, p, C);
      Model::bilateral_offsets(q, p, c);
    }
  }

  // phi of contact j
  static double phi(std::size_t j, const double* q, double t, const Params& p) {
    if constexpr (Model::kUsesTime) {
      return Model::phi(Contact(j), q, t, p);
    } else {
      (void)t;
      return Model::phi(Contact(j), q, p);
    }
  }

  // M(q, t) row-major: the mass matrix of a format v2 model, diag(masses) for format v1
  static std::array<double, n * n> mass_matrix(const double* q, double t, const Params& p) {
    std::array<double, n * n> M{};
    impactgen_test::TestModel<Model>::mass_matrix_at(q, t, p, M.data());
    return M;
  }

  // the gradient b of contact j's phi and its offset dphi/dt
  static double gradient(std::size_t j, const double* q, double t, const Params& p, double* b) {
    if constexpr (Model::kUsesTime) {
      Model::contact_jacobian(Contact(j), q, t, p, b);
      return Model::contact_offset(Contact(j), q, t, p);
    } else {
      (void)t;
      Model::contact_jacobian(Contact(j), q, p, b);
      return Model::contact_offset(Contact(j), q, p);
    }
  }
};

// Euclidean norm of x[0..count)
inline double norm(const double* x, std::size_t count) {
  double s = 0;
  for (std::size_t i = 0; i < count; ++i) s += x[i] * x[i];
  return std::sqrt(s);
}

// The kinetic metric T = 1/2 v^T M v at one configuration, with its Cholesky factor M = L L^T:
// the norms a float error of the velocities and of the normal velocities is measured in.
template <std::size_t N>
class Metric {
 public:
  // factors M (row-major, symmetric); positive_definite() tells whether it could
  explicit Metric(const std::array<double, N * N>& M) : M_(M) {
    for (std::size_t j = 0; j < N && positive_definite_; ++j) {
      double pivot = M_[j * N + j];
      for (std::size_t k = 0; k < j; ++k) pivot -= L_[j * N + k] * L_[j * N + k];
      positive_definite_ = pivot > 0;
      L_[j * N + j] = std::sqrt(std::max(pivot, 0.0));
      for (std::size_t i = j + 1; i < N && positive_definite_; ++i) {
        double s = M_[i * N + j];
        for (std::size_t k = 0; k < j; ++k) s -= L_[i * N + k] * L_[j * N + k];
        L_[i * N + j] = s / L_[j * N + j];
      }
    }
  }

  // whether M is positive definite (in double); the norms below need it
  bool positive_definite() const { return positive_definite_; }

  // |v|_M = sqrt(v^T M v), twice the square root of the kinetic energy
  double norm(const double* v) const {
    double s = 0;
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t j = 0; j < N; ++j) s += v[i] * M_[i * N + j] * v[j];
    return std::sqrt(std::max(s, 0.0));
  }

  // |b|_{M^-1} = sqrt(b^T M^-1 b) = |L^-1 b|: the largest |b . v| over |v|_M = 1
  double dual_norm(const double* b) const {
    std::array<double, N> y{};
    double s = 0;
    for (std::size_t i = 0; i < N; ++i) {
      double x = b[i];
      for (std::size_t k = 0; k < i; ++k) x -= L_[i * N + k] * y[k];
      y[i] = x / L_[i * N + i];
      s += y[i] * y[i];
    }
    return std::sqrt(s);
  }

  // sqrt((M^-1)_ii) = |e_i|_{M^-1}: the largest |v_i| over |v|_M = 1
  double coordinate_reach(std::size_t i) const {
    std::array<double, N> e{};
    e[i] = 1;
    return dual_norm(e.data());
  }

 private:
  std::array<double, N * N> M_;
  std::array<double, N * N> L_{};
  bool positive_definite_ = true;
};

// How far a state is from admissible, each as a relative residual, and how it approaches.
struct Admissibility {
  double positions = 0;     // max |f_a| / (|grad f_a| max(|q|, 1)), the same for closed phi_j
  double velocities = 0;    // max |C_a v + c_a| / (|C_a| |v| + |c_a|)
  double approach = 0;      // min over the contacts of gamma_j / (|b_j| |v|) (< 0: approaching)
  double max_approach = 0;  // max of the same (sets: some contacts may separate)
  double normal_norm = 0;   // max |b_j|: normal velocities b . v round relative to |b| |v|
};

// the admissibility residuals of (q, t, v0) for the closed contacts `contacts`
template <typename Model>
Admissibility admissibility(const std::vector<std::size_t>& contacts, const double* q, double t,
                            const double* v0, const typename Eval<Model>::Params& p) {
  using E = Eval<Model>;
  constexpr std::size_t n = E::n;
  Admissibility a;
  const double q_scale = std::max(norm(q, n), 1.0);
  const double v_norm = norm(v0, n);
  std::array<double, E::rows * n + 1> C{};
  std::array<double, E::rows + 1> c{};
  E::bilateral(q, t, p, C.data(), c.data());
  const std::array<double, E::holonomic + 1> f = E::residuals(q, t, p);
  for (std::size_t r = 0; r < E::holonomic; ++r)  // the holonomic rows of C are the gradients
    a.positions = std::max(a.positions, std::abs(f[r]) / (norm(&C[r * n], n) * q_scale));
  for (std::size_t r = 0; r < E::rows; ++r) {
    double s = c[r];
    for (std::size_t i = 0; i < n; ++i) s += C[r * n + i] * v0[i];
    a.velocities =
        std::max(a.velocities, std::abs(s) / (norm(&C[r * n], n) * v_norm + std::abs(c[r])));
  }
  a.approach = 1;
  a.max_approach = -1;
  for (const std::size_t j : contacts) {
    std::array<double, n> b{};
    const double offset = E::gradient(j, q, t, p, b.data());
    a.positions =
        std::max(a.positions, std::abs(E::phi(j, q, t, p)) / (norm(b.data(), n) * q_scale));
    double gamma = offset;
    for (std::size_t i = 0; i < n; ++i) gamma += b[i] * v0[i];
    const double ratio = gamma / (norm(b.data(), n) * v_norm);
    a.normal_norm = std::max(a.normal_norm, norm(b.data(), n));
    a.approach = std::min(a.approach, ratio);
    a.max_approach = std::max(a.max_approach, ratio);
  }
  return a;
}

}  // namespace embedded_test
