// @file plain_routine_reference.hpp: every generated routine that is not an impact map, of any
// generated model (TestModel<M>, model_adapter.hpp), against the model's own expressions
// (the checked IR of its file) evaluated by GiNaC at >= 50 digits at random points, in double and
// in long double.
//
// The routines (in this order, plain_outputs): the masses (v1) or M(q) (v2), the kinetic energy,
// the constraint residuals and Jacobian, the bilateral rows and offsets, the state residuals, then
// per contact phi, its gradient, its offset dphi/dt, its restitution and its normal velocity
// gamma = b.v + dphi/dt. plain_expressions builds the same list from the IR, with GiNaC's
// derivatives (independent of the generator's DAG, CSE and printer).
//
// The bound of each output is derived, not tuned: the routine instantiated with
// RunningError<S> (running_error.hpp) returns the S result (checked bit for bit against the S
// instantiation) and a bound on its rounding error at those S inputs; the reference evaluates the
// expression at the exact rational values of the same inputs, exactly when it is rational there,
// else with CLN at kReferenceDigits digits (its own error below 1e-40 relative, added). An output
// whose bound is infinite (a division by an interval around 0, a function at the edge of its
// domain) or whose expression is undefined at the point is not compared, and counted.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "admissible_states.hpp"
#include "impactgen/model/model_ir.hpp"
#include "impactgen/reference/state_file.hpp"
#include "model_adapter.hpp"
#include "running_error.hpp"

namespace impactgen_test {

inline constexpr int kReferenceDigits = 60;

// the exact value of a long double (its 64-bit significand in two 32-bit halves)
inline GiNaC::numeric exact_long_double(long double x) {
  if (x == 0) return 0;
  int e = 0;
  const long double m = std::frexp(x, &e);  // |m| in [0.5, 1)
  const long double scaled = std::ldexp(m, 64);
  const long double hi = std::trunc(std::ldexp(scaled, -32));
  const long double lo = scaled - std::ldexp(hi, 32);
  const GiNaC::numeric value = GiNaC::numeric(static_cast<long>(hi)) * GiNaC::numeric(4294967296L) +
                               GiNaC::numeric(static_cast<long>(lo));
  return value * GiNaC::ex_to<GiNaC::numeric>(GiNaC::pow(GiNaC::numeric(2), e - 64));
}

// the exact value of a finite double or long double
inline GiNaC::numeric exact_of(double x) { return impactgen::exact_value_of(x); }
inline GiNaC::numeric exact_of(long double x) { return exact_long_double(x); }

// the exact state of a test state's double inputs (any state with q, v0, params and t: an
// AdmissibleState, a SetState)
template <typename Model, typename State>
impactgen::ExactState exact_state(const State& s) {
  impactgen::ExactState exact;
  for (std::size_t i = 0; i < Model::kN; ++i) {
    exact.positions.push_back(impactgen::exact_value_of(s.q[i]));
    exact.velocities.push_back(impactgen::exact_value_of(s.v0[i]));
  }
  for (const double p : parameter_values<Model, double>(s.params))
    exact.parameters.push_back(impactgen::exact_value_of(p));
  exact.time = impactgen::exact_value_of(s.t);
  return exact;
}

// The value of e at the substitution: exact when rational there, else evalf at
// kReferenceDigits; nullopt when it is undefined or not real there. (Not the reference's
// evaluate_at: its bounded evaluation calls some real powers non-real, issue 20 finding 2.)
inline std::optional<GiNaC::numeric> reference_value(const GiNaC::ex& e, const GiNaC::exmap& at) {
  const long saved = GiNaC::Digits;
  GiNaC::Digits = kReferenceDigits;
  std::optional<GiNaC::numeric> out;
  try {
    const GiNaC::ex exact = e.subs(at);
    const GiNaC::ex value = GiNaC::is_a<GiNaC::numeric>(exact) ? exact : exact.evalf();
    if (GiNaC::is_a<GiNaC::numeric>(value) && GiNaC::ex_to<GiNaC::numeric>(value).is_real())
      out = GiNaC::ex_to<GiNaC::numeric>(value);
  } catch (const std::exception&) {  // a pole: GiNaC throws on 1/0, log(0)
  }
  GiNaC::Digits = saved;
  return out;
}

// The plain routines' outputs as expressions of the IR, in the order of plain_outputs, with a
// label each ("phi_wall", "M[1][2]", ...).
struct PlainExpressions {
  std::vector<GiNaC::ex> exprs;
  std::vector<std::string> labels;
};

// the IR's expression of every plain routine output
inline PlainExpressions plain_expressions(const impactgen::Model& ir) {
  using GiNaC::ex;
  PlainExpressions out;
  const std::size_t n = ir.coordinates.size(), k = ir.constraints.size();
  auto add = [&](const ex& e, std::string label) {
    out.exprs.push_back(e);
    out.labels.push_back(std::move(label));
  };
  auto index = [](const std::string& name, std::size_t i) {
    return name + "[" + std::to_string(i) + "]";
  };
  GiNaC::exmap rest;  // every velocity 0
  for (const impactgen::Coordinate& c : ir.coordinates) rest[c.velocity] = 0;
  ex energy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      energy += ir.mass_matrix[i][j] * ir.coordinates[i].velocity * ir.coordinates[j].velocity / 2;
      if (ir.generalized) add(ir.mass_matrix[i][j], index("mass_matrix", i * n + j));
    }
    if (!ir.generalized) add(ir.mass_matrix[i][i], index("masses", i));
  }
  add(energy, "kinetic_energy");
  auto gradient = [&](const ex& e) {
    std::vector<ex> g;
    for (const impactgen::Coordinate& c : ir.coordinates) g.push_back(e.diff(c.position));
    return g;
  };
  auto velocity_level = [&](const ex& e) {  // grad e . v + de/dt
    ex sum = e.diff(ir.time);
    for (const impactgen::Coordinate& c : ir.coordinates) sum += e.diff(c.position) * c.velocity;
    return sum;
  };
  for (std::size_t a = 0; a < k; ++a) add(ir.constraints[a].expr, index("constraint_residuals", a));
  for (std::size_t a = 0; a < k; ++a) {
    const std::vector<ex> g = gradient(ir.constraints[a].expr);
    for (std::size_t i = 0; i < n; ++i) add(g[i], index("constraint_jacobian", a * n + i));
  }
  std::vector<std::vector<ex>> rows;  // C, every bilateral row
  std::vector<ex> offsets, row_residuals;
  for (const impactgen::ConstraintExpr& f : ir.constraints) {
    rows.push_back(gradient(f.expr));
    offsets.push_back(f.expr.diff(ir.time));
    row_residuals.push_back(velocity_level(f.expr));
  }
  for (const impactgen::VelocityConstraint& h : ir.velocity_constraints) {
    std::vector<ex> row;
    for (const impactgen::Coordinate& c : ir.coordinates) row.push_back(h.expr.diff(c.velocity));
    rows.push_back(row);
    offsets.push_back(h.expr.subs(rest));
    row_residuals.push_back(h.expr);
  }
  for (std::size_t a = 0; a < rows.size(); ++a)
    for (std::size_t i = 0; i < n; ++i) add(rows[a][i], index("bilateral_rows", a * n + i));
  for (std::size_t a = 0; a < offsets.size(); ++a) add(offsets[a], index("bilateral_offsets", a));
  std::size_t r = 0;
  for (const impactgen::ConstraintExpr& f : ir.constraints)
    add(f.expr, index("state_residuals", r++));
  for (const ex& e : row_residuals) add(e, index("state_residuals", r++));
  for (const impactgen::ConstraintExpr& phi : ir.contacts)
    add(phi.expr, index("state_residuals", r++));
  for (const impactgen::ConstraintExpr& phi : ir.contacts) {
    add(phi.expr, "phi_" + phi.name);
    const std::vector<ex> g = gradient(phi.expr);
    for (std::size_t i = 0; i < n; ++i) add(g[i], index("contact_jacobian_" + phi.name, i));
    add(phi.expr.diff(ir.time), "contact_offset_" + phi.name);
    add(phi.restitution, "restitution_" + phi.name);
    add(velocity_level(phi.expr), "normal_velocity_" + phi.name);
  }
  return out;
}

// every plain routine's output at (q, t, v, params) in scalar S, in the order of
// plain_expressions
template <typename Model, typename S>
std::vector<S> plain_outputs(const std::array<S, Model::kN>& q, S t,
                             const std::array<S, Model::kN>& v,
                             const typename Model::template Parameters<S>& params) {
  constexpr std::size_t n = Model::kN, k = Model::kK, r = Model::kR;
  constexpr std::size_t residuals = Model::kNumStateResiduals;
  std::vector<S> out;
  auto append = [&](const S* first, std::size_t count) {
    out.insert(out.end(), first, first + count);
  };
  if constexpr (Model::kGeneralized) {
    std::array<S, n * n> M{};
    Model::mass_matrix(q.data(), t, params, M.data());
    append(M.data(), n * n);
  } else {
    std::array<S, n> m{};
    Model::masses(params, m.data());
    append(m.data(), n);
  }
  out.push_back(Model::energy(q.data(), t, v.data(), params));
  std::array<S, k + 1> f{};
  std::array<S, k * n + 1> G{};
  std::array<S, r * n + 1> C{};
  std::array<S, r + 1> c{};
  std::array<S, residuals + 1> res{};
  Model::constraint_residuals(q.data(), t, params, f.data());
  Model::constraint_jacobian(q.data(), t, params, G.data());
  Model::bilateral_rows(q.data(), t, params, C.data());
  Model::bilateral_offsets(q.data(), t, params, c.data());
  Model::state_residuals(q.data(), t, v.data(), params, res.data());
  append(f.data(), k);
  append(G.data(), k * n);
  append(C.data(), r * n);
  append(c.data(), r);
  append(res.data(), residuals);
  std::array<S, n> b{};
  for (std::size_t j = 0; j < Model::kContacts; ++j) {
    out.push_back(Model::phi(j, q.data(), t, params));
    Model::contact_jacobian(j, q.data(), t, params, b.data());
    append(b.data(), n);
    out.push_back(Model::contact_offset(j, q.data(), t, params));
    out.push_back(Model::restitution(j, params));
    out.push_back(Model::normal_velocity(j, q.data(), t, v.data(), params));
  }
  return out;
}

// Counts of one model's comparison.
struct PlainTally {
  int compared = 0;   // outputs compared with the reference, over both precisions
  int unbounded = 0;  // outputs with an infinite bound or an undefined reference
  int failures = 0;
};

namespace plain_detail {

// compares the S instantiation's outputs at the point with the reference; messages the first
// few failures
template <typename Model, typename S>
void compare_in(const std::array<double, Model::kN>& q, double t,
                const std::array<double, Model::kN>& v,
                const typename Model::template Parameters<double>& params,
                const PlainExpressions& exprs,
                const std::vector<std::optional<GiNaC::numeric>>& reference,
                const std::string& where, const char* precision, PlainTally& tally) {
  using R = RunningError<S>;
  const std::vector<S> plain =
      plain_outputs<Model, S>(convert<S>(q), static_cast<S>(t), convert<S>(v),
                              convert_parameters<Model, S, double>(params));
  const std::vector<R> bounded = plain_outputs<Model, R>(
      convert<R>(q), R(t), convert<R>(v), convert_parameters<Model, R, double>(params));
  ASSERT_EQ(plain.size(), exprs.exprs.size()) << where;
  ASSERT_EQ(bounded.size(), exprs.exprs.size()) << where;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    const S x = plain[i];
    const R& xb = bounded[i];
    const bool same = x == xb.value() || (std::isnan(x) && std::isnan(xb.value()));
    EXPECT_TRUE(same) << where << ": " << exprs.labels[i] << " (" << precision
                      << "): RunningError does not reproduce the plain instantiation";
    if (!reference[i] || !std::isfinite(xb.error()) || !std::isfinite(x)) {
      ++tally.unbounded;
      continue;
    }
    ++tally.compared;
    const GiNaC::numeric& ref = *reference[i];
    const double diff = GiNaC::abs(exact_of(x) - ref).to_double();
    const double bound = static_cast<double>(xb.error()) + 1e-40 * GiNaC::abs(ref).to_double();
    if (!(diff <= bound)) {
      if (++tally.failures <= 8) {
        ADD_FAILURE() << where << ": " << exprs.labels[i] << " (" << precision
                      << ") = " << static_cast<double>(x) << ", reference " << ref.to_double()
                      << ", |difference| " << diff << " > running error bound " << bound
                      << " (expression " << exprs.exprs[i] << ")";
      }
    }
  }
}

}  // namespace plain_detail

// Compares every plain routine of Model with the IR's expressions at `trials` random points
// reproducible from `seed`: every coordinate and velocity uniform in [-3, 3] (t too for a model
// with moving constraints), the parameters at their defaults at even trials, else each scaled by
// 1 + U(-0.1, 0.1) (a zero one set to U(-0.1, 0.1)).
template <typename Model>
PlainTally compare_plain_routines(const impactgen::Model& ir, std::uint64_t seed, int trials) {
  constexpr std::size_t n = Model::kN;
  PlainTally tally;
  const PlainExpressions exprs = plain_expressions(ir);
  EXPECT_EQ(ir.coordinates.size(), n);
  EXPECT_EQ(ir.parameters.size(), Model::kP);
  if (ir.coordinates.size() != n || ir.parameters.size() != Model::kP) return tally;
  Random rng(seed);
  for (int trial = 0; trial < trials; ++trial) {
    std::array<double, n> q{}, v{};
    for (std::size_t i = 0; i < n; ++i) {
      q[i] = rng.uniform(-3, 3);
      v[i] = rng.uniform(-3, 3);
    }
    const double t = Model::kUsesTime ? rng.uniform(-3, 3) : 0.0;
    typename Model::template Parameters<double> params{};
    if (trial % 2 == 1) {
      for_each_parameter<Model::kP>(params, [&](double& x) {
        x = x != 0 ? x * (1 + rng.uniform(-0.1, 0.1)) : rng.uniform(-0.1, 0.1);
      });
    }
    const auto values = parameter_values<Model, double>(params);
    GiNaC::exmap at;
    for (std::size_t i = 0; i < n; ++i) {
      at[ir.coordinates[i].position] = exact_of(q[i]);
      at[ir.coordinates[i].velocity] = exact_of(v[i]);
    }
    for (std::size_t j = 0; j < Model::kP; ++j) at[ir.parameters[j].symbol] = exact_of(values[j]);
    at[ir.time] = exact_of(t);
    std::vector<std::optional<GiNaC::numeric>> reference;
    for (const GiNaC::ex& e : exprs.exprs) reference.push_back(reference_value(e, at));
    std::ostringstream where;
    where.precision(17);
    where << Model::name() << " trial " << trial << ": q = (";
    for (std::size_t i = 0; i < n; ++i) where << (i ? ", " : "") << q[i];
    where << "), v = (";
    for (std::size_t i = 0; i < n; ++i) where << (i ? ", " : "") << v[i];
    where << "), t = " << t << ", parameters = (";
    for (std::size_t j = 0; j < Model::kP; ++j) where << (j ? ", " : "") << values[j];
    where << ")";
    plain_detail::compare_in<Model, double>(q, t, v, params, exprs, reference, where.str(),
                                            "double", tally);
    plain_detail::compare_in<Model, long double>(q, t, v, params, exprs, reference, where.str(),
                                                 "long double", tally);
  }
  return tally;
}

}  // namespace impactgen_test
