// @file qr_projection.cpp: a stable strategy. Unrolled modified Gram-Schmidt of the bilateral
// rows C in the inner product <x, y> = x M^-1 y, which is MGS on the rows of J = C M^-1/2
// without forming M^-1/2; and square-root free: the rows W_a are left unnormalised
// (d_a = <W_a, W_a>), so C = U W with U unit lower triangular. Then
// t = b - sum_a (<W_a, t> / d_a) W_a, P b = M^-1 t, R = -M^-1 t. This is MGS on [J^T, b]: its
// residual t and coefficients are backward stable (Bjorck 1967; Bjorck and Paige 1992), so
// errors track cond(J) u, not cond(a) u = cond(J)^2 u (theory.md section 4); a second pass
// would only make W orthogonal to working precision, which nothing here needs. Structural
// zeros of C propagate, but W_a fills in (a chain: W_N is dense), see householder_projection.
#include "impactgen/symbolic/bilateral_projection.hpp"
#include "impactgen/symbolic/symbolic_impact.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;

constexpr int kPasses =
    1;  // MGS on [C; b]: backward stable for the least-squares residual (Bjorck)

class QrProjection final : public OrthogonalProjection {
 public:
  QrProjection(const ProjectionInputs& in, Definitions& defs)
      : OrthogonalProjection(in.inv_m),
        names_(in.coordinate_names),
        defs_(defs),
        k_(in.C.size()),
        n_(in.inv_m.size()),
        U_(k_, std::vector<ex>(k_, 0)),
        W_(k_),
        inv_d_(k_) {
    for (std::size_t a = 0; a < k_; ++a) {
      std::vector<ex> w = in.C[a];
      for (int pass = 0; pass < kPasses; ++pass)
        for (std::size_t b = 0; b < a; ++b)
          U_[a][b] += remove_component(
              w, b, "w" + std::to_string(pass) + "_" + std::to_string(a) + "_" + std::to_string(b));
      for (std::size_t b = 0; b < a; ++b)
        U_[a][b] = defs.define("U_" + std::to_string(a) + "_" + std::to_string(b), U_[a][b]);
      W_[a] = w;
      Wm_.emplace_back(n_);
      for (std::size_t i = 0; i < n_; ++i)
        Wm_[a][i] =
            defs.define_grouped("Wm_" + std::to_string(a) + "_" + names_[i], w[i] * inv_m_[i]);
      const ex d = defs.define("d_" + std::to_string(a), with_row(a, w));
      inv_d_[a] = defs.define("inv_d_" + std::to_string(a), 1 / d);
      // A / prod a_aa = prod d_a / <C_a, C_a>, each factor in (0, 1] without cancellation (the
      // first row has nothing to be projected against: its factor is 1)
      if (a > 0)
        det_ratio_ *= d / defs.define("C_norm2_" + std::to_string(a), inner(in.C[a], in.C[a]));
    }
  }

  ProjectedGradient project(const std::string& name, const std::vector<ex>& b) override {
    ProjectedGradient out;
    std::vector<ex> t = b;
    std::vector<ex> coefficient(k_, 0);  // c_a = <W_a, b> / d_a
    for (int pass = 0; pass < kPasses; ++pass)
      for (std::size_t a = 0; a < k_; ++a)
        coefficient[a] += remove_component(
            t, a, "t" + std::to_string(pass) + "_" + name + "_" + std::to_string(a));
    for (std::size_t i = 0; i < n_; ++i)
      out.R.push_back(defs_.define("R_" + name + "_" + names_[i], -inv_m_[i] * t[i]));
    out.scaled = t;
    out.sum_m_R2 = defs_.define("sum_m_R2_" + name, inner(t, t));
    // y = a^-1 C M^-1 b = U^-T c (back substitution, unit diagonal)
    std::vector<ex> y(k_);
    for (std::size_t a = k_; a-- > 0;) {
      ex rhs = coefficient[a];
      for (std::size_t b = a + 1; b < k_; ++b) rhs -= U_[b][a] * y[b];
      y[a] = defs_.define("y_" + name + "_" + std::to_string(a), rhs);
    }
    out.multiplier_direction = y;
    return out;
  }

  std::vector<ex> correction(const std::vector<ex>& residual) override {
    // M^-1 C^T a^-1 res = M^-1 W^T D^-1 U^-1 res (forward substitution, unit diagonal)
    std::vector<ex> z(k_), out(n_);
    for (std::size_t a = 0; a < k_; ++a) {
      ex rhs = residual[a];
      for (std::size_t b = 0; b < a; ++b) rhs -= U_[a][b] * z[b];
      z[a] = defs_.define("z_" + std::to_string(a), rhs);
    }
    for (std::size_t i = 0; i < n_; ++i)
      out[i] = inv_m_[i] * sum_over(k_, [&](std::size_t a) { return W_[a][i] * z[a] * inv_d_[a]; });
    return out;
  }

 private:
  // <W_a, x>, with W_a M^-1 computed once
  ex with_row(std::size_t a, const std::vector<ex>& x) const {
    return sum_over(n_, [&](std::size_t i) { return Wm_[a][i] * x[i]; });
  }

  // w -= (<W_b, w> / d_b) W_b over named intermediates; returns the coefficient <W_b, w> / d_b
  ex remove_component(std::vector<ex>& w, std::size_t b, const std::string& name) {
    const ex h = with_row(b, w);
    if (h.is_zero()) return 0;  // disjoint supports: nothing to remove
    ex named = defs_.define("h_" + name, h * inv_d_[b]);
    for (std::size_t i = 0; i < n_; ++i)
      if (!W_[b][i].is_zero()) w[i] = defs_.define(name + "_" + names_[i], w[i] - named * W_[b][i]);
    return named;
  }

  const std::vector<std::string>& names_;
  Definitions& defs_;
  std::size_t k_, n_;
  std::vector<std::vector<ex>> U_;   // C = U W, unit lower triangular (U_aa = 1 not stored)
  std::vector<std::vector<ex>> W_;   // orthogonal (in M^-1) rows, unnormalised
  std::vector<std::vector<ex>> Wm_;  // W_a M^-1 (named units: shared by every inner product)
  std::vector<ex> inv_d_;            // 1 / <W_a, W_a>
};

}  // namespace

std::unique_ptr<BilateralProjection> make_qr_projection(const ProjectionInputs& in,
                                                        Definitions& defs) {
  return std::make_unique<QrProjection>(in, defs);
}

}  // namespace impactgen
