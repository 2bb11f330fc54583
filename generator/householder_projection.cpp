// @file householder_projection.cpp: the stable strategy that keeps the sparsity of C. Householder
// QR of C^T (n x k, one column per bilateral row) by reflectors orthogonal in <x, y> = x M^-1 y,
// which is Householder QR of J^T = M^-1/2 C^T without forming M^-1/2. Each reflector acts only
// on the rows where its column is (structurally) nonzero and that are not yet pivot rows, so
// the work follows the structure of C (a chain's band stays a band) instead of filling in as
// the explicit orthogonal rows of MGS do. One square root and one division per row of C.
//   H_c = I - beta_c v_c (M^-1 v_c)^T maps the column x to alpha_c e_p (p: the pivot row),
//   alpha_c = -copysign(sqrt(m_p s_c), x_p), s_c = <x, x>, v_c = x - alpha_c e_p;
//   C M^-1 C^T = Rt^T diag(1/m_p) Rt with Rt the pivot rows (upper triangular, Rt_cc = alpha_c),
//   y = a^-1 C M^-1 b from Rt y = (H b)_pivots, t = b - C^T y, R = -M^-1 t.
// Backward stable (Householder QR of J): errors track cond(J) u (theory.md section 4).
#include <stdexcept>

#include "bilateral_projection.hpp"
#include "symbolic_functions.hpp"
#include "symbolic_impact.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;

// one reflector: the rows it acts on (pivot first), v and M^-1 v on those rows, beta
struct Reflector {
  std::vector<std::size_t> rows;
  std::vector<ex> v, inv_m_v;
  ex beta;
};

class HouseholderProjection final : public OrthogonalProjection {
 public:
  HouseholderProjection(const ProjectionInputs& in, Definitions& defs)
      : OrthogonalProjection(in.inv_m),
        C_(in.C),
        masses_(in.masses),
        names_(in.coordinate_names),
        defs_(defs),
        k_(in.C.size()),
        n_(in.inv_m.size()),
        Rt_(k_, std::vector<ex>(k_, 0)),
        inv_alpha_(k_),
        pivot_(k_) {
    std::vector<std::vector<ex>> columns = in.C;  // C^T column by column, reduced in place
    std::vector<bool> is_pivot(n_, false);
    for (std::size_t c = 0; c < k_; ++c) {
      reflectors_.push_back(make_reflector(c, columns[c], is_pivot));
      const Reflector& h = reflectors_.back();
      pivot_[c] = h.rows.front();
      is_pivot[pivot_[c]] = true;
      for (std::size_t later = c + 1; later < k_; ++later) {
        apply(h, columns[later], "hh" + std::to_string(c) + "_" + std::to_string(later));
        Rt_[c][later] = columns[later][pivot_[c]];
      }
    }
  }

  ProjectedGradient project(const std::string& name, const std::vector<ex>& b) override {
    ProjectedGradient out;
    std::vector<ex> z = b;
    for (std::size_t c = 0; c < k_; ++c)
      apply(reflectors_[c], z, "hb_" + name + "_" + std::to_string(c));
    std::vector<ex> pivots(k_);
    for (std::size_t c = 0; c < k_; ++c) pivots[c] = z[pivot_[c]];
    out.multiplier_direction = back_substitute(pivots, "y_" + name);
    std::vector<ex> t(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      const ex reaction =
          sum_over(k_, [&](std::size_t a) { return C_[a][i] * out.multiplier_direction[a]; });
      t[i] = defs_.define_grouped("t_" + name + "_" + names_[i], b[i] - reaction);
      out.R.push_back(defs_.define("R_" + name + "_" + names_[i], -inv_m_[i] * t[i]));
    }
    out.scaled = t;
    out.sum_m_R2 = defs_.define_grouped("sum_m_R2_" + name, inner(t, t));
    return out;
  }

  std::vector<ex> correction(const std::vector<ex>& residual) override {
    // a = Rt^T diag(1/m_p) Rt: forward substitution with Rt^T, scale by m_p, back substitution
    std::vector<ex> u(k_), out(n_);
    for (std::size_t c = 0; c < k_; ++c) {
      ex rhs = residual[c];
      for (std::size_t b = 0; b < c; ++b) rhs -= Rt_[b][c] * u[b];
      u[c] = defs_.define_grouped("u_" + std::to_string(c), rhs * inv_alpha_[c]);
    }
    for (std::size_t c = 0; c < k_; ++c) u[c] = u[c] * masses_[pivot_[c]];
    const std::vector<ex> w = back_substitute(u, "w");
    for (std::size_t i = 0; i < n_; ++i)
      out[i] = inv_m_[i] * sum_over(k_, [&](std::size_t a) { return C_[a][i] * w[a]; });
    return out;
  }

 private:
  // the reflector of column c over its non-pivot rows; records Rt_cc, 1 / alpha and det(a)
  Reflector make_reflector(std::size_t c, const std::vector<ex>& x,
                           const std::vector<bool>& is_pivot) {
    const std::string id = std::to_string(c);
    Reflector h;
    for (std::size_t i = 0; i < n_; ++i)
      if (!is_pivot[i] && !x[i].is_zero()) h.rows.push_back(i);
    if (h.rows.empty())
      throw std::runtime_error("internal: bilateral row " + id +
                               " is structurally dependent on the rows before it");
    const std::size_t p = h.rows.front();
    const ex s = defs_.define_grouped("hh_s_" + id, sum_over(h.rows.size(), [&](std::size_t r) {
                                        return x[h.rows[r]] * x[h.rows[r]] * inv_m_[h.rows[r]];
                                      }));
    const ex x_p = defs_.define_grouped("hh_x_" + id, x[p]);
    // sigma = -alpha: the reflector maps x to -sigma e_p
    const ex sigma = defs_.define_grouped("hh_sigma_" + id, copysign(sqrt(masses_[p] * s), x_p));
    // <v, v> / 2 = s + sigma x_p / m_p = s + |sigma x_p| / m_p >= s: no cancellation
    const ex half_norm = defs_.define_grouped("hh_half_norm_" + id, s + sigma * x_p * inv_m_[p]);
    // one division gives both beta = 1 / half_norm and 1 / alpha = -1 / sigma
    const ex product = defs_.define_grouped("hh_sigma_half_norm_" + id, sigma * half_norm);
    const ex reciprocal = defs_.define_grouped("hh_reciprocal_" + id, 1 / product);
    h.beta = defs_.define_grouped("hh_beta_" + id, sigma * reciprocal);
    inv_alpha_[c] = defs_.define_grouped("hh_inv_alpha_" + id, -half_norm * reciprocal);
    Rt_[c][c] = -sigma;
    for (std::size_t i : h.rows) {
      const ex v = i == p ? defs_.define_grouped("hh_v_" + id, x_p + sigma) : x[i];
      h.v.push_back(v);
      h.inv_m_v.push_back(defs_.define_grouped("hh_Wv_" + id + "_" + names_[i], v * inv_m_[i]));
    }
    // A / prod a_aa = prod s_c / <C_c, C_c>: the first factor is 1 (nothing reflected yet)
    if (c > 0) det_ratio_ *= s / defs_.define_grouped("C_norm2_" + id, inner(C_[c], C_[c]));
    return h;
  }

  // y -= beta (v . M^-1 y) v on the reflector's rows, over named intermediates
  void apply(const Reflector& h, std::vector<ex>& y, const std::string& name) {
    const ex dot =
        sum_over(h.rows.size(), [&](std::size_t r) { return h.inv_m_v[r] * y[h.rows[r]]; });
    if (dot.is_zero()) return;  // disjoint supports: H y = y
    const ex g = defs_.define_grouped("g_" + name, h.beta * dot);
    for (std::size_t r = 0; r < h.rows.size(); ++r)
      y[h.rows[r]] =
          defs_.define_grouped(name + "_" + names_[h.rows[r]], y[h.rows[r]] - g * h.v[r]);
  }

  // solves Rt x = rhs (upper triangular) over named intermediates
  std::vector<ex> back_substitute(const std::vector<ex>& rhs, const std::string& name) {
    std::vector<ex> x(k_);
    for (std::size_t c = k_; c-- > 0;) {
      ex r = rhs[c];
      for (std::size_t b = c + 1; b < k_; ++b) r -= Rt_[c][b] * x[b];
      x[c] = defs_.define_grouped(name + "_" + std::to_string(c), r * inv_alpha_[c]);
    }
    return x;
  }

  const std::vector<std::vector<ex>>& C_;
  const std::vector<ex>& masses_;
  const std::vector<std::string>& names_;
  Definitions& defs_;
  std::size_t k_, n_;
  std::vector<Reflector> reflectors_;
  std::vector<std::vector<ex>> Rt_;  // pivot rows of the reduced C^T: upper triangular
  std::vector<ex> inv_alpha_;        // 1 / Rt_cc
  std::vector<std::size_t> pivot_;   // pivot row of each reflector
};

}  // namespace

std::unique_ptr<BilateralProjection> make_householder_projection(const ProjectionInputs& in,
                                                                 Definitions& defs) {
  return std::make_unique<HouseholderProjection>(in, defs);
}

}  // namespace impactgen
