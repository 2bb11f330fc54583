// @file impact_reference.hpp: a generated one-contact impact routine, in double and long double,
// against the high-precision reference (impactgen::reference_impact: the KKT system solved
// exactly, or with CLN at 50 digits for a non-rational model, at the exact rational values of the
// double inputs) at admissible states (admissible_states.hpp), every output of ImpactResult:
//   velocities_after      |v - v_ref|_M / V <= tol_gen = C n kappa_gen u (impact_bounds.hpp)
//   mu                    |mu - mu_ref| / |mu_ref| <= tol_gen + (2 n + 3) u / approach ratio:
//                         mu is proportional to gamma0 = b.v0 + b0, whose relative rounding
//                         (each b_i within (n + 3) u, the sum within n u of sum |b_i v0_i| + |b0|
//                         <= |b| |v0| + |b0|) the cancellation in gamma0 amplifies by
//                         (|b| |v0| + |b0|) / |gamma0| = 1 / approach ratio
//   multipliers           |C^T (lambda - lambda_ref)|_{M^-1} against the kkt_residual scale
//                         (|v0|_M + |v_ref|_M + |mu_ref| |b|_{M^-1} + sum |lambda_a| |C_a|_{M^-1})
//                         <= tol_gen
//   normal_velocity_before, normal_velocity_after
//                         |gamma - gamma_ref| <= 2 tol_gen (|b|_{M^-1} V + |b0|): gamma_after =
//                         b.v + b0 moves by |b.dv| <= |b|_{M^-1} |dv|_M <= |b|_{M^-1} V tol_gen,
//                         and evaluating b.v + b0 rounds by n u (|b|_{M^-1} |v|_M + |b0|), below
//                         the same term (|v|_M <= 2 V, kappa >= 1, C = 16 >= 2)
// with u the unit roundoff of each precision (V, kappa from the state's double data), and each
// bound widened by the data's own running error (data_error below: 4 kappa delta in tol_gen, the
// error of gamma0 in mu and the normal velocities), which a random model's cancellations make
// larger than the (n + 3) u that tol_gen assumes. A state where the reference finds M(q) not
// positive definite (a v2 model with an M(q) singular to 50 digits there) is not compared, and
// counted.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "admissible_states.hpp"
#include "impact_bounds.hpp"
#include "impactgen/model/model_ir.hpp"
#include "impactgen/reference/mass_matrix_at_state.hpp"
#include "impactgen/reference/reference_impact.hpp"
#include "impactgen/reference/state_file.hpp"
#include "model_adapter.hpp"
#include "plain_routine_reference.hpp"
#include "reference_metric.hpp"
#include "worst_ratio.hpp"

namespace impactgen_test {

// The worst observed / bound of each output over the states compared.
struct ImpactReferenceWorst {
  WorstRatio velocities, mu, impulse, gamma_before, gamma_after;
  explicit ImpactReferenceWorst(const std::string& what)
      : velocities(what + ": |v - v_ref|_M / V"),
        mu(what + ": |mu - mu_ref| / |mu_ref|"),
        impulse(what + ": bilateral impulse vs reference"),
        gamma_before(what + ": normal_velocity_before"),
        gamma_after(what + ": normal_velocity_after") {}
  // every ratio <= 1, each over at least `count` states
  void expect_ok(int count) const {
    velocities.expect_ok(count);
    mu.expect_ok(count);
    impulse.expect_ok(count);
    gamma_before.expect_ok(count);
    gamma_after.expect_ok(count);
  }
};

// The relative errors of the data an impact is computed from, at a state, in precision S: the
// running error bounds (RunningError<S>) of the generated contact gradient b, offset b0, bilateral
// rows C and mass matrix M (v1: the masses), norm-wise: delta_b = |err b| / |b|, delta_c = max_a
// |err C_a| / |C_a|, delta_m = |err M|_F / |M|_F (v1: max_i err m_i / m_i), and the absolute error
// of gamma0 = b.v0 + b0 they make, |err b| |v0| + err b0. A random model's expressions can lose
// digits to cancellation, where the (n + 3) u data term of the bound does not hold.
struct DataError {
  double rows = 0;    // delta_b + delta_c
  double mass = 0;    // delta_m
  double gamma0 = 0;  // |err b| |v0| + err b0
};

template <typename Model, typename S>
DataError data_error(const AdmissibleState<Model>& s) {
  using R = RunningError<S>;
  constexpr std::size_t n = Model::kN, r = Model::kR;
  const auto q = convert<R>(s.q);
  const auto params = convert_parameters<Model, R, double>(s.params);
  const R t(s.t);
  std::array<R, n> b{};
  std::array<R, r * n + 1> C{};
  std::array<R, n * n> M{};
  Model::contact_jacobian(s.contact, q.data(), t, params, b.data());
  Model::bilateral_rows(q.data(), t, params, C.data());
  Model::mass_matrix_at(q.data(), t, params, M.data());
  const R b0 = Model::contact_offset(s.contact, q.data(), t, params);
  // |err x| / |x| over entries [first, first + count)
  auto relative = [](const R* first, std::size_t count) {
    long double err = 0, size = 0;
    for (std::size_t i = 0; i < count; ++i) {
      err += static_cast<long double>(first[i].error()) * first[i].error();
      size += static_cast<long double>(first[i].value()) * first[i].value();
    }
    return size > 0 ? static_cast<double>(std::sqrt(err / size)) : 0.0;
  };
  DataError out;
  double delta_c = 0, delta_m = 0;
  for (std::size_t a = 0; a < r; ++a) delta_c = std::max(delta_c, relative(&C[a * n], n));
  if constexpr (Model::kGeneralized) {
    delta_m = relative(M.data(), n * n);
  } else {
    for (std::size_t i = 0; i < n; ++i) delta_m = std::max(delta_m, relative(&M[i * n + i], 1));
  }
  out.rows = relative(b.data(), n) + delta_c;
  out.mass = delta_m;
  long double b_err = 0, v_norm = 0;
  for (std::size_t i = 0; i < n; ++i) {
    b_err += static_cast<long double>(b[i].error()) * b[i].error();
    v_norm += static_cast<long double>(s.v0[i]) * s.v0[i];
  }
  out.gamma0 = static_cast<double>(std::sqrt(b_err) * std::sqrt(v_norm)) + b0.error();
  return out;
}

// records the S instantiation's impact at s against the reference ref into worst
template <typename Model, typename S>
void compare_impact_in(const AdmissibleState<Model>& s, const impactgen::ReferenceImpact& ref,
                       const std::string& where, ImpactReferenceWorst& worst) {
  using GiNaC::numeric;
  constexpr std::size_t n = Model::kN, r = Model::kR;
  const auto q = convert<S>(s.q), v0 = convert<S>(s.v0);
  const auto params = convert_parameters<Model, S, double>(s.params);
  typename Model::template Result<S> out{};
  const impactgen::ImpactStatus status =
      Model::impact(s.contact, q.data(), static_cast<S>(s.t), v0.data(), params, &out);
  ASSERT_EQ(status, impactgen::ImpactStatus::ok) << where;
  // the bound's data term (n + 3) u plus the data's own error delta: 4 kappa delta more for the
  // rows; a norm-wise error of M moves M^-1 (and so mu = (1 + e) gamma0 / b M^-1 b) by up to
  // cond2(M) times it, not only cond(H) of the diagonally scaled M
  const DataError data = data_error<Model, S>(s);
  const double kappa = kappa_gen<Model>(s.cond);
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s.data.metric.matrix(), Eigen::EigenvaluesOnly)
          .eigenvalues();
  const double cond_m = eigenvalues.maxCoeff() / eigenvalues.minCoeff();
  const double bound =
      tol(kappa, n, unit_roundoff<S>()) + 4 * kappa * data.rows + 4 * (kappa + cond_m) * data.mass;
  auto describe = [&] { return where; };
  const std::vector<std::vector<numeric>> ref_M = reference_mass_matrix(ref);
  std::vector<numeric> dv(n);
  Eigen::VectorXd v_ref(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    dv[i] = exact_of(out.velocities_after[i]) - ref.velocities_after[i];
    v_ref(static_cast<Eigen::Index>(i)) = ref.velocities_after[i].to_double();
  }
  worst.velocities.record(std::sqrt(exact_quadratic_form(ref_M, dv).to_double()) / s.scale, bound,
                          describe);
  const double mu_ref = ref.mu.to_double();
  const double n_u = static_cast<double>(n) * unit_roundoff<S>();
  worst.mu.record(std::abs((exact_of(out.mu) - ref.mu).to_double()) / std::abs(mu_ref),
                  bound + (2 * n_u + 3 * unit_roundoff<S>()) / s.approach_ratio +
                      data.gamma0 / std::abs(s.gamma0),
                  describe);
  // |C^T (lambda - lambda_ref)|_{M^-1} against the kkt_residual scale
  const MassMetric<double>& metric = s.data.metric;
  Eigen::VectorXd lambda_diff(static_cast<Eigen::Index>(r));
  double scale = s.v0_m + static_cast<double>(metric.norm(v_ref)) +
                 std::abs(mu_ref) * metric.inverse_norm(s.data.b);
  for (std::size_t a = 0; a < r; ++a) {
    lambda_diff(static_cast<Eigen::Index>(a)) =
        (exact_of(out.multipliers[a]) - ref.multipliers[a]).to_double();
    scale += std::abs(ref.multipliers[a].to_double()) *
             metric.inverse_norm(s.data.C.row(static_cast<Eigen::Index>(a)).transpose());
  }
  const Eigen::VectorXd impulse = s.data.C.transpose() * lambda_diff;
  worst.impulse.record(metric.inverse_norm(impulse) / scale, bound, describe);
  // plus the error of gamma0 from the data's (gamma_after = -e gamma0 inherits it)
  const double gamma_scale =
      2 * bound * (metric.inverse_norm(s.data.b) * s.scale + std::abs(s.data.b0)) + 2 * data.gamma0;
  worst.gamma_before.record(
      std::abs((exact_of(out.normal_velocity_before) - ref.normal_velocity_before).to_double()),
      gamma_scale, describe);
  worst.gamma_after.record(
      std::abs((exact_of(out.normal_velocity_after) - ref.normal_velocity_after).to_double()),
      gamma_scale, describe);
}

// compares the generated impact on each state of `states` with the reference, in double and
// long double; returns the number of states the reference refused (or found M(q) singular at)
template <typename Model>
int compare_impacts_with_reference(const impactgen::Model& ir,
                                   const std::vector<AdmissibleState<Model>>& states,
                                   ImpactReferenceWorst& worst_double,
                                   ImpactReferenceWorst& worst_long_double) {
  int refused = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const AdmissibleState<Model>& s = states[i];
    std::ostringstream where;
    where.precision(17);
    where << Model::name() << "/" << Model::contact_name(s.contact) << " state " << i << ": q = (";
    for (std::size_t j = 0; j < Model::kN; ++j) where << (j ? ", " : "") << s.q[j];
    where << "), v0 = (";
    for (std::size_t j = 0; j < Model::kN; ++j) where << (j ? ", " : "") << s.v0[j];
    where << "), t = " << s.t << ", cond(J) = " << s.cond.cond_j
          << ", normal ratio = " << s.cond.normal_ratio;
    impactgen::ReferenceImpact ref;
    try {
      ref = impactgen::reference_impact(ir, s.contact, exact_state<Model>(s), 50);
    } catch (const std::exception&) {
      // the reference's bounded evaluation calls some real powers non-real (issue 20, finding 2)
      ++refused;
      continue;
    }
    if (ref.status == impactgen::ImpactStatus::degenerate &&
        ref.reason == impactgen::kMassMatrixNotPositiveDefinite) {
      ++refused;
      continue;
    }
    if (ref.status != impactgen::ImpactStatus::ok) {
      ADD_FAILURE() << where.str() << ": the reference is not ok: " << ref.reason;
      continue;
    }
    compare_impact_in<Model, double>(s, ref, where.str(), worst_double);
    compare_impact_in<Model, long double>(s, ref, where.str(), worst_long_double);
  }
  return refused;
}

}  // namespace impactgen_test
