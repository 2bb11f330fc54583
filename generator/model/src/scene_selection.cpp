// @file scene_selection.cpp: contact/impact-set selection and parameter freezing on the model IR.
#include "impactgen/model/scene_selection.hpp"

#include <algorithm>
#include <set>

#include "impactgen/model/expression_parser.hpp"

namespace impactgen {
namespace {

// "a, b, c" of the names of `items`
template <typename Items>
std::string names_of(const Items& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item.name;
  return text.empty() ? "none" : text;
}

// the exact rational value of a --freeze VALUE, or nullopt
std::optional<GiNaC::numeric> exact_number(const std::string& text) {
  Diagnostics ignored("");
  const auto value = parse_expression(text, {1, 1}, {}, ignored);
  if (!value || !GiNaC::is_a<GiNaC::numeric>(*value)) return std::nullopt;
  const GiNaC::numeric number = GiNaC::ex_to<GiNaC::numeric>(*value);
  if (!number.is_rational()) return std::nullopt;
  return number;
}

}  // namespace

std::string SceneSelection::flags() const {
  std::string text;
  for (const std::string& c : contacts) text += " --contact " + c;
  for (const std::string& s : impacts) text += " --impact " + s;
  for (const FrozenParameter& p : frozen)
    text += " --freeze " + p.name + (p.value ? "=" + *p.value : "");
  return text;
}

bool parse_frozen_parameter(const std::string& argument, FrozenParameter& out) {
  const std::size_t equals = argument.find('=');
  out.name = argument.substr(0, equals);
  out.value.reset();
  if (equals != std::string::npos) out.value = argument.substr(equals + 1);
  return !out.name.empty() && (!out.value || !out.value->empty());
}

bool apply_frozen_values(ParsedModel& parsed, const SceneSelection& scene, Diagnostics& diags) {
  bool ok = true;
  std::set<std::string> seen;
  for (const FrozenParameter& frozen : scene.frozen) {
    if (!seen.insert(frozen.name).second) {
      diags.error({}, "--freeze " + frozen.name + ": the parameter is frozen twice");
      ok = false;
      continue;
    }
    auto entry = std::find_if(parsed.parameters.begin(), parsed.parameters.end(),
                              [&](const ParsedEntry& e) { return e.key.text == frozen.name; });
    if (entry == parsed.parameters.end()) {
      std::string known;
      for (const ParsedEntry& e : parsed.parameters)
        known += (known.empty() ? "" : ", ") + e.key.text;
      diags.error({}, "--freeze " + frozen.name + ": the model has no parameter '" + frozen.name +
                          "' (parameters: " + (known.empty() ? "none" : known) + ")");
      ok = false;
      continue;
    }
    if (!frozen.value) continue;
    if (!exact_number(*frozen.value)) {
      diags.error({}, "--freeze " + frozen.name + "=" + *frozen.value +
                          ": the value must be an exact number (e.g. 2, 0.1, 3/5)");
      ok = false;
      continue;
    }
    entry->value.text = *frozen.value;  // checked like a default from here on
    entry->value.byte_pos.clear();
    parsed.frozen_parameters.push_back(frozen.name);
  }
  return ok;
}

bool select_scene(Model& model, const SceneSelection& scene, Diagnostics& diags) {
  bool ok = true;
  // contacts: the named ones and those of the named sets, in model order
  std::vector<bool> keep_contact(model.contacts.size(),
                                 scene.contacts.empty() && scene.impacts.empty());
  std::vector<bool> keep_set(model.impacts.size(), scene.contacts.empty() && scene.impacts.empty());
  for (const std::string& name : scene.contacts) {
    auto it = std::find_if(model.contacts.begin(), model.contacts.end(),
                           [&](const ConstraintExpr& c) { return c.name == name; });
    if (it == model.contacts.end()) {
      diags.error({}, "--contact " + name + ": the model has no contact '" + name +
                          "' (contacts: " + names_of(model.contacts) + ")");
      ok = false;
      continue;
    }
    keep_contact[static_cast<std::size_t>(it - model.contacts.begin())] = true;
  }
  for (const std::string& name : scene.impacts) {
    auto it = std::find_if(model.impacts.begin(), model.impacts.end(),
                           [&](const ImpactSet& s) { return s.name == name; });
    if (it == model.impacts.end()) {
      diags.error({}, "--impact " + name + ": the model has no impact set '" + name +
                          "' (impact sets: " + names_of(model.impacts) + ")");
      ok = false;
      continue;
    }
    keep_set[static_cast<std::size_t>(it - model.impacts.begin())] = true;
    for (std::size_t c : it->contacts) keep_contact[c] = true;
  }
  if (!ok) return false;
  std::vector<std::size_t> new_index(model.contacts.size(), 0);
  std::vector<ConstraintExpr> contacts;
  for (std::size_t c = 0; c < model.contacts.size(); ++c) {
    if (!keep_contact[c]) continue;
    new_index[c] = contacts.size();
    contacts.push_back(model.contacts[c]);
  }
  std::vector<ImpactSet> impacts;
  for (std::size_t s = 0; s < model.impacts.size(); ++s) {
    if (!keep_set[s]) continue;
    ImpactSet set = model.impacts[s];
    for (std::size_t& c : set.contacts) c = new_index[c];
    impacts.push_back(set);
  }
  model.contacts = std::move(contacts);
  model.impacts = std::move(impacts);

  // frozen parameters: exact constants everywhere (their defaults are the frozen values here)
  GiNaC::exmap values;
  std::vector<Parameter> parameters;
  for (const Parameter& p : model.parameters) {
    const bool frozen = std::any_of(scene.frozen.begin(), scene.frozen.end(),
                                    [&](const FrozenParameter& f) { return f.name == p.name; });
    if (!frozen) {
      parameters.push_back(p);
      continue;
    }
    values[p.symbol] = p.default_value;
    model.frozen.push_back({p.name, p.default_value});
  }
  if (values.empty()) return true;
  model.parameters = std::move(parameters);
  for (Point& point : model.points) {
    point.mass = point.mass.subs(values);
    for (GiNaC::ex& x : point.position) x = x.subs(values);
  }
  for (Body& body : model.bodies) {
    body.mass = body.mass.subs(values);
    for (auto& row : body.inertia)
      for (GiNaC::ex& x : row) x = x.subs(values);
    for (GiNaC::ex& x : body.position) x = x.subs(values);
    for (AxisRotation& r : body.rotation) r.angle = r.angle.subs(values);
  }
  for (auto& row : model.mass_matrix)
    for (GiNaC::ex& x : row) x = x.subs(values);
  for (auto* table : {&model.constraints, &model.contacts})
    for (ConstraintExpr& c : *table) {
      c.expr = c.expr.subs(values);
      c.restitution = c.restitution.subs(values);
    }
  for (VelocityConstraint& h : model.velocity_constraints) h.expr = h.expr.subs(values);
  return true;
}

}  // namespace impactgen
