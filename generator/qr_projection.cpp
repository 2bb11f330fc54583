// @file qr_projection.cpp: the stable strategy. Unrolled modified Gram-Schmidt with one
// reorthogonalisation (MGS2) of the rows of J = C M^-1/2, so J = L Q^T with orthonormal Q
// and lower-triangular L; then r = (I - Q Q^T) M^-1/2 b, again with two passes, and
// R = -M^-1/2 r. Backward stable: errors track cond(J) u, not cond(a) u = cond(J)^2 u
// (theory.md section 4). Structural zeros of C propagate, so sparse rows stay cheap.
#include <map>

#include "bilateral_projection.hpp"
#include "symbolic_impact.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;

constexpr int kPasses = 2;  // "twice is enough" (Kahan, Parlett): orthogonal to working precision

class QrProjection final : public BilateralProjection {
 public:
  QrProjection(const ProjectionInputs& in, Definitions& defs)
      : C_(in.C),
        names_(in.coordinate_names),
        defs_(defs),
        k_(in.C.size()),
        n_(in.inv_m.size()),
        L_(k_, std::vector<ex>(k_, 0)),
        Q_(k_) {
    // one square root per point: its coordinates share the inverse mass
    std::map<ex, ex, GiNaC::ex_is_less> root_of;
    for (std::size_t i = 0; i < n_; ++i) {
      auto it = root_of.find(in.inv_m[i]);
      if (it == root_of.end())
        it = root_of
                 .emplace(in.inv_m[i], defs.define("sqrt_inv_m_" + std::to_string(root_of.size()),
                                                   GiNaC::sqrt(in.inv_m[i])))
                 .first;
      s_.push_back(it->second);
    }
    det_ratio_ = 1;
    for (std::size_t a = 0; a < k_; ++a) {
      std::vector<ex> w(n_);
      for (std::size_t i = 0; i < n_; ++i)
        w[i] = defs.define_grouped("J_" + std::to_string(a) + "_" + names_[i], C_[a][i] * s_[i]);
      const ex row_norm2 =
          defs.define("J_norm2_" + std::to_string(a),
                      sum_over(n_, [&](std::size_t i) { return GiNaC::pow(w[i], 2); }));
      for (int pass = 0; pass < kPasses; ++pass)
        for (std::size_t b = 0; b < a; ++b)
          L_[a][b] += remove_component(
              w, b, "w" + std::to_string(pass) + "_" + std::to_string(a) + "_" + std::to_string(b));
      const ex norm2 =
          defs.define("L2_" + std::to_string(a),
                      sum_over(n_, [&](std::size_t i) { return GiNaC::pow(w[i], 2); }));
      L_[a][a] = defs.define("L_" + std::to_string(a), GiNaC::sqrt(norm2));
      const ex inv_diag = defs.define("inv_L_" + std::to_string(a), 1 / L_[a][a]);
      for (std::size_t b = 0; b < a; ++b)
        L_[a][b] = defs.define("L_" + std::to_string(a) + "_" + std::to_string(b), L_[a][b]);
      Q_[a].resize(n_);
      for (std::size_t i = 0; i < n_; ++i)
        Q_[a][i] = defs.define_grouped("Q_" + std::to_string(a) + "_" + names_[i], w[i] * inv_diag);
      // A / prod a_aa = prod L_aa^2 / |J_a|^2, each factor in (0, 1] without cancellation (the
      // first row has nothing to be projected against: its factor is 1)
      if (a > 0) det_ratio_ *= norm2 / row_norm2;
    }
  }

  ProjectedGradient project(const std::string& name, const std::vector<ex>& b) override {
    ProjectedGradient out;
    std::vector<ex> r(n_);
    for (std::size_t i = 0; i < n_; ++i) r[i] = b[i] * s_[i];
    std::vector<ex> coefficient(k_, 0);  // c = Q^T M^-1/2 b
    for (int pass = 0; pass < kPasses; ++pass)
      for (std::size_t a = 0; a < k_; ++a)
        coefficient[a] += remove_component(
            r, a, "r" + std::to_string(pass) + "_" + name + "_" + std::to_string(a));
    for (std::size_t i = 0; i < n_; ++i) {
      out.scaled.push_back(-r[i]);
      out.R.push_back(defs_.define("R_" + name + "_" + names_[i], -s_[i] * r[i]));
    }
    out.sum_m_R2 = defs_.define("sum_m_R2_" + name,
                                sum_over(n_, [&](std::size_t i) { return GiNaC::pow(r[i], 2); }));
    // y = a^-1 C M^-1 b = L^-T c (back substitution)
    std::vector<ex> y(k_);
    for (std::size_t a = k_; a-- > 0;) {
      ex rhs = coefficient[a];
      for (std::size_t b = a + 1; b < k_; ++b) rhs -= L_[b][a] * y[b];
      y[a] = defs_.define("y_" + name + "_" + std::to_string(a), rhs / L_[a][a]);
    }
    out.multiplier_direction = y;
    return out;
  }

  std::vector<ex> correction(const std::vector<ex>& residual) override {
    // M^-1 C^T a^-1 res = M^-1/2 Q L^-1 res (forward substitution)
    std::vector<ex> z(k_), out(n_);
    for (std::size_t a = 0; a < k_; ++a) {
      ex rhs = residual[a];
      for (std::size_t b = 0; b < a; ++b) rhs -= L_[a][b] * z[b];
      z[a] = defs_.define("z_" + std::to_string(a), rhs / L_[a][a]);
    }
    for (std::size_t i = 0; i < n_; ++i)
      out[i] = s_[i] * sum_over(k_, [&](std::size_t a) { return Q_[a][i] * z[a]; });
    return out;
  }

  ex coupling(const std::vector<ex>&, const ProjectedGradient& j,
              const ProjectedGradient& l) override {
    // b_j . P b_l = r_j . r_l: symmetric and positive semidefinite by construction
    return sum_over(n_, [&](std::size_t i) { return j.scaled[i] * l.scaled[i]; });
  }

  ex det_ratio() const override { return det_ratio_; }

 private:
  // w -= (q_b . w) q_b over named intermediates; returns the removed coefficient q_b . w
  ex remove_component(std::vector<ex>& w, std::size_t b, const std::string& name) {
    const ex h = sum_over(n_, [&](std::size_t i) { return Q_[b][i] * w[i]; });
    if (h.is_zero()) return 0;  // disjoint supports: nothing to remove
    const ex named = defs_.define("h_" + name, h);
    for (std::size_t i = 0; i < n_; ++i)
      if (!Q_[b][i].is_zero()) w[i] = defs_.define(name + "_" + names_[i], w[i] - named * Q_[b][i]);
    return named;
  }

  const std::vector<std::vector<ex>>& C_;
  const std::vector<std::string>& names_;
  Definitions& defs_;
  std::size_t k_, n_;
  std::vector<ex> s_;               // m_i^-1/2
  std::vector<std::vector<ex>> L_;  // J = L Q^T, lower triangular
  std::vector<std::vector<ex>> Q_;  // orthonormal rows q_a (n entries each)
  ex det_ratio_;
};

}  // namespace

std::unique_ptr<BilateralProjection> make_qr_projection(const ProjectionInputs& in,
                                                        Definitions& defs) {
  return std::make_unique<QrProjection>(in, defs);
}

}  // namespace impactgen
