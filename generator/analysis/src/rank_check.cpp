// @file rank_check.cpp: generic rank of the bilateral rows (constraint gradients and velocity
// constraints) by high-precision sampling.
#include "impactgen/analysis/rank_check.hpp"

#include <optional>
#include <random>

#include "impactgen/support/bounded_evalf.hpp"
#include "impactgen/support/digits_guard.hpp"
#include "impactgen/support/exact_linear_solve.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

constexpr int kSamples = 4;       // usable samples wanted of each kind
constexpr int kMaxAttempts = 24;  // random configurations tried at most
constexpr int kDigits = 40;       // working precision
constexpr int kMaxNewtonSteps = 200;
constexpr int kMaxHalvings = 30;  // line search of one Gauss-Newton step
constexpr int kMaxSlowSteps = 3;  // steps in a row that hardly reduce |f|: a local minimum
constexpr int kMinManifoldSamples = 2;

using Vector = std::vector<numeric>;
using Matrix = std::vector<Vector>;

// 10^e at the working precision
numeric ten_to(int e) { return GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), e).evalf()); }

// The model's rows (constraint values, constraint and contact gradients, the coefficients of
// dot(x) of the velocity constraints) with the default parameters substituted, evaluated
// numerically at given configurations and at a given time t (for models that move).
class Rows {
 public:
  explicit Rows(const Model& model) : model_(model) {
    GiNaC::exmap defaults;
    for (const Parameter& p : model.parameters) defaults[p.symbol] = p.default_value;
    for (const ConstraintExpr& c : model.constraints) {
      values_.push_back(c.expr.subs(defaults));
      constraint_gradients_.push_back(gradient(values_.back()));
    }
    for (const ConstraintExpr& c : model.contacts)
      contact_gradients_.push_back(gradient(c.expr.subs(defaults)));
    for (const VelocityConstraint& h : model.velocity_constraints) {
      const ex expr = h.expr.subs(defaults);
      std::vector<ex> row;
      for (const Coordinate& c : model.coordinates) row.push_back(expr.diff(c.velocity));
      velocity_rows_.push_back(std::move(row));
    }
  }

  std::size_t n() const { return model_.coordinates.size(); }
  // the time at which everything is evaluated
  void set_time(const numeric& t) { time_ = t; }

  // f(x), or false when some value is not a finite real number there
  bool values(const Vector& x, Vector& out) const { return evaluate(values_, x, out); }
  // the constraint Jacobian G(x), row by row
  bool constraint_jacobian(const Vector& x, Matrix& out) const {
    return evaluate(constraint_gradients_, x, out);
  }
  // the contact gradients b(x), row by row
  bool contact_jacobian(const Vector& x, Matrix& out) const {
    return evaluate(contact_gradients_, x, out);
  }
  // the velocity constraints' coefficients of dot(x) at x, row by row (nonholonomic rows of C)
  bool velocity_rows(const Vector& x, Matrix& out) const {
    return evaluate(velocity_rows_, x, out);
  }

 private:
  std::vector<ex> gradient(const ex& e) const {
    std::vector<ex> row;
    for (const Coordinate& c : model_.coordinates) row.push_back(e.diff(c.position));
    return row;
  }

  GiNaC::exmap at(const Vector& x) const {
    GiNaC::exmap point;
    for (std::size_t i = 0; i < n(); ++i) point[model_.coordinates[i].position] = x[i];
    point[model_.time] = time_;
    return point;
  }

  // the value of e at a point, false when it is not a finite real number there (or not within
  // the bounds of bounded_evalf)
  static bool value_of(const ex& e, const GiNaC::exmap& point, numeric& out) {
    const std::optional<numeric> value = bounded_value_at(e, point);
    if (!value || !value->is_real()) return false;
    out = *value;
    return true;
  }

  bool evaluate(const std::vector<ex>& exprs, const Vector& x, Vector& out) const {
    const GiNaC::exmap point = at(x);
    out.assign(exprs.size(), 0);
    for (std::size_t i = 0; i < exprs.size(); ++i)
      if (!value_of(exprs[i], point, out[i])) return false;
    return true;
  }

  bool evaluate(const std::vector<std::vector<ex>>& rows, const Vector& x, Matrix& out) const {
    const GiNaC::exmap point = at(x);
    out.assign(rows.size(), Vector(n(), 0));
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (std::size_t i = 0; i < n(); ++i)
        if (!value_of(rows[r][i], point, out[r][i])) return false;
    return true;
  }

  const Model& model_;
  std::vector<ex> values_;
  std::vector<std::vector<ex>> constraint_gradients_;
  std::vector<std::vector<ex>> contact_gradients_;
  std::vector<std::vector<ex>> velocity_rows_;
  numeric time_ = 0;
};

numeric dot(const Vector& a, const Vector& b) {
  numeric s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

numeric norm(const Vector& a) { return GiNaC::ex_to<numeric>(GiNaC::sqrt(dot(a, a)).evalf()); }

// Moves x onto {f = 0} by Levenberg-Marquardt steps with a line search (the steps are nearly
// minimum-norm, so rank-deficient Jacobians are handled); false when it does not get there.
bool project_onto_manifold(const Rows& rows, Vector& x) {
  Vector f;
  if (!rows.values(x, f)) return false;
  if (f.empty()) return true;
  const numeric target = ten_to(-(kDigits - 10)) * std::max(numeric(1), norm(f));
  const numeric floor = ten_to(-(kDigits - 2));
  const numeric slow(999, 1000);
  int slow_steps = 0;
  for (int step = 0; step < kMaxNewtonSteps; ++step) {
    const numeric size = norm(f);
    if (size <= target) return true;
    Matrix g;
    if (!rows.constraint_jacobian(x, g)) return false;
    const std::size_t k = f.size();
    Matrix m(k, Vector(k, 0));
    numeric largest = 0;
    for (std::size_t a = 0; a < k; ++a)
      for (std::size_t b = 0; b < k; ++b) {
        m[a][b] = dot(g[a], g[b]);
        if (a == b) largest = std::max(largest, m[a][a]);
      }
    if (largest.is_zero()) return false;
    // Levenberg-Marquardt weight |f|^2 (Yamashita-Fukushima): no bias left once f is small, and
    // rank-deficient Jacobians (the cases this check is after) still converge fast
    const numeric damping = std::min(numeric(1), size);
    const numeric weight = std::max(floor, damping * damping) * largest;
    for (std::size_t a = 0; a < k; ++a) m[a][a] += weight;
    Vector rhs(k);
    for (std::size_t a = 0; a < k; ++a) rhs[a] = -f[a];
    // m is symmetric positive definite: only an exact zero pivot (a numerically singular m) fails
    const std::optional<Vector> solved = solve_linear_system(m, rhs);
    if (!solved) return false;
    const Vector& y = *solved;
    Vector dx(rows.n(), 0);
    for (std::size_t a = 0; a < k; ++a)
      for (std::size_t i = 0; i < rows.n(); ++i) dx[i] += y[a] * g[a][i];
    numeric t = 1;
    bool accepted = false;
    for (int halving = 0; halving < kMaxHalvings && !accepted; ++halving, t = t / 2) {
      Vector trial = x, f_trial;
      for (std::size_t i = 0; i < trial.size(); ++i) trial[i] += t * dx[i];
      const bool decreased = rows.values(trial, f_trial) && norm(f_trial) < size;
      if (decreased) {
        slow_steps = norm(f_trial) > slow * size ? slow_steps + 1 : 0;
        x = std::move(trial);
        f = std::move(f_trial);
        accepted = true;
      }
    }
    if (!accepted || slow_steps >= kMaxSlowSteps) return false;
  }
  return false;
}

// Which rows depend on the rows before them at one sample. A row is dependent when what remains
// of it after removing its components along the earlier independent rows is at most
// `tolerance` times its size; its size is the larger of its norm here and `scale` (its norm at
// the unprojected configuration), so that a gradient vanishing here counts as dependent.
// The bilateral rows are the constraint gradients followed by the velocity constraints' rows
// (the rows C of C v + c = 0); a contact is unstrikeable when its gradient lies in their span.
struct SampleVerdict {
  std::vector<bool> dependent;     // per bilateral row
  std::vector<bool> vanishing;     // per bilateral row: the row itself is ~0
  std::vector<bool> unstrikeable;  // per contact
};

SampleVerdict classify(const Matrix& g, const Matrix& b, const Vector& g_scale,
                       const Vector& b_scale, const numeric& tolerance) {
  SampleVerdict verdict;
  Matrix basis;  // orthonormal
  auto residual = [&](Vector row) {
    for (int pass = 0; pass < 2; ++pass)  // twice is enough (Kahan-Parlett)
      for (const Vector& e : basis) {
        const numeric d = dot(e, row);
        for (std::size_t i = 0; i < row.size(); ++i) row[i] -= d * e[i];
      }
    return row;
  };
  for (std::size_t a = 0; a < g.size(); ++a) {
    const numeric size = std::max(norm(g[a]), g_scale[a]);
    const Vector r = residual(g[a]);
    const numeric rest = norm(r);
    const bool dependent = size.is_zero() || rest <= tolerance * size;
    verdict.dependent.push_back(dependent);
    verdict.vanishing.push_back(size.is_zero() || norm(g[a]) <= tolerance * size);
    if (dependent) continue;
    Vector e = r;
    for (numeric& x : e) x = x / rest;
    basis.push_back(std::move(e));
  }
  for (std::size_t c = 0; c < b.size(); ++c) {
    const numeric size = std::max(norm(b[c]), b_scale[c]);
    verdict.unstrikeable.push_back(size.is_zero() || norm(residual(b[c])) <= tolerance * size);
  }
  return verdict;
}

// counts, over the usable samples of one kind, how often each row (bilateral rows: constraint
// gradients, then velocity constraints) was dependent
struct Tally {
  int samples = 0;
  std::vector<int> dependent, vanishing, unstrikeable;

  Tally(std::size_t k, std::size_t contacts)
      : dependent(k, 0), vanishing(k, 0), unstrikeable(contacts, 0) {}

  void add(const SampleVerdict& v) {
    ++samples;
    for (std::size_t a = 0; a < dependent.size(); ++a) {
      dependent[a] += v.dependent[a];
      vanishing[a] += v.vanishing[a];
    }
    for (std::size_t c = 0; c < unstrikeable.size(); ++c) unstrikeable[c] += v.unstrikeable[c];
  }
};

}  // namespace

RankReport generic_rank(const Model& model) {
  const DigitsGuard digits(kDigits);
  Rows rows(model);
  const std::size_t k = model.constraints.size(), contacts = model.contacts.size();
  const std::size_t rows_c = k + model.velocity_constraints.size();  // bilateral rows
  std::mt19937 rng(20261214);  // fixed seed: the check is deterministic
  std::uniform_int_distribution<int> numerator(-160, 160);
  auto draw = [&] {
    int n = numerator(rng);
    return numeric(n == 0 ? 7 : n, 64);
  };
  // the bilateral rows C at x: constraint gradients, then the velocity constraints' rows
  auto bilateral = [&](const Vector& x, Matrix& c) {
    Matrix h;
    if (!rows.constraint_jacobian(x, c) || !rows.velocity_rows(x, h)) return false;
    c.insert(c.end(), h.begin(), h.end());
    return true;
  };
  // as drawn, the arithmetic is exact up to rounding; on the manifold, up to the projection
  const numeric tight = ten_to(-(kDigits - 15)), loose = ten_to(-10);
  Tally everywhere(rows_c, contacts), on_manifold(rows_c, contacts);
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    if (everywhere.samples >= kSamples && (k == 0 || on_manifold.samples >= kSamples)) break;
    Vector x0(rows.n());
    for (numeric& x : x0) x = draw();
    if (model.uses_time) rows.set_time(draw());  // a moving model: at a random instant too
    Matrix g0, b0;
    if (!bilateral(x0, g0) || !rows.contact_jacobian(x0, b0)) continue;
    Vector g_scale, b_scale;
    for (const Vector& r : g0) g_scale.push_back(norm(r));
    for (const Vector& r : b0) b_scale.push_back(norm(r));
    if (everywhere.samples < kSamples)
      everywhere.add(classify(g0, b0, Vector(rows_c, 0), Vector(contacts, 0), tight));
    if (k == 0) continue;
    Vector x = x0;
    Matrix g, b;
    if (project_onto_manifold(rows, x) && bilateral(x, g) && rows.contact_jacobian(x, b))
      on_manifold.add(classify(g, b, g_scale, b_scale, loose));
  }

  // a row is dependent when it is so at every usable sample of a kind
  auto always = [](const Tally& t, const std::vector<int>& counts, std::size_t i, int minimum) {
    return t.samples >= minimum && counts[i] == t.samples;
  };
  // the first bilateral row dependent on the rows before it, and whether it vanishes itself
  std::optional<std::size_t> dependent;
  bool vanishing = false;
  for (std::size_t a = 0; a < rows_c && !dependent; ++a) {
    if (always(everywhere, everywhere.dependent, a, 1)) {
      dependent = a;
      vanishing = always(everywhere, everywhere.vanishing, a, 1);
    } else if (always(on_manifold, on_manifold.dependent, a, kMinManifoldSamples)) {
      dependent = a;
      vanishing = always(on_manifold, on_manifold.vanishing, a, kMinManifoldSamples);
    }
  }
  RankReport report;
  if (dependent && *dependent < k) {
    report.first_dependent_constraint = dependent;
    report.vanishing_gradient = vanishing;
    return report;
  }
  if (dependent) {
    report.first_dependent_velocity_constraint = *dependent - k;
    report.vanishing_velocity_row = vanishing;
    return report;
  }
  // Off the manifold the constraint gradients may span more than on it (f_b = (x + 2) f_a), so
  // the manifold samples decide whenever there are enough of them.
  const bool manifold_decides = on_manifold.samples >= kMinManifoldSamples;
  for (std::size_t c = 0; c < contacts; ++c)
    if (manifold_decides ? always(on_manifold, on_manifold.unstrikeable, c, kMinManifoldSamples)
                         : always(everywhere, everywhere.unstrikeable, c, 1))
      report.unstrikeable_contacts.push_back(c);
  return report;
}

bool check_generic_rank(const Model& model, Diagnostics& diags) {
  const RankReport report = generic_rank(model);
  if (report.first_dependent_constraint) {
    const std::size_t a = *report.first_dependent_constraint;
    const ConstraintExpr& c = model.constraints[a];
    if (a == 0 || report.vanishing_gradient) {
      diags.error(c.pos, "constraint '" + c.name +
                             "' is degenerate: its gradient vanishes wherever the constraints "
                             "hold (the Gram matrix a is identically singular)");
    } else {
      std::string before;
      for (std::size_t b = 0; b < a; ++b)
        before += (b == 0 ? "'" : b + 1 == a ? "' and '" : "', '") + model.constraints[b].name;
      diags.error(c.pos, "constraint '" + c.name +
                             "' is redundant: its gradient is a combination of the gradients "
                             "of " +
                             before +
                             "' wherever the constraints hold (the Gram matrix a is "
                             "identically singular)");
    }
  }
  if (report.first_dependent_velocity_constraint) {
    const std::size_t h = *report.first_dependent_velocity_constraint;
    const VelocityConstraint& v = model.velocity_constraints[h];
    if (report.vanishing_velocity_row) {
      diags.error(v.pos, "velocity constraint '" + v.name +
                             "' is degenerate: its coefficients of dot(...) vanish wherever "
                             "the constraints hold (the bilateral rows are identically "
                             "dependent)");
    } else {
      std::vector<std::string> names;
      for (const ConstraintExpr& c : model.constraints) names.push_back(c.name);
      for (std::size_t b = 0; b < h; ++b) names.push_back(model.velocity_constraints[b].name);
      std::string before;
      for (std::size_t b = 0; b < names.size(); ++b)
        before += (b == 0 ? "'" : b + 1 == names.size() ? "' and '" : "', '") + names[b];
      diags.error(v.pos, "velocity constraint '" + v.name +
                             "' is redundant: its coefficients of dot(...) are a combination "
                             "of the rows of " +
                             before +
                             "' wherever the constraints hold (the bilateral rows are "
                             "identically dependent: C M^-1 C^T is singular)");
    }
  }
  const std::string span = model.velocity_constraints.empty()
                               ? "constraint gradients"
                               : "constraint gradients and velocity constraints";
  for (std::size_t contact : report.unstrikeable_contacts) {
    const ConstraintExpr& c = model.contacts[contact];
    diags.error(c.pos, "contact '" + c.name +
                           "' can never be struck: its gradient lies in the span of the " + span +
                           " wherever the constraints hold");
  }
  return !diags.has_errors();
}

}  // namespace impactgen
