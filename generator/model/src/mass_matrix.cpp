// @file mass_matrix.cpp: M(q) from the points' and bodies' kinematics (see the header).
#include "impactgen/model/mass_matrix.hpp"

#include "impactgen/model/expression_checks.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using Matrix = std::vector<std::vector<ex>>;

// J[k][i] = d x_k / d q_i for a list of expressions x
Matrix jacobian(const std::vector<ex>& x, const Model& model) {
  Matrix J(x.size(), std::vector<ex>(model.coordinates.size()));
  for (std::size_t k = 0; k < x.size(); ++k)
    for (std::size_t i = 0; i < model.coordinates.size(); ++i)
      J[k][i] = real_derivative(x[k], model.coordinates[i].position);
  return J;
}

// a b for 3x3 (or conforming) matrices
Matrix product(const Matrix& a, const Matrix& b) {
  Matrix out(a.size(), std::vector<ex>(b.front().size(), 0));
  for (std::size_t r = 0; r < a.size(); ++r)
    for (std::size_t c = 0; c < b.front().size(); ++c)
      for (std::size_t k = 0; k < b.size(); ++k) out[r][c] += a[r][k] * b[k][c];
  return out;
}

// M += J^T W J for a symmetric weight W (rows of J = rows of W)
void add_weighted_gram(const Matrix& J, const Matrix& W, Matrix& M) {
  const std::size_t n = M.size(), m = J.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i; j < n; ++j) {
      ex sum = 0;
      for (std::size_t r = 0; r < m; ++r)
        for (std::size_t s = 0; s < m; ++s)
          if (!W[r][s].is_zero() && !J[r][i].is_zero() && !J[s][j].is_zero())
            sum += J[r][i] * W[r][s] * J[s][j];
      M[i][j] += sum;
    }
}

// Jw (3 x n): omega_body = Jw v for R = R_0 ... R_{r-1} (see the header)
Matrix body_angular_jacobian(const Body& body, const Model& model) {
  const std::size_t n = model.coordinates.size(), r = body.rotation.size();
  Matrix Jw(3, std::vector<ex>(n, 0));
  Matrix tail = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // R_{j+1} ... R_{r-1}
  for (std::size_t j = r; j-- > 0;) {
    const AxisRotation& rot = body.rotation[j];
    for (std::size_t i = 0; i < n; ++i) {
      const ex rate = real_derivative(rot.angle, model.coordinates[i].position);
      if (rate.is_zero()) continue;
      // (tail^T e_axis)_k = tail[axis][k]
      for (std::size_t k = 0; k < 3; ++k)
        Jw[k][i] += tail[static_cast<std::size_t>(rot.axis)][k] * rate;
    }
    tail = product(axis_rotation(rot.axis, rot.angle), tail);
  }
  return Jw;
}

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

// e expanded in the coordinates' functions with sin(a)^2 -> 1 - cos(a)^2 (also in higher even
// powers): exact, and it cancels the sin^2 + cos^2 sums the kinematics produce; parameter
// subexpressions stay as written (FreezeConstants)
ex simplified(const ex& e, const Model& model) {
  FreezeConstants freeze(model);
  const ex frozen = freeze(e);
  const GiNaC::wildcard a(0);
  const ex rule = GiNaC::pow(GiNaC::sin(a), 2) == 1 - GiNaC::pow(GiNaC::cos(a), 2);
  const ex reduced = frozen.expand().subs(rule, GiNaC::subs_options::algebraic).expand();
  return reduced.subs(freeze.thawed());
}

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

Matrix generalized_mass_matrix(const Model& model) {
  const std::size_t n = model.coordinates.size();
  Matrix M(n, std::vector<ex>(n, 0));
  const auto mass_weight = [](const ex& m, std::size_t size) {
    Matrix W(size, std::vector<ex>(size, 0));
    for (std::size_t k = 0; k < size; ++k) W[k][k] = m;
    return W;
  };
  for (const Point& p : model.points)
    add_weighted_gram(jacobian(p.position, model), mass_weight(p.mass, p.position.size()), M);
  for (const Body& b : model.bodies) {
    add_weighted_gram(jacobian(b.position, model), mass_weight(b.mass, b.position.size()), M);
    if (b.inertia.size() == 1) {  // planar: omega = d(angle)/dt
      add_weighted_gram(jacobian({b.rotation.at(0).angle}, model), b.inertia, M);
    } else {
      add_weighted_gram(body_angular_jacobian(b, model), b.inertia, M);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i; j < n; ++j) M[j][i] = M[i][j] = simplified(M[i][j], model);
  return M;
}

}  // namespace impactgen
