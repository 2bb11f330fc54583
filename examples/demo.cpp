// @file demo.cpp: for each example model, one impact computed three ways: by the generated
// routine (its strategy: cofactor or qr), by the generic Eigen path (QR) and by the high-precision
// reference (exact rationals / CLN at 50 digits), with the errors of the first two against the
// third.
#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ball_floor.hpp"
#include "circle_point_plane.hpp"
#include "double_pendulum_wall.hpp"
#include "dumbbell_floor.hpp"
#include "impactgen/admissible_state.hpp"
#include "impactgen/analysis/front_end.hpp"
#include "impactgen/generic_impact.hpp"
#include "impactgen/mass_matrix_impact.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/multi_contact.hpp"
#include "impactgen/reference/reference_impact.hpp"
#include "impactgen/reference/state_file.hpp"
#include "newtons_cradle.hpp"
#include "pendulum_slanted_wall.hpp"
#include "sphere_point_plane.hpp"
#include "triple_pendulum_wall.hpp"

namespace {

// true for a format v2 model (generalized coordinates: mass_matrix(q, [t,] params, M) instead of
// masses(params, m))
template <typename Model>
constexpr bool kGeneralized = requires(const double* q, double* out,
                                       const typename Model::template Parameters<double>& p) {
  Model::mass_matrix(q, p, out);
};

// M(q): the generated mass_matrix (v2) or diag(masses) (v1)
template <typename Model>
Eigen::MatrixXd mass_matrix_at(const Eigen::VectorXd& q,
                               const typename Model::template Parameters<double>& params) {
  const auto n = static_cast<Eigen::Index>(Model::kNumCoordinates);
  if constexpr (kGeneralized<Model>) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(n, n);
    Model::mass_matrix(q.data(), params, M.data());
    return M;
  } else {
    Eigen::VectorXd m(n);
    Model::masses(params, m.data());
    return m.asDiagonal();
  }
}

// v projected onto {G v = 0} in the metric M: v - M^-1 G^T (G M^-1 G^T)^-1 G v, through the
// Cholesky factor M = L L^T and a QR of (L^-1 G^T) (the M-closest admissible velocity)
Eigen::VectorXd project_velocities_in(const Eigen::MatrixXd& G, const Eigen::MatrixXd& M,
                                      const Eigen::VectorXd& v) {
  if (G.rows() == 0) return v;
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  const Eigen::MatrixXd L = llt.matrixL();
  const Eigen::MatrixXd Jt = L.triangularView<Eigen::Lower>().solve(G.transpose());  // L^-1 G^T
  const Eigen::VectorXd w = L.transpose() * v;                                       // L^T v
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Jt);
  const Eigen::MatrixXd Q1 = qr.householderQ() * Eigen::MatrixXd::Identity(Jt.rows(), Jt.cols());
  const Eigen::VectorXd w_free = w - Q1 * (Q1.transpose() * w);
  return L.transpose().triangularView<Eigen::Upper>().solve(w_free);
}

// Builds an admissible approaching state from a guess, then prints the three computations.
// `Model` is a generated header's `struct Model`.
template <typename Model>
bool demo(typename Model::Contact contact, std::vector<double> q_guess,
          std::vector<double> v_guess) {
  const char* name = Model::kName;
  const std::size_t contact_index = static_cast<std::size_t>(contact);
  const typename Model::template Parameters<double> params;
  const int n = static_cast<int>(Model::kNumCoordinates);
  const int k = static_cast<int>(Model::kNumConstraints);
  auto jacobian_G = [&](const Eigen::VectorXd& q) {
    Eigen::MatrixXd G(k, n);
    std::vector<double> g(static_cast<std::size_t>(k * n) + 1);
    Model::constraint_jacobian(q.data(), params, g.data());
    for (int a = 0; a < k; ++a)
      for (int i = 0; i < n; ++i)
        G(a, i) =
            g[static_cast<std::size_t>(a) * Model::kNumCoordinates + static_cast<std::size_t>(i)];
    return G;
  };
  auto gradient_b = [&](const Eigen::VectorXd& q) {
    Eigen::VectorXd b(n);
    Model::contact_jacobian(contact, q.data(), params, b.data());
    return b;
  };
  impactgen::ManifoldEquations eq;
  eq.residuals = [&](const Eigen::VectorXd& q) {
    Eigen::VectorXd r(k + 1);
    Model::constraint_residuals(q.data(), params, r.data());
    r(k) = Model::phi(contact, q.data(), params);
    return r;
  };
  eq.jacobian = [&](const Eigen::VectorXd& q) {
    Eigen::MatrixXd J(k + 1, n);
    J.topRows(k) = jacobian_G(q);
    J.row(k) = gradient_b(q).transpose();
    return J;
  };
  Eigen::VectorXd q = Eigen::Map<Eigen::VectorXd>(q_guess.data(), n);
  if (!impactgen::project_positions(eq, q)) {
    std::printf("%s: could not place the state on the constraint manifold\n", name);
    return false;
  }
  const Eigen::MatrixXd G = jacobian_G(q);
  const Eigen::VectorXd b = gradient_b(q);
  const Eigen::VectorXd v_start = Eigen::Map<Eigen::VectorXd>(v_guess.data(), n);
  // v1: the masses path, as the runtime offers it; v2: the metric of M(q)
  const Eigen::MatrixXd M = mass_matrix_at<Model>(q, params);
  const Eigen::VectorXd m = M.diagonal();
  Eigen::VectorXd v0 = kGeneralized<Model> ? project_velocities_in(G, M, v_start)
                                           : impactgen::project_velocities(G, m, v_start);
  if (b.dot(v0) > 0) v0 = -v0;  // make the contact approach

  typename Model::template ImpactResult<double> generated;
  const auto status = Model::impact(contact, q.data(), v0.data(), params, &generated);
  const auto generic = kGeneralized<Model> ? impactgen::generic_impact<double>(G, b, M, v0)
                                           : impactgen::generic_impact<double>(G, b, m, v0);

  impactgen::Diagnostics diags(name);
  const auto ir =
      impactgen::load_model(std::string(IMPACTGEN_SOURCE_DIR) + "/models/" + name + ".toml", diags);
  if (!ir) {
    std::fputs(diags.to_string().c_str(), stderr);
    return false;
  }
  impactgen::ExactState exact;
  for (int i = 0; i < n; ++i) {
    exact.positions.push_back(impactgen::exact_value_of(q(i)));
    exact.velocities.push_back(impactgen::exact_value_of(v0(i)));
  }
  for (const auto& p : ir->parameters) exact.parameters.push_back(p.default_value);
  const auto ref = impactgen::reference_impact(*ir, contact_index, exact, 50);
  const char* contact_name = ir->contacts[contact_index].name.c_str();

  std::printf(
      "\n%s / %s  (n = %d, k = %d, cond(J) = %.3g)  status: generated %s, generic %s, "
      "reference %s\n",
      name, contact_name, n, k, generic.cond_j, impactgen::to_string(status),
      impactgen::to_string(generic.status), impactgen::to_string(ref.status));
  const std::string generated_label = std::string("generated (") + Model::kStrategy + ")";
  std::printf("  %-6s %24s %24s   %s\n", "coord", generated_label.c_str(), "generic (Eigen QR)",
              "reference (50 digits)");
  double scale = v0.cwiseAbs().maxCoeff(), err_generated = 0, err_generic = 0;
  for (int i = 0; i < n; ++i) {
    const GiNaC::numeric& r = ref.velocities_after[static_cast<std::size_t>(i)];
    const double g = generated.velocities_after[static_cast<std::size_t>(i)];
    const double e = generic.velocities_after(i);
    err_generated =
        std::max(err_generated, GiNaC::abs(impactgen::exact_value_of(g) - r).to_double() / scale);
    err_generic =
        std::max(err_generic, GiNaC::abs(impactgen::exact_value_of(e) - r).to_double() / scale);
    std::printf("  %-6s %24.17g %24.17g   %s\n",
                ir->coordinates[static_cast<std::size_t>(i)].name.c_str(), g, e,
                impactgen::decimal_string(r, 50).c_str());
  }
  std::printf("  max error / max|v0|: generated %.2e, generic %.2e (unit roundoff 1.1e-16)\n",
              err_generated, err_generic);
  return status == impactgen::ImpactStatus::ok && generic.status == impactgen::ImpactStatus::ok &&
         ref.status == impactgen::ImpactStatus::ok;
}

// Newton's cradle: four contacts closed at once, the two-phase law three ways
bool demo_cradle() {
  const double q[5] = {0, 2, 4, 6, 8}, v0[5] = {1, 0, 0, 0, 0};
  const newtons_cradle::Parameters<double> params;
  newtons_cradle::MultiImpactResult_cradle<double> generated;
  const auto status = newtons_cradle::impact_cradle(q, v0, params, &generated);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(4, 5);
  for (int j = 0; j < 4; ++j) B(j, j) = -1, B(j, j + 1) = 1;
  const auto generic = impactgen::multi_contact_impact(
      Eigen::MatrixXd(0, 5), Eigen::VectorXd(0), B, Eigen::VectorXd::Zero(4),
      Eigen::VectorXd::Ones(5), Eigen::Map<const Eigen::VectorXd>(v0, 5), 1.0);
  impactgen::Diagnostics diags("newtons_cradle");
  const auto ir = impactgen::load_model(
      std::string(IMPACTGEN_SOURCE_DIR) + "/models/newtons_cradle.toml", diags);
  if (!ir) {
    std::fputs(diags.to_string().c_str(), stderr);
    return false;
  }
  impactgen::ExactState exact;
  for (int i = 0; i < 5; ++i) {
    exact.positions.push_back(impactgen::exact_value_of(q[i]));
    exact.velocities.push_back(impactgen::exact_value_of(v0[i]));
  }
  for (const auto& p : ir->parameters) exact.parameters.push_back(p.default_value);
  const auto ref = impactgen::reference_multi_impact(*ir, ir->impacts[0].contacts, exact, 50);
  std::printf(
      "\nnewtons_cradle / cradle (4 contacts at once, two-phase law)  status: generated %s, "
      "generic %s, reference %s\n",
      impactgen::to_string(status), impactgen::to_string(generic.status),
      impactgen::to_string(ref.status));
  std::printf("  %-6s %24s %24s   %s\n", "coord", "generated (enumeration)", "generic (Lemke)",
              "reference (exact)");
  for (int i = 0; i < 5; ++i)
    std::printf(
        "  %-6s %24.17g %24.17g   %s\n", newtons_cradle::kCoordinateNames[i],
        generated.velocities_after[static_cast<std::size_t>(i)], generic.velocities_after(i),
        impactgen::decimal_string(ref.velocities_after[static_cast<std::size_t>(i)], 17).c_str());
  std::printf(
      "  (this law gives (-3/5, 2/5, 2/5, 2/5, 2/5); a real cradle gives (0, 0, 0, 0, 1): "
      "see README)\n");
  return status == impactgen::ImpactStatus::ok && generic.status == impactgen::ImpactStatus::ok &&
         ref.status == impactgen::ImpactStatus::ok;
}

}  // namespace

int main() {
  std::printf("impactgen demo: one impact per example model, three ways\n");
  bool ok = true;
  ok &= demo<ball_floor::Model>(ball_floor::Contact::floor, {0.3, 0.0}, {1.0, -2.0});
  ok &=
      demo<pendulum_slanted_wall::Model>(pendulum_slanted_wall::Contact::wall, {0.6, -0.8}, {4, 3});
  ok &= demo<double_pendulum_wall::Model>(double_pendulum_wall::Contact::wall,
                                          {0.6, -0.8, 2.2, -2.0}, {0.8, 0.6, 2.0, 2.2});
  ok &= demo<dumbbell_floor::Model>(dumbbell_floor::Contact::floor1, {0, 0, 0.8, 0.6},
                                    {1, -2, 0.4, -1.2});
  ok &= demo<sphere_point_plane::Model>(sphere_point_plane::Contact::plane, {3, 0, 4}, {4, 1, -3});
  ok &= demo<circle_point_plane::Model>(circle_point_plane::Contact::wall, {1.2, 1.25, 1},
                                        {1.0, -0.5, 0.0});
  ok &= demo<triple_pendulum_wall::Model>(triple_pendulum_wall::Contact::wall,
                                          {0.6, -0.8, 1.08, -1.44, 1.5, -1.87},
                                          {0.8, 0.6, 1.5, 1.0, 2.0, 1.0});
  ok &= demo_cradle();
  std::printf("\n%s\n", ok ? "all impacts computed" : "SOME IMPACTS FAILED");
  return ok ? 0 : 1;
}
