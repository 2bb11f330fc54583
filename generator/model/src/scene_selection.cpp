// @file scene_selection.cpp: contact/impact-set selection and parameter freezing on the model IR.
#include "impactgen/model/scene_selection.hpp"

#include <algorithm>
#include <set>

#include "impactgen/model/decimal_literal.hpp"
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

// true when a nonzero rational is outside the normal range of double, [2^-1022, DBL_MAX]: a
// frozen constant the double routines would overflow to inf or flush towards 0
bool outside_double_range(const GiNaC::numeric& x) {
  static const GiNaC::numeric largest =
      GiNaC::numeric(2).power(1024) - GiNaC::numeric(2).power(1024 - 53);  // DBL_MAX
  static const GiNaC::numeric smallest = GiNaC::numeric(2).power(-1022);   // DBL_MIN
  if (!x.is_rational() || x.is_zero()) return false;
  const GiNaC::numeric magnitude = GiNaC::abs(x);
  return magnitude > largest || magnitude < smallest;
}

// Substitutes the frozen values into one expression of the model (`what`: "contact 'wall'") and
// holds the result to the limits the parser holds the file's expressions to (k^5 at k = 1e1000
// is refused, as 1e1000^5 in the file is). A constant outside double's range (m = 1e400) is
// valid in long double: it is warned about, once a run (`warned`). False after an error.
bool freeze_expression(GiNaC::ex& e, const GiNaC::exmap& values, const SceneSelection& scene,
                       const std::string& what, bool& warned, Diagnostics& diags) {
  std::string options;  // the --freeze options of the parameters this expression has
  for (const auto& [symbol, value] : values) {
    if (!e.has(symbol)) continue;
    for (const FrozenParameter& f : scene.frozen)
      if (f.name == GiNaC::ex_to<GiNaC::symbol>(symbol).get_name())
        options += (options.empty() ? "--freeze " : ", --freeze ") + f.name +
                   (f.value ? "=" + *f.value : "");
  }
  if (options.empty()) return true;
  e = e.subs(values);
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (!GiNaC::is_a<GiNaC::numeric>(*it)) continue;
    const GiNaC::numeric& x = GiNaC::ex_to<GiNaC::numeric>(*it);
    if (!within_exact_size(x)) {
      diags.error({}, options + ": " +
                          exact_size_message("a constant of " + what + " at the frozen value"));
      return false;
    }
    if (!warned && outside_double_range(x)) {
      diags.warning({}, options + ": " + what +
                            " has a constant outside the range of double (magnitude above "
                            "DBL_MAX or below DBL_MIN): its routines in double or float will "
                            "overflow or lose it; only long double holds it");
      warned = true;
    }
  }
  return true;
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
  bool warned = false;  // of a constant outside double's range: the first one says it
  auto freeze = [&](GiNaC::ex& e, const std::string& what) {
    ok = freeze_expression(e, values, scene, what, warned, diags) && ok;
  };
  for (Point& point : model.points) {
    freeze(point.mass, "the mass of point '" + point.name + "'");
    for (GiNaC::ex& x : point.position) freeze(x, "the position of point '" + point.name + "'");
  }
  for (Body& body : model.bodies) {
    const std::string of_body = " of body '" + body.name + "'";
    freeze(body.mass, "the mass" + of_body);
    for (auto& row : body.inertia)
      for (GiNaC::ex& x : row) freeze(x, "the inertia" + of_body);
    for (GiNaC::ex& x : body.position) freeze(x, "the position" + of_body);
    for (AxisRotation& r : body.rotation) freeze(r.angle, "the rotation" + of_body);
  }
  for (auto& row : model.mass_matrix)
    for (GiNaC::ex& x : row) freeze(x, "the mass matrix");
  for (ConstraintExpr& c : model.constraints) {
    freeze(c.expr, "constraint '" + c.name + "'");
    freeze(c.restitution, "the restitution of constraint '" + c.name + "'");
  }
  for (ConstraintExpr& c : model.contacts) {
    freeze(c.expr, "contact '" + c.name + "'");
    freeze(c.restitution, "the restitution of contact '" + c.name + "'");
  }
  for (VelocityConstraint& h : model.velocity_constraints)
    freeze(h.expr, "velocity constraint '" + h.name + "'");
  return ok;
}

}  // namespace impactgen
