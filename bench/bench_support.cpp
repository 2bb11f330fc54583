// @file bench_support.cpp: the dynamic-size numerics of impactgen_bench (bench_common.hpp),
// compiled once instead of in every model's translation unit.
#include "bench_common.hpp"

namespace impactgen_bench {

template <class S>
Eigen::Matrix<S, Dynamic, 1> plain_kkt_partial_lu(const Data<S, Dynamic, Dynamic>& d) {
  const Eigen::Index n = d.b.size(), k = d.G.rows(), s = n + k + 1;
  const S gamma0 = d.b.dot(d.v0) + d.offset;
  if (!(gamma0 < S(0))) return d.v0;
  Eigen::Matrix<S, Dynamic, Dynamic> kkt = Eigen::Matrix<S, Dynamic, Dynamic>::Zero(s, s);
  if (d.generalized) {
    kkt.topLeftCorner(n, n) = d.M;  // format v2: M(q)
  } else {
    kkt.topLeftCorner(n, n).diagonal() = d.masses;
  }
  kkt.block(0, n, n, k) = d.G.transpose();
  kkt.block(n, 0, k, n) = d.G;
  kkt.col(n + k).head(n) = d.b;
  kkt.row(n + k).head(n) = d.b.transpose();
  Eigen::Matrix<S, Dynamic, 1> rhs = Eigen::Matrix<S, Dynamic, 1>::Zero(s);
  rhs(n + k) = S(-2) * gamma0;
  const Eigen::Matrix<S, Dynamic, 1> x = kkt.partialPivLu().solve(rhs);
  return d.v0 + x.head(n);
}

template Eigen::VectorXf plain_kkt_partial_lu(const Data<float, Dynamic, Dynamic>&);
template Eigen::VectorXd plain_kkt_partial_lu(const Data<double, Dynamic, Dynamic>&);

Eigen::VectorXd min_norm_solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  return A.completeOrthogonalDecomposition().solve(b);
}

double condition_number(const Eigen::MatrixXd& A) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
  const Eigen::VectorXd& sv = svd.singularValues();
  if (sv.size() == 0) return 1;
  return sv(sv.size() - 1) > 0 ? sv(0) / sv(sv.size() - 1)
                               : std::numeric_limits<double>::infinity();
}

LawMatrices law_matrices(const Geometry& g, const Eigen::VectorXd& v0) {
  const Eigen::Index n = g.metric.size();
  // M^-1: 1 / m for v1, W W^T with W = L^-T for v2 (mass_metric.hpp)
  const Eigen::MatrixXd inv_m =
      g.metric.diagonal() ? Eigen::MatrixXd(g.metric.masses().cwiseInverse().asDiagonal())
                          : Eigen::MatrixXd(g.metric.from_unit_columns(
                                g.metric.unit_rows(Eigen::MatrixXd::Identity(n, n)).transpose()));
  Eigen::MatrixXd proj = inv_m;  // P = M^-1 - M^-1 C^T a^+ C M^-1
  LawMatrices m;
  m.u_free = v0;
  if (g.C.rows() > 0) {
    const Eigen::MatrixXd a = g.C * inv_m * g.C.transpose();
    const auto cod = a.completeOrthogonalDecomposition();
    const Eigen::MatrixXd mc = inv_m * g.C.transpose();
    proj -= mc * cod.solve(mc.transpose());
    m.u_free -= mc * cod.solve(g.C * v0 + g.c);
  }
  m.R = -(proj * g.B.transpose());
  m.D = g.B * proj * g.B.transpose();
  m.q1 = g.B * m.u_free + g.b0;
  m.gamma0 = g.B * v0 + g.b0;
  return m;
}

LemkeLaw lemke_law(const double* D_data, const double* R_data, const double* q1,
                   const double* e_data, const double* u_free, std::size_t n_, std::size_t p_) {
  using RowMajor = Eigen::Matrix<double, Dynamic, Dynamic, Eigen::RowMajor>;
  const auto n = static_cast<Eigen::Index>(n_), p = static_cast<Eigen::Index>(p_);
  const Eigen::MatrixXd D = Eigen::Map<const RowMajor>(D_data, p, p);
  const Eigen::Map<const RowMajor> R(R_data, p, n);
  const Eigen::Map<const Eigen::VectorXd> e(e_data, p);
  LemkeLaw out;
  const impactgen::LcpResult phase1 =
      impactgen::solve_lcp(D, Eigen::Map<const Eigen::VectorXd>(q1, p));
  if (phase1.status != impactgen::LcpStatus::solved) return out;
  const Eigen::VectorXd q2 = phase1.w.cwiseMax(0.0) + D * e.cwiseProduct(phase1.z);
  const impactgen::LcpResult phase2 = impactgen::solve_lcp(D, q2);
  if (phase2.status != impactgen::LcpStatus::solved) return out;
  const Eigen::VectorXd total = (1.0 + e.array()).matrix().cwiseProduct(phase1.z) + phase2.z;
  out.v = Eigen::Map<const Eigen::VectorXd>(u_free, n) - R.transpose() * total;
  out.iterations = phase1.iterations + phase2.iterations;
  return out;
}

std::vector<std::string>& open_contact_models() {
  static std::vector<std::string> models;
  return models;
}

std::vector<std::string>& sympy_unavailable_models() {
  static std::vector<std::string> models;
  return models;
}

}  // namespace impactgen_bench
