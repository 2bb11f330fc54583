// @file eval_report.cpp: the JSON of `impactgen eval` (see the header).
#include "impactgen/cli/eval_report.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <optional>

#include "impactgen/generic_impact.hpp"
#include "impactgen/mass_matrix_impact.hpp"
#include "impactgen/multi_contact.hpp"
#include "impactgen/reference/reference_impact.hpp"

namespace impactgen {
namespace {

// double copies of exact vectors and matrices, for the generic path
Eigen::VectorXd to_vector(const std::vector<GiNaC::numeric>& x) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) out(static_cast<Eigen::Index>(i)) = x[i].to_double();
  return out;
}
Eigen::MatrixXd to_matrix(const std::vector<std::vector<GiNaC::numeric>>& rows, std::size_t n) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(n));
  for (std::size_t a = 0; a < rows.size(); ++a)
    for (std::size_t i = 0; i < n; ++i)
      out(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i)) = rows[a][i].to_double();
  return out;
}

// max |generic - reference| / max |v0|, when both computed an impact
double relative_error(const Eigen::VectorXd& generic, const std::vector<GiNaC::numeric>& reference,
                      const std::vector<GiNaC::numeric>& v0) {
  GiNaC::numeric worst = 0, scale = 0;
  for (std::size_t i = 0; i < v0.size(); ++i) {
    const GiNaC::numeric d =
        GiNaC::abs(exact_value_of(generic(static_cast<Eigen::Index>(i))) - reference[i]);
    worst = std::max(worst, d);
    scale = std::max(scale, GiNaC::abs(v0[i]));
  }
  return scale.is_zero() ? 0.0 : (worst / scale).to_double();
}

// the values of one evaluation as JSON text, keyed by coordinate or by struck contact
class EvalPrinter {
 public:
  explicit EvalPrinter(const EvalInputs& in)
      : model(in.model),
        state(in.state),
        contacts(in.contacts),
        contact_names(in.contact_names),
        impact_name(in.impact_name),
        digits(in.digits),
        n(in.model->coordinates.size()),
        v0(to_vector(in.state->velocities)) {}

  // a value as decimal text of `digits` digits
  std::string text(const GiNaC::numeric& x) const { return decimal_string(x, digits); }

  // values in coordinate order, keyed by coordinate name
  nlohmann::ordered_json by_coordinate(const std::vector<GiNaC::numeric>& values) const {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < model->coordinates.size(); ++i)
      out[model->coordinates[i].name] = text(values[i]);
    return out;
  }

  // format v2: M at the state, each row keyed by coordinate name (v1 prints no masses)
  void add_mass_matrix(const std::vector<std::vector<GiNaC::numeric>>& M,
                       nlohmann::ordered_json& out) const {
    if (!model->generalized) return;
    nlohmann::ordered_json rows = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < n; ++i) rows[model->coordinates[i].name] = by_coordinate(M[i]);
    out["mass_matrix"] = rows;
  }

  // values in struck-contact order, keyed by contact name
  nlohmann::ordered_json by_contact(const std::vector<GiNaC::numeric>& values) const {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (std::size_t j = 0; j < contacts.size(); ++j)
      out[model->contacts[contacts[j]].name] = text(values[j]);
    return out;
  }

  // the reference impact of the one contact and the generic path at the same data
  void single(nlohmann::ordered_json& out) const {
    const auto ref = reference_impact(*model, contacts[0], *state, digits);
    out["contact"] = contact_names[0];
    out["status"] = to_string(ref.status);
    if (!ref.reason.empty()) out["reason"] = ref.reason;
    out["exact"] = ref.exact;
    if (ref.status == ImpactStatus::ok || ref.status == ImpactStatus::not_approaching) {
      out["velocities_after"] = by_coordinate(ref.velocities_after);
      out["mu"] = text(ref.mu);
      nlohmann::ordered_json multipliers = nlohmann::ordered_json::object();
      for (std::size_t a = 0; a < model->constraints.size(); ++a)
        multipliers[model->constraints[a].name] = text(ref.multipliers[a]);
      for (std::size_t a = 0; a < model->velocity_constraints.size(); ++a)
        multipliers[model->velocity_constraints[a].name] =
            text(ref.multipliers[model->constraints.size() + a]);
      out["multipliers"] = multipliers;
      out["normal_velocity_after"] = text(ref.normal_velocity_after);
      out["kinetic_energy_after"] = text(ref.kinetic_energy_after);
    }
    out["normal_velocity_before"] = text(ref.normal_velocity_before);
    out["kinetic_energy_before"] = text(ref.kinetic_energy_before);
    add_mass_matrix(ref.mass_matrix, out);
    out["generic"] = generic_single(ref);
  }

  // the generic double path of one contact on the reference's data rounded to double (format
  // v2: the runtime's mass-matrix overloads, mass_matrix_impact.hpp)
  nlohmann::ordered_json generic_single(const ReferenceImpact& ref) const {
    const Eigen::MatrixXd C = to_matrix(ref.constraint_jacobian, n);
    const Eigen::VectorXd b = to_vector(ref.contact_gradient), m = to_vector(ref.masses);
    const Eigen::MatrixXd M = to_matrix(ref.mass_matrix, n);
    const double offset = ref.contact_offset.to_double();
    nlohmann::ordered_json g;
    Eigen::VectorXd velocities;
    ImpactStatus status;
    if (ref.restitution == 1) {
      const auto generic = model->generalized ? generic_impact<double>(C, b, M, v0, offset)
                                              : generic_impact<double>(C, b, m, v0, offset);
      status = generic.status;
      velocities = generic.velocities_after;
      g["mu"] = generic.mu;
      g["cond_j"] = generic.cond_j;
    } else {
      const Eigen::VectorXd c = to_vector(ref.bilateral_offsets);
      const Eigen::VectorXd b0 = Eigen::VectorXd::Constant(1, offset);
      const double e = ref.restitution.to_double();
      const auto generic = model->generalized
                               ? multi_contact_impact(C, c, b.transpose(), b0, M, v0, e)
                               : multi_contact_impact(C, c, b.transpose(), b0, m, v0, e);
      status = generic.status;
      velocities = generic.velocities_after;
    }
    g["status"] = to_string(status);
    if (status == ImpactStatus::ok || status == ImpactStatus::not_approaching) {
      nlohmann::ordered_json gv = nlohmann::ordered_json::object();
      for (std::size_t i = 0; i < n; ++i)
        gv[model->coordinates[i].name] = velocities(static_cast<Eigen::Index>(i));
      g["velocities_after"] = gv;
      if (ref.status == status)
        g["relative_error"] = relative_error(velocities, ref.velocities_after, state->velocities);
    }
    return g;
  }

  // the two-phase reference impact and the generic multi-contact solver
  void simultaneous(nlohmann::ordered_json& out) const {
    const auto ref = reference_multi_impact(*model, contacts, *state, digits);
    out["contacts"] = contact_names;
    if (!impact_name.empty()) out["impact"] = impact_name;
    out["status"] = to_string(ref.status);
    if (!ref.reason.empty()) out["reason"] = ref.reason;
    out["exact"] = ref.exact;
    out["normal_velocity_before"] = by_contact(ref.normal_velocity_before);
    out["kinetic_energy_before"] = text(ref.kinetic_energy_before);
    if (ref.status == ImpactStatus::ok || ref.status == ImpactStatus::not_approaching) {
      out["velocities_after"] = by_coordinate(ref.velocities_after);
      out["phase1"] = {{"velocities", by_coordinate(ref.velocities_inelastic)},
                       {"impulses", by_contact(ref.lambda_phase1)},
                       {"kinetic_energy", text(ref.kinetic_energy_inelastic)}};
      out["release"] = {{"velocities", by_coordinate(ref.velocities_released)}};
      out["phase2"] = {{"impulses", by_contact(ref.lambda_phase2)}};
      out["impulses_total"] = by_contact(ref.lambda_total);
      out["normal_velocity_after"] = by_contact(ref.normal_velocity_after);
      out["kinetic_energy_after"] = text(ref.kinetic_energy_after);
    }
    add_mass_matrix(ref.mass_matrix, out);
    out["generic"] = generic_simultaneous(ref);
  }

  // the generic multi-contact solver on the reference's data rounded to double (format v2: the
  // runtime's mass-matrix overload, mass_matrix_impact.hpp)
  nlohmann::ordered_json generic_simultaneous(const ReferenceMultiImpact& ref) const {
    const Eigen::MatrixXd C = to_matrix(ref.bilateral_rows, n);
    const Eigen::MatrixXd B = to_matrix(ref.contact_gradients, n);
    const Eigen::VectorXd c = to_vector(ref.bilateral_offsets), b0 = to_vector(ref.contact_offsets);
    const Eigen::VectorXd e = to_vector(ref.restitution);
    const Eigen::MatrixXd M = to_matrix(ref.mass_matrix, n);
    const auto generic = model->generalized
                             ? multi_contact_impact(C, c, B, b0, M, v0, e)
                             : multi_contact_impact(C, c, B, b0, to_vector(ref.masses), v0, e);
    nlohmann::ordered_json g;
    g["status"] = to_string(generic.status);
    if (!generic.message.empty()) g["message"] = generic.message;
    if (generic.status == ImpactStatus::ok || generic.status == ImpactStatus::not_approaching) {
      nlohmann::ordered_json gv = nlohmann::ordered_json::object();
      for (std::size_t i = 0; i < n; ++i)
        gv[model->coordinates[i].name] = generic.velocities_after(static_cast<Eigen::Index>(i));
      g["velocities_after"] = gv;
      nlohmann::ordered_json impulses = nlohmann::ordered_json::object();
      for (std::size_t j = 0; j < contacts.size(); ++j)
        impulses[contact_names[j]] = generic.lambda_total(static_cast<Eigen::Index>(j));
      g["impulses_total"] = impulses;
      if (ref.status == generic.status)
        g["relative_error"] =
            relative_error(generic.velocities_after, ref.velocities_after, state->velocities);
    }
    return g;
  }

 private:
  const Model* model;
  const ExactState* state;
  const std::vector<std::size_t>& contacts;
  const std::vector<std::string>& contact_names;
  const std::string& impact_name;
  const int digits;
  const std::size_t n;
  const Eigen::VectorXd v0;
};

}  // namespace

void add_single_contact_impact(const EvalInputs& in, nlohmann::ordered_json& out) {
  EvalPrinter(in).single(out);
}

void add_simultaneous_impact(const EvalInputs& in, nlohmann::ordered_json& out) {
  EvalPrinter(in).simultaneous(out);
}

}  // namespace impactgen
