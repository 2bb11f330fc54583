// @file symbolic_impact.cpp: gradients, Gram matrix, memoised cofactors and the impact formulas.
#include "symbolic_impact.hpp"

#include <map>
#include <stdexcept>

namespace impactgen {
namespace {

using GiNaC::ex;

// true for expressions cheaper to repeat than to name: numbers and plain symbols
bool is_trivial(const ex& e) {
  return GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e) ||
         GiNaC::is_a<GiNaC::constant>(e);
}

// refuses derivatives GiNaC could only write as D[...](f)
void require_differentiated(const ex& e, const std::string& what) {
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (GiNaC::is_a<GiNaC::fderivative>(*it))
      throw std::runtime_error("cannot differentiate " + what +
                               ": the derivative of a function in it has no closed form");
  }
}

// determinant and cofactors of a symmetric k x k matrix by Laplace expansion with memoised
// minors (minor of the rows from `first_row` on and the columns in `cols`)
class MinorExpansion {
 public:
  MinorExpansion(const std::vector<std::vector<ex>>& a, Definitions& defs)
      : a_(a), defs_(defs), k_(a.size()) {}

  // determinant of the submatrix without row `skip_row` and column `skip_col` (k-1 x k-1)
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
    const ex named = defs_.define(name, sum);
    memo_.emplace(key, named);
    return named;
  }

 private:
  const std::vector<std::vector<ex>>& a_;
  Definitions& defs_;
  std::size_t k_;
  std::map<std::pair<std::vector<std::size_t>, std::vector<std::size_t>>, ex> memo_;
};

// sum over i of terms(i), skipping structural zeros
template <typename Term>
ex sum_over(std::size_t n, Term term) {
  ex sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ex t = term(i);
    if (!t.is_zero()) sum += t;
  }
  return sum;
}

}  // namespace

ex Definitions::define(const std::string& name, const ex& value) {
  if (is_trivial(value)) return value;
  GiNaC::realsymbol symbol(name);
  items.emplace_back(symbol, value);
  by_symbol[symbol] = value;
  return symbol;
}

ex Definitions::expand_definitions(const ex& e) const {
  ex current = e;
  // definitions only refer to earlier ones: substituting in reverse order resolves all
  for (auto it = items.rbegin(); it != items.rend(); ++it)
    current = current.subs(GiNaC::exmap{{it->first, it->second}});
  return current;
}

SymbolicModel build_symbolic_model(const Model& model) {
  SymbolicModel out;
  Definitions& defs = out.definitions;
  const std::size_t n = model.coordinates.size();
  const std::size_t k = model.constraints.size();

  std::vector<ex> inv_m(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.masses.push_back(model.mass_of(i));
    out.kinetic_energy += GiNaC::numeric(1, 2) * model.mass_of(i) *
                          GiNaC::pow(model.coordinates[i].velocity, 2);
  }
  // one inverse per point: its coordinates share the mass
  std::vector<ex> inv_m_of_point(model.points.size());
  for (std::size_t p = 0; p < model.points.size(); ++p)
    inv_m_of_point[p] = defs.define("inv_m_" + model.points[p].name, 1 / model.points[p].mass);
  for (std::size_t i = 0; i < n; ++i) inv_m[i] = inv_m_of_point[model.coordinates[i].point];

  std::vector<std::vector<ex>> G(k, std::vector<ex>(n));
  for (std::size_t a = 0; a < k; ++a) {
    const ConstraintExpr& c = model.constraints[a];
    out.constraint_residuals.push_back(c.expr);
    for (std::size_t i = 0; i < n; ++i) {
      const ex d = c.expr.diff(model.coordinates[i].position);
      require_differentiated(d, "constraint '" + c.name + "'");
      G[a][i] = defs.define("G_" + c.name + "_" + model.coordinates[i].name, d);
    }
  }
  out.constraint_jacobian = G;

  // all bilateral rows at velocity level: C v + c = 0
  std::vector<std::vector<ex>>& C = out.bilateral_rows;
  std::vector<ex>& c_offset = out.bilateral_offsets;
  for (std::size_t a = 0; a < k; ++a) {
    C.push_back(G[a]);
    const ex dt = model.constraints[a].expr.diff(model.time);
    require_differentiated(dt, "constraint '" + model.constraints[a].name + "'");
    c_offset.push_back(defs.define("c_" + model.constraints[a].name, dt));
  }
  GiNaC::exmap at_rest;
  for (const Coordinate& c : model.coordinates) at_rest[c.velocity] = 0;
  for (const VelocityConstraint& h : model.velocity_constraints) {
    std::vector<ex> row(n);
    for (std::size_t i = 0; i < n; ++i)
      row[i] = defs.define("C_" + h.name + "_" + model.coordinates[i].name,
                           h.expr.diff(model.coordinates[i].velocity));
    C.push_back(row);
    c_offset.push_back(defs.define("c_" + h.name, h.expr.subs(at_rest)));
  }
  const std::size_t rows = C.size();

  // Gram matrix a_ab (1.6) over every bilateral row, shared by every contact
  std::vector<std::vector<ex>> gram(rows, std::vector<ex>(rows));
  for (std::size_t a = 0; a < rows; ++a) {
    for (std::size_t b = a; b < rows; ++b) {
      gram[a][b] = defs.define("a_" + std::to_string(a) + "_" + std::to_string(b),
                               sum_over(n, [&](std::size_t i) { return C[a][i] * C[b][i] * inv_m[i]; }));
      gram[b][a] = gram[a][b];
    }
  }
  MinorExpansion minors(gram, defs);
  std::vector<std::vector<ex>> adj(rows, std::vector<ex>(rows));  // adj_ab = A_ba
  for (std::size_t a = 0; a < rows; ++a)
    for (std::size_t b = a; b < rows; ++b)
      adj[a][b] = adj[b][a] =
          (rows == 1) ? ex(1)
                      : defs.define("cof_" + std::to_string(a) + "_" + std::to_string(b),
                                    minors.cofactor(b, a));
  ex A = 1;
  if (rows > 0)
    A = defs.define("A", sum_over(rows, [&](std::size_t j) { return gram[0][j] * adj[j][0]; }));
  const ex inv_A = rows > 0 ? defs.define("inv_A", 1 / A) : ex(1);
  ex diag_product = 1;
  for (std::size_t a = 0; a < rows; ++a) diag_product *= gram[a][a];
  const ex det_ratio = rows > 0 ? A / diag_product : ex(1);

  for (const ConstraintExpr& c : model.contacts) {
    SymbolicContact contact;
    contact.name = c.name;
    contact.phi = c.expr;
    contact.restitution = c.restitution;
    std::vector<ex> b(n);
    for (std::size_t i = 0; i < n; ++i) {
      const ex d = c.expr.diff(model.coordinates[i].position);
      require_differentiated(d, "contact '" + c.name + "'");
      b[i] = defs.define("b_" + c.name + "_" + model.coordinates[i].name, d);
    }
    contact.gradient = b;
    const ex b0 = c.expr.diff(model.time);
    require_differentiated(b0, "contact '" + c.name + "'");
    contact.time_derivative = defs.define("b0_" + c.name, b0);
    ContactImpact& imp = contact.impact;
    // a_b (1.6) and y = adj(a) a_b, so that a^-1 a_b = y / A
    std::vector<ex> a_vec(rows), y(rows);
    for (std::size_t a = 0; a < rows; ++a)
      a_vec[a] = defs.define("a_" + c.name + "_" + std::to_string(a),
                             sum_over(n, [&](std::size_t i) { return C[a][i] * b[i] * inv_m[i]; }));
    for (std::size_t a = 0; a < rows; ++a)
      y[a] = defs.define("y_" + c.name + "_" + std::to_string(a),
                         sum_over(rows, [&](std::size_t j) { return adj[a][j] * a_vec[j]; }));
    // R_i (1.5)
    imp.R.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const ex along_constraints = sum_over(rows, [&](std::size_t a) { return C[a][i] * y[a]; });
      imp.R[i] = defs.define("R_" + c.name + "_" + model.coordinates[i].name,
                             inv_m[i] * (along_constraints * inv_A - b[i]));
    }
    imp.sum_m_R2 = defs.define("sum_m_R2_" + c.name, sum_over(n, [&](std::size_t i) {
      return model.mass_of(i) * GiNaC::pow(imp.R[i], 2);
    }));
    imp.normal_velocity_before = defs.define(
        "gamma0_" + c.name,
        sum_over(n, [&](std::size_t i) { return b[i] * model.coordinates[i].velocity; }) +
            contact.time_derivative);
    // (1.4), with the release scaled by the restitution (e = 1: the paper's factor 2)
    imp.mu = defs.define("mu_" + c.name,
                         (1 + c.restitution) * imp.normal_velocity_before / imp.sum_m_R2);
    for (std::size_t i = 0; i < n; ++i)
      imp.velocities_after.push_back(model.coordinates[i].velocity + imp.mu * imp.R[i]);
    for (std::size_t a = 0; a < rows; ++a) imp.multipliers.push_back(-imp.mu * y[a] * inv_A);
    imp.normal_velocity_after =
        sum_over(n, [&](std::size_t i) { return b[i] * imp.velocities_after[i]; }) +
        contact.time_derivative;
    imp.det_ratio = det_ratio;
    imp.normal_ratio =
        imp.sum_m_R2 / sum_over(n, [&](std::size_t i) { return GiNaC::pow(b[i], 2) * inv_m[i]; });
    out.contacts.push_back(std::move(contact));
  }

  // u_free = v0 - M^-1 C^T a^-1 (C v0 + c), shared by every impact set
  std::vector<ex> u_free(n);
  if (!model.impacts.empty()) {
    std::vector<ex> residual(rows), z(rows);
    for (std::size_t a = 0; a < rows; ++a)
      residual[a] = defs.define("r_" + std::to_string(a), sum_over(n, [&](std::size_t i) {
        return C[a][i] * model.coordinates[i].velocity;
      }) + c_offset[a]);
    for (std::size_t a = 0; a < rows; ++a)
      z[a] = defs.define("z_" + std::to_string(a),
                         sum_over(rows, [&](std::size_t j) { return adj[a][j] * residual[j]; }) *
                             inv_A);
    for (std::size_t i = 0; i < n; ++i)
      u_free[i] = defs.define(
          "u_free_" + model.coordinates[i].name,
          model.coordinates[i].velocity -
              inv_m[i] * sum_over(rows, [&](std::size_t a) { return C[a][i] * z[a]; }));
  }
  for (const ImpactSet& set : model.impacts) {
    SymbolicImpactSet s;
    s.name = set.name;
    s.contacts = set.contacts;
    s.u_free = u_free;
    s.det_ratio = det_ratio;
    const std::size_t p = set.contacts.size();
    s.delassus.assign(p, std::vector<ex>(p));
    for (std::size_t j = 0; j < p; ++j) {
      const SymbolicContact& cj = out.contacts[set.contacts[j]];
      s.normal_velocities_before.push_back(cj.impact.normal_velocity_before);
      s.R.push_back(cj.impact.R);
      s.restitution.push_back(cj.restitution);
      s.q1.push_back(sum_over(n, [&](std::size_t i) { return cj.gradient[i] * u_free[i]; }) +
                     cj.time_derivative);
      for (std::size_t l = j; l < p; ++l) {
        const SymbolicContact& cl = out.contacts[set.contacts[l]];
        // D_jl = b_j . P b_l = -b_j . R_l
        s.delassus[j][l] = s.delassus[l][j] = defs.define(
            "D_" + cj.name + "_" + cl.name,
            -sum_over(n, [&](std::size_t i) { return cj.gradient[i] * cl.impact.R[i]; }));
      }
    }
    out.impact_sets.push_back(std::move(s));
  }
  return out;
}

}  // namespace impactgen
