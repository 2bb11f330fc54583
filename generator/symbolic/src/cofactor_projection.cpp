// @file cofactor_projection.cpp: the paper's closed form of the projection: the Gram matrix
// a_ab (1.6), its determinant A and cofactors A_ab by Laplace expansion with memoised minors.
#include <map>

#include "impactgen/symbolic/bilateral_projection.hpp"
#include "impactgen/symbolic/symbolic_impact.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;

// determinant and cofactors of a symmetric k x k matrix by Laplace expansion with memoised
// minors (minor of the rows from `first_row` on and the columns in `cols`)
class MinorExpansion {
 public:
  MinorExpansion(const std::vector<std::vector<ex>>& a, Definitions& defs)
      : a_(a), defs_(defs), k_(a.size()) {}

  // signed determinant of the submatrix without row `row` and column `col`
  ex cofactor(std::size_t row, std::size_t col) {
    std::vector<std::size_t> rows, cols;
    for (std::size_t i = 0; i < k_; ++i) {
      if (i != row) rows.push_back(i);
      if (i != col) cols.push_back(i);
    }
    const ex minor = det(rows, cols);
    return ((row + col) % 2 == 0) ? minor : ex(-minor);
  }

  // determinant of the submatrix with the given rows and columns
  ex det(const std::vector<std::size_t>& rows, const std::vector<std::size_t>& cols) {
    if (rows.empty()) return 1;
    if (rows.size() == 1) return a_[rows[0]][cols[0]];
    const auto key = std::make_pair(rows, cols);
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
    std::vector<std::size_t> sub_rows(rows.begin() + 1, rows.end());
    ex sum = 0;
    for (std::size_t j = 0; j < cols.size(); ++j) {
      const ex& entry = a_[rows[0]][cols[j]];
      if (entry.is_zero()) continue;
      std::vector<std::size_t> sub_cols;
      for (std::size_t c = 0; c < cols.size(); ++c)
        if (c != j) sub_cols.push_back(cols[c]);
      const ex term = entry * det(sub_rows, sub_cols);
      sum = (j % 2 == 0) ? sum + term : sum - term;
    }
    std::string name = "minor";
    for (auto r : rows) name += std::to_string(r);
    name += "_";
    for (auto c : cols) name += std::to_string(c);
    ex named = defs_.define(name, sum);
    memo_.emplace(key, named);
    return named;
  }

 private:
  const std::vector<std::vector<ex>>& a_;
  Definitions& defs_;
  std::size_t k_;
  std::map<std::pair<std::vector<std::size_t>, std::vector<std::size_t>>, ex> memo_;
};

class CofactorProjection final : public BilateralProjection {
 public:
  CofactorProjection(const ProjectionInputs& in, Definitions& defs)
      : C_(in.C),
        inv_m_(in.inv_m),
        masses_(in.masses),
        names_(in.coordinate_names),
        defs_(defs),
        k_(in.C.size()),
        n_(in.inv_m.size()),
        adj_(k_, std::vector<ex>(k_)) {
    std::vector<std::vector<ex>> gram(k_, std::vector<ex>(k_));
    for (std::size_t a = 0; a < k_; ++a) {
      for (std::size_t b = a; b < k_; ++b) {
        gram[a][b] = defs.define(
            "a_" + std::to_string(a) + "_" + std::to_string(b),
            sum_over(n_, [&](std::size_t i) { return C_[a][i] * C_[b][i] * inv_m_[i]; }));
        gram[b][a] = gram[a][b];
      }
    }
    MinorExpansion minors(gram, defs);
    for (std::size_t a = 0; a < k_; ++a)
      for (std::size_t b = a; b < k_; ++b)
        adj_[a][b] = adj_[b][a] =
            (k_ == 1) ? ex(1)
                      : defs.define("cof_" + std::to_string(a) + "_" + std::to_string(b),
                                    minors.cofactor(b, a));
    if (k_ > 0) {
      const ex A = defs.define(
          "det_a", sum_over(k_, [&](std::size_t j) { return gram[0][j] * adj_[j][0]; }));
      inv_A_ = defs.define("inv_det_a", 1 / A);
      ex diag_product = 1;
      for (std::size_t a = 0; a < k_; ++a) diag_product *= gram[a][a];
      det_ratio_ = A / diag_product;
    }
  }

  ProjectedGradient project(const std::string& name, const std::vector<ex>& b) override {
    ProjectedGradient out;
    // a_b (1.6) and y = adj(a) a_b, so that a^-1 a_b = y / A
    std::vector<ex> a_vec(k_), y(k_);
    for (std::size_t a = 0; a < k_; ++a)
      a_vec[a] =
          defs_.define("a_" + name + "_" + std::to_string(a),
                       sum_over(n_, [&](std::size_t i) { return C_[a][i] * b[i] * inv_m_[i]; }));
    for (std::size_t a = 0; a < k_; ++a)
      y[a] = defs_.define("y_" + name + "_" + std::to_string(a),
                          sum_over(k_, [&](std::size_t j) { return adj_[a][j] * a_vec[j]; }));
    // t = M (P b) = b - C^T a^-1 a_b, R = -M^-1 t, sum m R^2 = sum t^2 / m (one product less
    // per term than m R^2, and no m (1/m)^2 left for the compiler to multiply out)
    out.R.resize(n_);
    std::vector<ex> t(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      const ex along_constraints = sum_over(k_, [&](std::size_t a) { return C_[a][i] * y[a]; });
      t[i] = defs_.define("t_" + name + "_" + names_[i], b[i] - along_constraints * inv_A_);
      out.R[i] = defs_.define("R_" + name + "_" + names_[i], -inv_m_[i] * t[i]);
    }
    out.sum_m_R2 =
        defs_.define("sum_m_R2_" + name,
                     sum_over(n_, [&](std::size_t i) { return GiNaC::pow(t[i], 2) * inv_m_[i]; }));
    for (std::size_t a = 0; a < k_; ++a) out.multiplier_direction.push_back(y[a] * inv_A_);
    return out;
  }

  std::vector<ex> correction(const std::vector<ex>& residual) override {
    std::vector<ex> z(k_), out(n_);
    for (std::size_t a = 0; a < k_; ++a)
      z[a] = defs_.define("z_" + std::to_string(a), sum_over(k_, [&](std::size_t j) {
                                                      return adj_[a][j] * residual[j];
                                                    }) * inv_A_);
    for (std::size_t i = 0; i < n_; ++i)
      out[i] = inv_m_[i] * sum_over(k_, [&](std::size_t a) { return C_[a][i] * z[a]; });
    return out;
  }

  ex coupling(const std::vector<ex>&, const ProjectedGradient& j,
              const ProjectedGradient& l) override {
    // b_j . P b_l = sum m R_j R_l: no cancellation on the diagonal (-b_j . R_l would lose
    // u / nr relative near an unstrikeable contact; this keeps u / sqrt(nr), as sum m R^2)
    return sum_over(n_, [&](std::size_t i) { return masses_[i] * j.R[i] * l.R[i]; });
  }

  ex det_ratio() const override { return det_ratio_; }

 private:
  const std::vector<std::vector<ex>>& C_;
  const std::vector<ex>& inv_m_;
  const std::vector<ex>& masses_;
  const std::vector<std::string>& names_;
  Definitions& defs_;
  std::size_t k_, n_;
  std::vector<std::vector<ex>> adj_;  // adj_ab = A_ba
  ex inv_A_ = 1;
  ex det_ratio_ = 1;
};

}  // namespace

std::unique_ptr<BilateralProjection> make_cofactor_projection(const ProjectionInputs& in,
                                                              Definitions& defs) {
  return std::make_unique<CofactorProjection>(in, defs);
}

}  // namespace impactgen
