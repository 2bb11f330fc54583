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
#include <algorithm>
#include <stdexcept>

#include "impactgen/symbolic/bilateral_projection.hpp"
#include "impactgen/symbolic/symbolic_functions.hpp"
#include "impactgen/symbolic/symbolic_impact.hpp"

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
    std::vector<bool> is_pivot(n_, false), done(k_, false), reflected(k_, false);
    // Columns whose supports are disjoint do not touch each other: each level takes as many
    // as it can (in row order), so their square roots and divisions run side by side instead
    // of one long dependency chain (an N-link chain needs about log2 N levels, not N).
    while (order_.size() < k_) {
      std::vector<bool> row_taken(n_, false);
      std::vector<std::size_t> level;
      for (std::size_t c = 0; c < k_; ++c) {
        if (done[c]) continue;
        const std::vector<std::size_t> rows = support(columns[c], is_pivot);
        if (std::any_of(rows.begin(), rows.end(), [&](std::size_t i) { return row_taken[i]; }))
          continue;
        for (std::size_t i : rows) row_taken[i] = true;
        level.push_back(c);
      }
      const std::size_t first = order_.size();
      for (std::size_t c : level) {
        const std::size_t j = order_.size();
        order_.push_back(c);
        done[c] = true;
        for (std::size_t before = 0; before < j; ++before)
          Rt_[before][j] = columns[c][pivot_[before]];
        reflectors_.push_back(make_reflector(j, columns[c], is_pivot, reflected[c]));
        pivot_[j] = reflectors_.back().rows.front();
      }
      for (std::size_t j = first; j < order_.size(); ++j) is_pivot[pivot_[j]] = true;
      for (std::size_t j = first; j < order_.size(); ++j)
        for (std::size_t c = 0; c < k_; ++c)
          if (!done[c])
            reflected[c] = apply(reflectors_[j], columns[c],
                                 "hh" + std::to_string(order_[j]) + "_" + std::to_string(c)) ||
                           reflected[c];
    }
  }

  ProjectedGradient project(const std::string& name, const std::vector<ex>& b) override {
    ProjectedGradient out;
    std::vector<ex> z = b;
    for (std::size_t j = 0; j < k_; ++j)
      apply(reflectors_[j], z, "hb_" + name + "_" + std::to_string(order_[j]));
    std::vector<ex> pivots(k_);
    for (std::size_t j = 0; j < k_; ++j) pivots[j] = z[pivot_[j]];
    out.multiplier_direction = in_row_order(back_substitute(pivots, "y_" + name));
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
      ex rhs = residual[order_[c]];
      for (std::size_t b = 0; b < c; ++b) rhs -= Rt_[b][c] * u[b];
      u[c] = defs_.define_grouped("u_" + std::to_string(c), rhs * inv_alpha_[c]);
    }
    for (std::size_t c = 0; c < k_; ++c) u[c] = u[c] * masses_[pivot_[c]];
    const std::vector<ex> w = in_row_order(back_substitute(u, "w"));
    for (std::size_t i = 0; i < n_; ++i)
      out[i] = inv_m_[i] * sum_over(k_, [&](std::size_t a) { return C_[a][i] * w[a]; });
    return out;
  }

 private:
  // the rows a column's reflector acts on: not yet pivots, structurally nonzero
  std::vector<std::size_t> support(const std::vector<ex>& x,
                                   const std::vector<bool>& is_pivot) const {
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < n_; ++i)
      if (!is_pivot[i] && !x[i].is_zero()) rows.push_back(i);
    return rows;
  }

  // a solution in elimination order, back in the order of the rows of C
  std::vector<ex> in_row_order(const std::vector<ex>& by_position) const {
    std::vector<ex> out(k_);
    for (std::size_t j = 0; j < k_; ++j) out[order_[j]] = by_position[j];
    return out;
  }

  // the reflector of the j-th eliminated column x over its non-pivot rows; records Rt_jj,
  // 1 / alpha and its factor of det(a) (1 while no reflector has touched the column)
  Reflector make_reflector(std::size_t j, const std::vector<ex>& x,
                           const std::vector<bool>& is_pivot, bool reflected) {
    const std::size_t c = order_[j];
    const std::string id = std::to_string(c);
    Reflector h;
    h.rows = support(x, is_pivot);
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
    inv_alpha_[j] = defs_.define_grouped("hh_inv_alpha_" + id, -half_norm * reciprocal);
    Rt_[j][j] = -sigma;
    for (std::size_t i : h.rows) {
      const ex v = i == p ? defs_.define_grouped("hh_v_" + id, x_p + sigma) : x[i];
      h.v.push_back(v);
      h.inv_m_v.push_back(defs_.define_grouped("hh_Wv_" + id + "_" + names_[i], v * inv_m_[i]));
    }
    // A / prod a_aa = prod s_c / <C_c, C_c>, in any order of elimination
    if (reflected) det_ratio_ *= s / defs_.define_grouped("C_norm2_" + id, inner(C_[c], C_[c]));
    return h;
  }

  // y -= beta (v . M^-1 y) v on the reflector's rows, over named intermediates; false when
  // the supports are disjoint (H y = y)
  bool apply(const Reflector& h, std::vector<ex>& y, const std::string& name) {
    const ex dot =
        sum_over(h.rows.size(), [&](std::size_t r) { return h.inv_m_v[r] * y[h.rows[r]]; });
    if (dot.is_zero()) return false;
    const ex g = defs_.define_grouped("g_" + name, h.beta * dot);
    for (std::size_t r = 0; r < h.rows.size(); ++r)
      y[h.rows[r]] =
          defs_.define_grouped(name + "_" + names_[h.rows[r]], y[h.rows[r]] - g * h.v[r]);
    return true;
  }

  // solves Rt x = rhs (upper triangular, in elimination order) over named intermediates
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
  std::vector<std::size_t> pivot_;   // pivot row of each reflector (elimination order)
  std::vector<std::size_t> order_;   // order_[j]: the row of C eliminated j-th
};

}  // namespace

std::unique_ptr<BilateralProjection> make_householder_projection(const ProjectionInputs& in,
                                                                 Definitions& defs) {
  return std::make_unique<HouseholderProjection>(in, defs);
}

}  // namespace impactgen
