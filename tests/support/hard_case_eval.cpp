// @file hard_case_eval.cpp: evaluate() of hard_cases.hpp: every method on one hard case, in the
// case's precision, measured exactly against the 50-digit reference.
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "hard_cases.hpp"
#include "impactgen/analysis/front_end.hpp"
#include "impactgen/generic_impact.hpp"
#include "impactgen/mass_matrix_impact.hpp"
#include "impactgen/model/diagnostics.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/reference/reference_impact.hpp"
#include "impactgen/reference/state_file.hpp"
#include "jacobi_eigen.hpp"
#include "parameters.hpp"  // for_each_parameter

// The models of the families, each in four strategies: auto (no suffix), cofactor, qr,
// householder. The auto headers of models/*.toml come from the example headers, those of
// models/hard/*.toml and the suffixed ones from tests/support/hard_cases.cmake.
#include "double_pendulum_angles.hpp"
#include "double_pendulum_angles_cofactor.hpp"
#include "double_pendulum_angles_householder.hpp"
#include "double_pendulum_angles_qr.hpp"
#include "double_pendulum_wall.hpp"
#include "double_pendulum_wall_cofactor.hpp"
#include "double_pendulum_wall_householder.hpp"
#include "double_pendulum_wall_qr.hpp"
#include "offset_pendulum.hpp"
#include "offset_pendulum_cofactor.hpp"
#include "offset_pendulum_householder.hpp"
#include "offset_pendulum_qr.hpp"
#include "pendulum_slanted_wall.hpp"
#include "pendulum_slanted_wall_cofactor.hpp"
#include "pendulum_slanted_wall_householder.hpp"
#include "pendulum_slanted_wall_qr.hpp"
#include "point_two_spheres.hpp"
#include "point_two_spheres_cofactor.hpp"
#include "point_two_spheres_householder.hpp"
#include "point_two_spheres_qr.hpp"
#include "rigid_triangle.hpp"
#include "rigid_triangle_cofactor.hpp"
#include "rigid_triangle_householder.hpp"
#include "rigid_triangle_qr.hpp"
#include "sphere_point_plane.hpp"
#include "sphere_point_plane_cofactor.hpp"
#include "sphere_point_plane_householder.hpp"
#include "sphere_point_plane_qr.hpp"
#include "triple_pendulum_wall.hpp"
#include "triple_pendulum_wall_cofactor.hpp"
#include "triple_pendulum_wall_householder.hpp"
#include "triple_pendulum_wall_qr.hpp"

namespace impactgen_hard {
namespace {

using GiNaC::numeric;
using impactgen::ImpactStatus;
using Matrix = JacobiMatrix;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kReferenceDigits = 50;
constexpr int kEigenDigits = 80;  // cond(a) up to ~1e40 resolved to 40 digits

// --- exact and high-precision linear algebra on the reference's data -------------------------

numeric dot(const std::vector<numeric>& x, const std::vector<numeric>& y) {
  numeric s = 0;
  for (std::size_t i = 0; i < x.size(); ++i) s += x[i] * y[i];
  return s;
}

// x^T M^-1 y in the reference's metric
using InverseMetric =
    std::function<numeric(const std::vector<numeric>&, const std::vector<numeric>&)>;

// cond(a), cond(J), the normal ratio and the Hadamard ratio from the exact data, through the
// eigen-decomposition of a at kEigenDigits digits (a counts as singular when its smallest
// eigenvalue is below 1e-70 times its largest: cond(J) = inf); inner(x, y) = x^T M^-1 y
void conditioning(const impactgen::ReferenceImpact& ref, const InverseMetric& inner,
                  CaseEvaluation& e) {
  const auto& C = ref.constraint_jacobian;
  const auto& b = ref.contact_gradient;
  const std::size_t k = C.size();
  if (k == 0) return;
  Matrix a(k, std::vector<numeric>(k));
  std::vector<numeric> ab(k);
  numeric diag = 1;
  for (std::size_t p = 0; p < k; ++p) {
    for (std::size_t q = 0; q < k; ++q) a[p][q] = inner(C[p], C[q]);
    ab[p] = inner(C[p], b);
    diag *= a[p][p];
  }
  const long saved = GiNaC::Digits;
  GiNaC::Digits = kEigenDigits;
  std::vector<numeric> lambda;
  Matrix V;
  eigen_decomposition(a, lambda, V);
  numeric lo = lambda[0], hi = lambda[0], det = 1, along = 0;  // along = a_b . a^-1 a_b
  for (std::size_t i = 0; i < k; ++i) {
    lo = std::min(lo, lambda[i]);
    hi = std::max(hi, lambda[i]);
    det *= lambda[i];
  }
  const bool singular = !(lo > hi * GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -70)));
  if (!singular) {
    for (std::size_t i = 0; i < k; ++i) {
      numeric component = 0;
      for (std::size_t p = 0; p < k; ++p) component += V[p][i] * ab[p];
      along += component * component / lambda[i];
    }
  }
  const numeric bmb = inner(b, b);
  e.det_ratio = singular || diag.is_zero() ? 0.0 : (det / diag).to_double();
  e.cond_a = singular ? std::numeric_limits<double>::infinity() : (hi / lo).to_double();
  e.cond_j = std::sqrt(e.cond_a);
  e.normal_ratio = singular ? kNaN : ((bmb - along) / bmb).to_double();
  GiNaC::Digits = saved;
}

// M^-1 of the reference's symmetric positive definite M by Gauss-Jordan elimination without
// pivoting, at kEigenDigits digits (exact where M is rational)
Matrix inverse_mass_matrix(const Matrix& M) {
  const std::size_t n = M.size();
  const long saved = GiNaC::Digits;
  GiNaC::Digits = kEigenDigits;
  Matrix a = M, inv(n, std::vector<numeric>(n, 0));
  for (std::size_t i = 0; i < n; ++i) inv[i][i] = 1;
  for (std::size_t p = 0; p < n; ++p) {
    const numeric pivot = a[p][p];
    if (pivot.is_zero()) throw std::runtime_error("hard cases: M(q) is singular at the state");
    for (std::size_t j = 0; j < n; ++j) {
      a[p][j] /= pivot;
      inv[p][j] /= pivot;
    }
    for (std::size_t r = 0; r < n; ++r) {
      if (r == p || a[r][p].is_zero()) continue;
      const numeric factor = a[r][p];
      for (std::size_t j = 0; j < n; ++j) {
        a[r][j] -= factor * a[p][j];
        inv[r][j] -= factor * inv[p][j];
      }
    }
  }
  GiNaC::Digits = saved;
  return inv;
}

// cond2(H), det(H) = det M / prod M_ii and the generated bound kappa_M = |H|_F tr(H^-1) of
// H = D^-1/2 M D^-1/2, D = diag(M), from the eigenvalues of H at kEigenDigits digits (format v2)
void mass_matrix_conditioning(const Matrix& M, CaseEvaluation& e) {
  const ScaledMassConditioning c = scaled_mass_conditioning(M, kEigenDigits);
  e.mass_matrix = true;
  e.cond_h = c.cond_h;
  e.mass_det_ratio = c.det_h;
  e.mass_condition_bound = c.kappa;
}

// --- the methods -----------------------------------------------------------------------------

bool is_generated(Method m) {
  return m == Method::generated_cofactor || m == Method::generated_qr ||
         m == Method::generated_householder || m == Method::generated_default;
}

// What a method returned, in double (exact: float -> double is exact).
struct Outcome {
  ImpactStatus status = ImpactStatus::degenerate;
  std::vector<double> v, lambda;
  double mu = 0, gamma_after = 0, conditioning = kNaN;
};

template <typename T>
bool all_finite(const std::vector<T>& xs) {
  for (const T& x : xs)
    if (!std::isfinite(x)) return false;
  return true;
}

// Parameters<S> of a generated model from values in model-file order
template <typename Model, typename S>
typename Model::template Parameters<S> parameters_of(const std::vector<double>& values) {
  typename Model::template Parameters<S> p{};
  std::size_t i = 0;
  impactgen_test::for_each_parameter<Model::kNumParameters>(
      p, [&](S& x) { x = static_cast<S>(values[i++]); });
  return p;
}

template <typename Model, typename S>
Outcome run_generated(std::size_t contact, const std::vector<double>& q,
                      const std::vector<double>& v0, const std::vector<double>& values) {
  constexpr std::size_t n = Model::kNumCoordinates;
  std::array<S, n> qs{}, vs{};
  for (std::size_t i = 0; i < n; ++i) {
    qs[i] = static_cast<S>(q[i]);
    vs[i] = static_cast<S>(v0[i]);
  }
  const auto params = parameters_of<Model, S>(values);
  typename Model::template ImpactResult<S> r{};
  Outcome o;
  o.status = Model::impact(static_cast<typename Model::Contact>(contact), qs.data(), vs.data(),
                           params, &r);
  if (o.status != ImpactStatus::ok && o.status != ImpactStatus::not_approaching) return o;
  o.v.assign(r.velocities_after.begin(), r.velocities_after.end());
  o.lambda.assign(r.multipliers.begin(), r.multipliers.end());
  o.mu = r.mu;
  o.gamma_after = r.normal_velocity_after;
  if (o.status == ImpactStatus::ok) o.conditioning = r.conditioning();
  return o;
}

template <typename Result>
Outcome outcome_of(const Result& r) {
  Outcome o;
  o.status = r.status;
  if (o.status != ImpactStatus::ok && o.status != ImpactStatus::not_approaching) return o;
  for (Eigen::Index i = 0; i < r.velocities_after.size(); ++i)
    o.v.push_back(static_cast<double>(r.velocities_after(i)));
  for (Eigen::Index a = 0; a < r.multipliers.size(); ++a)
    o.lambda.push_back(static_cast<double>(r.multipliers(a)));
  o.mu = r.mu;
  o.gamma_after = r.normal_velocity_after;
  return o;
}

// true for a format v1 model (per-coordinate masses), false for v2 (M(q): mass_matrix)
template <typename Model, typename S>
constexpr bool kHasMasses = requires(const typename Model::template Parameters<S>& p, S* m) {
  Model::masses(p, m);
};

// the generic runtime routines on the data (C, b, and the masses or M(q)) evaluated by the
// generated model in S: the masses overloads (v1) or the mass-matrix overloads (v2)
template <typename Model, typename S>
Outcome run_generic(Method method, std::size_t contact, const std::vector<double>& q,
                    const std::vector<double>& v0, const std::vector<double>& values) {
  constexpr int n = static_cast<int>(Model::kNumCoordinates);
  constexpr int k = static_cast<int>(Model::kNumBilateralRows);
  std::array<S, n> qs{}, b{};
  std::array<S, static_cast<std::size_t>(k * n + 1)> C{};  // + 1: never a zero-size array
  Eigen::Matrix<S, n, 1> v0s;
  for (int i = 0; i < n; ++i) {
    qs[i] = static_cast<S>(q[i]);
    v0s(i) = static_cast<S>(v0[i]);
  }
  const auto params = parameters_of<Model, S>(values);
  Model::bilateral_rows(qs.data(), params, C.data());
  Model::contact_jacobian(static_cast<typename Model::Contact>(contact), qs.data(), params,
                          b.data());
  Eigen::Matrix<S, k, n> G;
  for (int a = 0; a < k; ++a)
    for (int i = 0; i < n; ++i)
      G(a, i) = C[static_cast<std::size_t>(a) * static_cast<std::size_t>(n) +
                  static_cast<std::size_t>(i)];
  const Eigen::Matrix<S, n, 1> bv = Eigen::Map<const Eigen::Matrix<S, n, 1>>(b.data());
  using MatX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  using VecX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  // the masses (v1) or M(q) (v2): the runtime's overloads on either
  auto run_with = [&](const auto& mass_data, const auto& mass_data_dynamic) {
    switch (method) {
      case Method::generic_qr_fixed:
        return outcome_of(impactgen::generic_impact(G, bv, mass_data, v0s));
      case Method::generic_qr_dynamic:
        return outcome_of(
            impactgen::generic_impact(MatX(G), VecX(bv), mass_data_dynamic, VecX(v0s)));
      case Method::dense_kkt_lu:
        return outcome_of(impactgen::kkt_impact(MatX(G), VecX(bv), mass_data_dynamic, VecX(v0s)));
      default:
        throw std::logic_error("run_generic: not a generic method");
    }
  };
  if constexpr (kHasMasses<Model, S>) {
    std::array<S, n> m{};
    Model::masses(params, m.data());
    const Eigen::Matrix<S, n, 1> mv = Eigen::Map<const Eigen::Matrix<S, n, 1>>(m.data());
    return run_with(mv, VecX(mv));
  } else {
    std::array<S, static_cast<std::size_t>(n * n)> mm{};
    Model::mass_matrix(qs.data(), params, mm.data());
    const Eigen::Matrix<S, n, n> M =
        Eigen::Map<const Eigen::Matrix<S, n, n, Eigen::RowMajor>>(mm.data());
    return run_with(M, MatX(M));
  }
}

// every method in scalar S
template <typename Cofactor, typename Qr, typename Householder, typename Default, typename S>
std::vector<Outcome> run_all(std::size_t contact, const std::vector<double>& q,
                             const std::vector<double>& v0, const std::vector<double>& values) {
  std::vector<Outcome> out;
  for (Method method : kMethods) {
    switch (method) {
      case Method::generated_cofactor:
        out.push_back(run_generated<Cofactor, S>(contact, q, v0, values));
        break;
      case Method::generated_qr:
        out.push_back(run_generated<Qr, S>(contact, q, v0, values));
        break;
      case Method::generated_householder:
        out.push_back(run_generated<Householder, S>(contact, q, v0, values));
        break;
      case Method::generated_default:
        out.push_back(run_generated<Default, S>(contact, q, v0, values));
        break;
      default:
        out.push_back(run_generic<Default, S>(method, contact, q, v0, values));
        break;
    }
  }
  return out;
}

// A model's three headers behind one interface.
struct ModelRunner {
  std::size_t n = 0, k = 0;
  std::string default_strategy;
  std::vector<double> defaults;  // parameter defaults, model-file order
  std::vector<Outcome> (*run_double)(std::size_t, const std::vector<double>&,
                                     const std::vector<double>&, const std::vector<double>&);
  std::vector<Outcome> (*run_float)(std::size_t, const std::vector<double>&,
                                    const std::vector<double>&, const std::vector<double>&);
  // q, params -> max relative residual of [f; phi_c] (evaluated in long double)
  double (*manifold_residual)(std::size_t, const std::vector<double>&, const std::vector<double>&);
};

template <typename Model>
double manifold_residual(std::size_t contact, const std::vector<double>& q,
                         const std::vector<double>& values) {
  using LD = long double;
  constexpr std::size_t n = Model::kNumCoordinates, k = Model::kNumConstraints;
  std::array<LD, n> ql{}, b{};
  std::array<LD, k + 1> f{};
  std::array<LD, k * n + 1> G{};
  LD q_norm = 1;
  for (std::size_t i = 0; i < n; ++i) ql[i] = q[i];
  for (std::size_t i = 0; i < n; ++i) q_norm += ql[i] * ql[i];
  q_norm = std::max<LD>(1, std::sqrt(q_norm - 1));
  const auto params = parameters_of<Model, LD>(values);
  const auto c = static_cast<typename Model::Contact>(contact);
  Model::constraint_residuals(ql.data(), params, f.data());
  Model::constraint_jacobian(ql.data(), params, G.data());
  Model::contact_jacobian(c, ql.data(), params, b.data());
  auto norm = [](const LD* x) {
    LD s = 0;
    for (std::size_t i = 0; i < n; ++i) s += x[i] * x[i];
    return std::sqrt(s);
  };
  double worst =
      static_cast<double>(std::abs(Model::phi(c, ql.data(), params)) / (norm(b.data()) * q_norm));
  for (std::size_t a = 0; a < k; ++a)
    worst = std::max(worst, static_cast<double>(std::abs(f[a]) / (norm(&G[a * n]) * q_norm)));
  return worst;
}

template <typename Cofactor, typename Qr, typename Householder, typename Default>
ModelRunner make_runner() {
  ModelRunner r;
  r.n = Default::kNumCoordinates;
  r.k = Default::kNumBilateralRows;
  r.default_strategy = Default::kStrategy;
  typename Default::template Parameters<double> p{};
  impactgen_test::for_each_parameter<Default::kNumParameters>(
      p, [&](double& x) { r.defaults.push_back(x); });
  r.run_double = &run_all<Cofactor, Qr, Householder, Default, double>;
  r.run_float = &run_all<Cofactor, Qr, Householder, Default, float>;
  r.manifold_residual = &manifold_residual<Default>;
  return r;
}

#define IMPACTGEN_HARD_MODEL(stem)                                                            \
  {                                                                                           \
#stem, make_runner < stem##_cofactor::Model, stem##_qr::Model, stem##_householder::Model, \
        stem::Model>()                                                                        \
  }

const std::map<std::string, ModelRunner>& runners() {
  static const std::map<std::string, ModelRunner> map = {
      IMPACTGEN_HARD_MODEL(double_pendulum_angles), IMPACTGEN_HARD_MODEL(double_pendulum_wall),
      IMPACTGEN_HARD_MODEL(offset_pendulum),        IMPACTGEN_HARD_MODEL(pendulum_slanted_wall),
      IMPACTGEN_HARD_MODEL(point_two_spheres),      IMPACTGEN_HARD_MODEL(rigid_triangle),
      IMPACTGEN_HARD_MODEL(sphere_point_plane),     IMPACTGEN_HARD_MODEL(triple_pendulum_wall)};
  return map;
}

// the model IR of a stem, loaded once
const impactgen::Model& model_ir(const std::string& stem) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<impactgen::Model>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(stem);
  if (it == cache.end()) {
    impactgen::Diagnostics diags;
    auto model = impactgen::load_model(model_path(stem), diags);
    if (!model) throw std::runtime_error("hard cases: cannot load model " + stem);
    it = cache.emplace(stem, std::make_unique<impactgen::Model>(std::move(*model))).first;
  }
  return *it->second;
}

// |x|_M^2 = x^T M x (exact zeros of M skipped: v1's diagonal M gives sum m_i x_i^2)
numeric m_norm2(const Matrix& M, const std::vector<numeric>& x) {
  numeric s = 0;
  for (std::size_t i = 0; i < M.size(); ++i)
    for (std::size_t j = 0; j < M.size(); ++j)
      if (!M[i][j].is_zero()) s += M[i][j] * x[i] * x[j];
  return s;
}

double ratio_sqrt(const numeric& num2, const numeric& den2) {
  return num2.is_zero() ? 0.0 : std::sqrt((num2 / den2).to_double());
}

// One method's outcome against the reference (comparable: the reference has a result): the
// errors in M's norm relative to |v0|_M^2 = v0_m2, gamma+ against |M^-1/2 b|^2 = c_norm2
MethodRun measure_run(Method method, const Outcome& o, const impactgen::ReferenceImpact& ref,
                      bool comparable, const numeric& v0_m2, const numeric& c_norm2) {
  MethodRun r;
  r.method = method;
  r.status = o.status;
  r.conditioning = o.conditioning;
  const bool has_result = o.status == ImpactStatus::ok || o.status == ImpactStatus::not_approaching;
  if (o.status == ImpactStatus::ok)
    r.outputs_finite = all_finite(o.v) && all_finite(o.lambda) && std::isfinite(o.mu) &&
                       std::isfinite(o.gamma_after) &&
                       (!is_generated(r.method) || std::isfinite(o.conditioning));
  if (!has_result || !comparable || o.v.size() != ref.velocities_after.size() || !all_finite(o.v) ||
      !std::isfinite(o.mu) || !std::isfinite(o.gamma_after)) {
    r.rel_error = r.mu_rel_error = r.gamma_after_error = r.gamma_after_rel_error = kNaN;
    return r;
  }
  std::vector<numeric> diff;
  for (std::size_t i = 0; i < o.v.size(); ++i)
    diff.push_back(impactgen::exact_value_of(o.v[i]) - ref.velocities_after[i]);
  r.rel_error = ratio_sqrt(m_norm2(ref.mass_matrix, diff), v0_m2);
  r.mu_rel_error =
      ref.mu.is_zero()
          ? kNaN
          : std::abs(((impactgen::exact_value_of(o.mu) - ref.mu) / ref.mu).to_double());
  const numeric dg = impactgen::exact_value_of(o.gamma_after) - ref.normal_velocity_after;
  r.gamma_after_error = ratio_sqrt(dg * dg, c_norm2 * v0_m2);
  r.gamma_after_rel_error =
      ref.normal_velocity_after.is_zero()
          ? kNaN
          : ratio_sqrt(dg * dg, ref.normal_velocity_after * ref.normal_velocity_after);
  return r;
}

}  // namespace

const MethodRun& CaseEvaluation::run(Method method) const {
  for (const MethodRun& r : runs)
    if (r.method == method) return r;
  throw std::logic_error("CaseEvaluation::run: method not run");
}

CaseEvaluation evaluate(const HardCase& hard_case) {
  const auto found = runners().find(hard_case.model);
  if (found == runners().end()) throw std::runtime_error("hard cases: no model " + hard_case.model);
  const ModelRunner& runner = found->second;
  const impactgen::Model& ir = model_ir(hard_case.model);
  CaseEvaluation e;
  e.input = hard_case;
  e.n = runner.n;
  e.k = runner.k;
  e.default_strategy = runner.default_strategy;
  std::size_t contact = ir.contacts.size();
  for (std::size_t c = 0; c < ir.contacts.size(); ++c)
    if (ir.contacts[c].name == hard_case.contact) contact = c;
  if (contact == ir.contacts.size() || hard_case.q.size() != e.n || hard_case.v0.size() != e.n ||
      runner.defaults.size() != ir.parameters.size())
    throw std::runtime_error("hard cases: bad case for " + hard_case.model);
  // the inputs actually used: every value rounded to the case's precision
  const bool single = hard_case.precision == Precision::float_;
  auto used = [&](double x) { return single ? static_cast<double>(static_cast<float>(x)) : x; };
  std::vector<double> q, v0, values = runner.defaults;
  for (std::size_t i = 0; i < e.n; ++i) {
    q.push_back(used(hard_case.q[i]));
    v0.push_back(used(hard_case.v0[i]));
  }
  for (const auto& [name, value] : hard_case.parameters) {
    std::size_t j = 0;
    while (j < ir.parameters.size() && ir.parameters[j].name != name) ++j;
    if (j == ir.parameters.size())
      throw std::runtime_error("hard cases: " + hard_case.model + " has no parameter " + name);
    values[j] = value;
  }
  for (double& x : values) x = used(x);
  e.input.q = q;
  e.input.v0 = v0;

  impactgen::ExactState exact;
  for (std::size_t i = 0; i < e.n; ++i) {
    exact.positions.push_back(impactgen::exact_value_of(q[i]));
    exact.velocities.push_back(impactgen::exact_value_of(v0[i]));
  }
  for (double x : values) exact.parameters.push_back(impactgen::exact_value_of(x));
  const impactgen::ReferenceImpact ref =
      impactgen::reference_impact(ir, contact, exact, kReferenceDigits);
  // the metric: M^-1 = diag(1/m) exactly (v1), or M(q)^-1 at kEigenDigits digits (v2)
  const Matrix& M = ref.mass_matrix;
  if (M.size() != e.n)
    throw std::runtime_error("hard cases: the reference of " + hard_case.model + " has no M");
  const bool v1 = ref.masses.size() == e.n;
  const Matrix inverse = v1 ? Matrix{} : inverse_mass_matrix(M);
  const InverseMetric inner = [&](const std::vector<numeric>& x, const std::vector<numeric>& y) {
    numeric s = 0;
    for (std::size_t i = 0; i < e.n; ++i) {
      if (v1) {
        s += x[i] * y[i] / ref.masses[i];
        continue;
      }
      for (std::size_t j = 0; j < e.n; ++j) s += x[i] * inverse[i][j] * y[j];
    }
    return s;
  };
  e.reference_status = ref.status;
  conditioning(ref, inner, e);
  if (!v1) mass_matrix_conditioning(M, e);
  e.manifold_residual = runner.manifold_residual(contact, q, values);
  const std::vector<numeric>& b = ref.contact_gradient;
  const std::vector<numeric>& v0x = exact.velocities;
  const numeric v0_2 = dot(v0x, v0x), v0_m2 = m_norm2(M, v0x);
  e.approach_ratio = ratio_sqrt(dot(b, v0x) * dot(b, v0x), dot(b, b) * v0_2);
  for (const auto& row : ref.constraint_jacobian)
    e.tangency_residual = std::max(e.tangency_residual,
                                   ratio_sqrt(dot(row, v0x) * dot(row, v0x), dot(row, row) * v0_2));
  const numeric c_norm2 = inner(b, b);  // |M^-1/2 b|^2

  const std::vector<Outcome> outcomes =
      single ? runner.run_float(contact, q, v0, values) : runner.run_double(contact, q, v0, values);
  const bool comparable =
      ref.status == ImpactStatus::ok || ref.status == ImpactStatus::not_approaching;
  for (std::size_t j = 0; j < outcomes.size(); ++j)
    e.runs.push_back(measure_run(kMethods[j], outcomes[j], ref, comparable, v0_m2, c_norm2));
  return e;
}

}  // namespace impactgen_hard
