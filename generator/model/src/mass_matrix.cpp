// @file mass_matrix.cpp: M(q) from the points' and bodies' kinematics (see the header).
#include "impactgen/model/mass_matrix.hpp"

#include <string>
#include <utility>

#include "impactgen/model/expansion_bound.hpp"
#include "impactgen/model/expression_checks.hpp"
#include "impactgen/support/input_limits.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using Matrix = std::vector<std::vector<ex>>;

// Replaces every subexpression free of the coordinates (a parameter expression such as
// m*(l - a)^2) by one opaque symbol, the same for equal subexpressions, so that expanding in the
// coordinates' functions never multiplies it out: (l - a)^2 expanded to l^2 - 2 l a + a^2 would
// cancel where a is close to l.
class FreezeConstants : public GiNaC::map_function {
 public:
  explicit FreezeConstants(const Model& model) : model_(model) {}

  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e)) return e;
    if (!depends_on_coordinates(e)) {
      for (const auto& [symbol, value] : frozen_)
        if (value.is_equal(e)) return symbol;
      const GiNaC::symbol symbol("frozen_" + std::to_string(frozen_.size()));
      frozen_.emplace_back(symbol, e);
      return symbol;
    }
    return e.map(*this);
  }

  // the substitution back to the frozen subexpressions
  GiNaC::exmap thawed() const {
    GiNaC::exmap back;
    for (const auto& [symbol, value] : frozen_) back[symbol] = value;
    return back;
  }

 private:
  bool depends_on_coordinates(const ex& e) const {
    for (const Coordinate& c : model_.coordinates)
      if (e.has(c.position)) return true;
    return false;
  }

  const Model& model_;
  std::vector<std::pair<ex, ex>> frozen_;
};

// Builds M(q) in expanded form, every intermediate (a Jacobian entry, a product of rotations)
// expanded and reduced once, as soon as it is formed, so that no expansion meets a tree of
// unexpanded products; each expansion is bounded first (expansion_bound.hpp) against what is
// left of limits::kMaxMassMatrixNodes, and an input beyond it is refused at its point or body.
class MassMatrixBuilder {
 public:
  MassMatrixBuilder(const Model& model, Diagnostics& diags)
      : model_(model),
        diags_(diags),
        freeze_(model),
        n_(model.coordinates.size()),
        M_(n_, std::vector<ex>(n_, 0)) {}

  // M(q) thawed (the parameter subexpressions as written), or nullopt after an error
  std::optional<Matrix> build() {
    for (const Point& p : model_.points)
      if (!add_translation(p.position, p.mass, "point '" + p.name + "'", p.pos)) return {};
    for (const Body& b : model_.bodies)
      if (!add_body(b)) return {};
    const GiNaC::exmap back = freeze_.thawed();
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = i; j < n_; ++j) {
        // the first expansion was charged by add_weighted_gram
        const ex expanded = M_[i][j].expand();
        if (!charge(reduced_nodes_bound(expanded, budget_ + 1), entry_name(i, j),
                    model_.coordinates[i].pos))
          return std::nullopt;
        M_[j][i] = M_[i][j] = reduced_expansion(expanded).subs(back);
        if (!count_nodes(M_[i][j], model_.coordinates[i].pos)) return std::nullopt;
      }
    return M_;
  }

 private:
  // m J^T J for a position of a point or a centre of mass
  bool add_translation(const std::vector<ex>& position, const ex& mass, const std::string& part,
                       const SourcePos& pos) {
    const std::optional<Matrix> J = jacobian(position, part, pos);
    if (!J) return false;
    const ex m = freeze_(mass);
    Matrix W(position.size(), std::vector<ex>(position.size(), 0));
    for (std::size_t k = 0; k < position.size(); ++k) W[k][k] = m;
    return add_weighted_gram(*J, W, part, pos);
  }

  // the body's translation and rotation: m Jp^T Jp + Jw^T I Jw
  bool add_body(const Body& body) {
    const std::string part = "body '" + body.name + "'";
    if (!add_translation(body.position, body.mass, part, body.pos)) return false;
    Matrix I = body.inertia;
    for (auto& row : I)
      for (ex& e : row) e = freeze_(e);
    std::optional<Matrix> Jw;
    if (body.inertia.size() == 1)  // planar: omega = d(angle)/dt
      Jw = jacobian({body.rotation.at(0).angle}, part, body.pos);
    else
      Jw = angular_jacobian(body, part);
    return Jw && add_weighted_gram(*Jw, I, part, body.pos);
  }

  // J[k][i] = d x_k / d q_i, each entry frozen and reduced
  std::optional<Matrix> jacobian(const std::vector<ex>& x, const std::string& part,
                                 const SourcePos& pos) {
    Matrix J(x.size(), std::vector<ex>(n_));
    for (std::size_t k = 0; k < x.size(); ++k)
      for (std::size_t i = 0; i < n_; ++i) {
        auto entry = bounded_reduced(freeze_(real_derivative(x[k], coordinate(i))), part, pos);
        if (!entry) return std::nullopt;
        J[k][i] = *entry;
      }
    return J;
  }

  // Jw (3 x n): omega_body = Jw v for R = R_0 ... R_{r-1}: the sum over j of
  // (R_{j+1} ... R_{r-1})^T e_{axis_j} d(angle_j)/dt, the tail product R_{j+1} ... R_{r-1}
  // formed one rotation at a time, each product reduced before the next
  std::optional<Matrix> angular_jacobian(const Body& body, const std::string& part) {
    Matrix Jw(3, std::vector<ex>(n_, 0));
    Matrix tail = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // R_{j+1} ... R_{r-1}
    for (std::size_t j = body.rotation.size(); j-- > 0;) {
      const AxisRotation& rot = body.rotation[j];
      const auto axis = static_cast<std::size_t>(rot.axis);
      for (std::size_t i = 0; i < n_; ++i) {
        const ex derivative = freeze_(real_derivative(rot.angle, coordinate(i)));
        const auto rate = bounded_reduced(derivative, part, body.pos);
        if (!rate) return std::nullopt;
        if (rate->is_zero()) continue;
        // (tail^T e_axis)_k = tail[axis][k]
        for (std::size_t k = 0; k < 3; ++k) {
          auto sum = bounded_reduced(Jw[k][i] + tail[axis][k] * *rate, part, body.pos);
          if (!sum) return std::nullopt;
          Jw[k][i] = *sum;
        }
      }
      Matrix R = axis_rotation(rot.axis, rot.angle);  // cos(pi/2) is already 0 here
      for (auto& row : R)
        for (ex& e : row) e = freeze_(e);
      Matrix next(3, std::vector<ex>(3, 0));
      for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c) {
          ex sum = 0;
          for (std::size_t k = 0; k < 3; ++k) sum += R[r][k] * tail[k][c];
          auto entry = bounded_reduced(sum, part, body.pos);
          if (!entry) return std::nullopt;
          next[r][c] = *entry;
        }
      tail = std::move(next);
    }
    return Jw;
  }

  // M += J^T W J for a symmetric weight W (rows of J = rows of W), its terms charged to the
  // budget; the sums stay unexpanded until build() reduces each entry once
  bool add_weighted_gram(const Matrix& J, const Matrix& W, const std::string& part,
                         const SourcePos& pos) {
    const std::size_t m = J.size();
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = i; j < n_; ++j) {
        ex sum = 0;
        for (std::size_t r = 0; r < m; ++r)
          for (std::size_t s = 0; s < m; ++s)
            if (!W[r][s].is_zero() && !J[r][i].is_zero() && !J[s][j].is_zero())
              sum += J[r][i] * W[r][s] * J[s][j];
        if (sum.is_zero()) continue;
        if (!charge(expanded_nodes_bound(sum, budget_ + 1), part, pos)) return false;
        M_[i][j] += sum;
      }
    return true;
  }

  // e reduced, each of its two expansions bounded first and charged to the budget
  std::optional<ex> bounded_reduced(const ex& e, const std::string& part, const SourcePos& pos) {
    if (!charge(expanded_nodes_bound(e, budget_ + 1), part, pos)) return std::nullopt;
    const ex expanded = e.expand();
    if (!charge(reduced_nodes_bound(expanded, budget_ + 1), part, pos)) return std::nullopt;
    return reduced_expansion(expanded);
  }

  // counts the nodes of a finished entry of M against kMaxMassMatrixNodes
  bool count_nodes(const ex& entry, const SourcePos& pos) {
    for (auto it = entry.preorder_begin(); it != entry.preorder_end(); ++it) {
      if (nodes_left_ == 0) {
        diags_.error(pos, "the mass matrix has more than " +
                              std::to_string(limits::kMaxMassMatrixNodes) +
                              " nodes (kMaxMassMatrixNodes, see Limits in docs/model-format.md); "
                              "use fewer rotations about independent angles, simpler positions, "
                              "or fewer coordinates per point or body");
        return false;
      }
      --nodes_left_;
    }
    return true;
  }

  // takes `nodes` from the budget; false (and the error) when they are more than is left
  bool charge(std::size_t nodes, const std::string& part, const SourcePos& pos) {
    if (nodes > budget_) {
      refuse(part, pos);
      return false;
    }
    budget_ -= nodes;
    return true;
  }

  // "the entry (q_i, q_j)", for an error found once every part is added
  std::string entry_name(std::size_t i, std::size_t j) const {
    return "its entry (" + model_.coordinates[i].name + ", " + model_.coordinates[j].name + ")";
  }

  // the error of an input beyond kMaxMassMatrixExpansion, at its point or body (or coordinate)
  void refuse(const std::string& part, const SourcePos& pos) {
    diags_.error(pos, "expanding the mass matrix takes more than " +
                          std::to_string(limits::kMaxMassMatrixExpansion) + " nodes, " + part +
                          " reaching the limit (kMaxMassMatrixExpansion, see Limits in "
                          "docs/model-format.md); use fewer rotations about independent angles, "
                          "simpler positions, or fewer coordinates per point or body");
  }

  // q_i
  const GiNaC::realsymbol& coordinate(std::size_t i) const {
    return model_.coordinates[i].position;
  }

  // an expanded e with sin(a)^2 -> 1 - cos(a)^2 (also in higher even powers), expanded again:
  // exact, and it cancels the sin^2 + cos^2 sums the kinematics produce
  static ex reduced_expansion(const ex& expanded) {
    const GiNaC::wildcard a(0);
    const ex rule = GiNaC::pow(GiNaC::sin(a), 2) == 1 - GiNaC::pow(GiNaC::cos(a), 2);
    return expanded.subs(rule, GiNaC::subs_options::algebraic).expand();
  }

  const Model& model_;
  Diagnostics& diags_;
  FreezeConstants freeze_;
  std::size_t n_;
  Matrix M_;
  std::size_t budget_ = limits::kMaxMassMatrixExpansion;  // nodes expand() may still form
  std::size_t nodes_left_ = limits::kMaxMassMatrixNodes;  // nodes M may still have
};

}  // namespace

Matrix axis_rotation(int axis, const ex& angle) {
  const ex c = GiNaC::cos(angle), s = GiNaC::sin(angle);
  switch (axis) {
    case 0:
      return {{1, 0, 0}, {0, c, -s}, {0, s, c}};
    case 1:
      return {{c, 0, s}, {0, 1, 0}, {-s, 0, c}};
    default:
      return {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
  }
}

std::size_t ldlt_operations(const Matrix& M) {
  const std::size_t n = M.size();
  std::vector<std::vector<bool>> filled(n, std::vector<bool>(n, false));  // L_ij != 0, i > j
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j) filled[i][j] = !M[i][j].is_zero();
  std::size_t operations = 0;
  for (std::size_t j = 0; j < n; ++j) {
    std::size_t row_j = 0;  // D_j = M_jj - sum_k E_jk L_jk
    for (std::size_t k = 0; k < j; ++k) row_j += filled[j][k] ? 1 : 0;
    operations += row_j + 1;
    for (std::size_t i = j + 1; i < n; ++i) {  // E_ij = M_ij - sum_k E_ik L_jk
      std::size_t common = 0;
      for (std::size_t k = 0; k < j; ++k) common += filled[i][k] && filled[j][k] ? 1 : 0;
      if (common > 0) filled[i][j] = true;
      if (filled[i][j]) operations += common + 2;  // and L_ij = E_ij / D_j
    }
  }
  return operations;
}

std::optional<Matrix> generalized_mass_matrix(const Model& model, Diagnostics& diags) {
  return MassMatrixBuilder(model, diags).build();
}

}  // namespace impactgen
