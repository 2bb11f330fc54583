// @file model_checker.cpp: semantic checks of a parsed model and construction of the model IR.
#include "impactgen/model/model_checker.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "impactgen/model/double_margin.hpp"
#include "impactgen/model/expression_checks.hpp"
#include "impactgen/model/expression_parser.hpp"
#include "impactgen/model/inertia_rule.hpp"
#include "impactgen/model/mass_matrix.hpp"
#include "impactgen/model/velocity_linearity.hpp"
#include "impactgen/support/bounded_read.hpp"
#include "impactgen/support/cxx_names.hpp"
#include "impactgen/support/decimal_text.hpp"
#include "impactgen/support/exact_sign.hpp"
#include "impactgen/support/input_limits.hpp"

namespace impactgen {
namespace {

// names the expression language uses itself (besides its functions and constants)
const std::set<std::string>& expression_words() {
  static const std::set<std::string> words = {"t", "dot"};
  return words;
}

// checks a C++ identifier made of [A-Za-z_][A-Za-z0-9_]*
bool is_identifier(const std::string& name) {
  if (name.empty()) return false;
  if (!(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// byte offset in `text` of a 1-based line/column counted from the start of `text`
std::size_t offset_in_text(const std::string& text, SourcePos pos) {
  std::size_t offset = 0;
  for (std::uint32_t line = 1; line < pos.line && offset < text.size(); ++offset)
    if (text[offset] == '\n') ++line;
  return std::min(text.size(), offset + (pos.column == 0 ? 0 : pos.column - 1));
}

// byte offset of the first occurrence of identifier `name` as a whole token in an expression
// text (number literals such as 1e5 are skipped), or npos
std::size_t find_identifier(const std::string& text, const std::string& name) {
  auto ident_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      while (i < text.size() && (ident_char(text[i]) || text[i] == '.')) {
        const bool exponent = text[i] == 'e' || text[i] == 'E';
        ++i;
        if (exponent && i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
      }
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = i;
      while (i < text.size() && ident_char(text[i])) ++i;
      if (text.compare(start, i - start, name) == 0 && i - start == name.size()) return start;
    } else {
      ++i;
    }
  }
  return std::string::npos;
}

// prints an expression or number for a message
std::string shown(const GiNaC::ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

// a value for a message: exact when short ("2", "3/5"), else 17 significant digits ("1e400")
std::string shown_value(const GiNaC::numeric& value) {
  std::string exact = shown(value);
  if (exact.size() <= 24) return exact;
  std::string text = decimal_literal(value, 17);  // "1.0000000000000000e400"
  const std::size_t e = text.find('e');
  std::size_t end = e == std::string::npos ? text.size() : e;
  while (end > 0 && text[end - 1] == '0') --end;
  if (end > 0 && text[end - 1] == '.') --end;
  return text.substr(0, end) + (e == std::string::npos ? "" : text.substr(e));
}

class Checker {
 public:
  Checker(const ParsedModel& parsed, Diagnostics& diags) : parsed_(parsed), diags_(diags) {}

  // runs every check; returns the model when there were no errors
  std::optional<Model> run(const std::string& source_name, const std::string& source_text) {
    Model model;
    model.source_name = source_name;
    model.source_text = source_text;
    if (parsed_.name && check_name(*parsed_.name, "model name", NameScope::model_namespace))
      model.name = parsed_.name->text;
    if (parsed_.description) model.description = parsed_.description->text;
    read_parameters(model);
    if (parsed_.coordinates) {
      read_generalized_coordinates(model);
      read_placed_points(model);
      read_bodies(model);
    } else {
      read_points(model);
    }
    // constraints, contacts and velocity constraints may move: they see the time t
    time_symbols_ = symbols_;
    time_symbols_["t"] = model.time;
    read_constraint_table(parsed_.constraints, "constraint", model, model.constraints);
    read_constraint_table(parsed_.contacts, "contact", model, model.contacts);
    read_velocity_constraints(model);
    read_impact_sets(model);
    for (const auto& c : model.constraints) model.uses_time |= c.expr.has(model.time);
    for (const auto& c : model.contacts) model.uses_time |= c.expr.has(model.time);
    for (const auto& h : model.velocity_constraints) model.uses_time |= h.expr.has(model.time);
    if (parsed_.contacts.empty()) {
      if (parsed_.contacts_pos.line != 0)
        diags_.error(parsed_.contacts_pos,
                     "[contacts] is empty: at least one contact name = \"phi\" (meaning phi >= "
                     "0) is needed");
      else
        diags_.error({1, 1},
                     "the model has no [contacts]: at least one contact name = \"phi\" (meaning "
                     "phi >= 0) is needed");
    }
    if (diags_.has_errors()) return std::nullopt;
    if (!model.generalized) {
      diagonal_mass_matrix(model);
    } else {
      auto mass_matrix = generalized_mass_matrix(model, diags_);
      if (!mass_matrix) return std::nullopt;
      model.mass_matrix = std::move(*mass_matrix);
      if (!check_every_coordinate_moves_mass(model)) return std::nullopt;
      if (!check_metric_work(model)) return std::nullopt;
    }
    return model;
  }

  // format v1: M = diag(m), each coordinate carrying its point's mass
  static void diagonal_mass_matrix(Model& model) {
    const std::size_t n = model.coordinates.size();
    model.mass_matrix.assign(n, std::vector<GiNaC::ex>(n, 0));
    for (std::size_t i = 0; i < n; ++i) model.mass_matrix[i][i] = model.mass_of(i);
  }

 private:
  // reports invalid or reserved names; returns true when the name is usable
  bool check_name(const LocatedText& name, const std::string& what,
                  NameScope scope = NameScope::other) {
    if (!is_identifier(name.text)) {
      diags_.error(name.pos, what + " '" + name.text +
                                 "' is not a valid identifier (letters, digits and '_', not "
                                 "starting with a digit)");
      return false;
    }
    std::string why;
    if (is_reserved_name(name.text, &why, scope)) {
      diags_.error(name.pos, what + " '" + name.text + "' " + why);
      return false;
    }
    return true;
  }

  // names shared by one C++ scope must be unique: `scope` groups them, `scope_rule` says so in
  // the message. Returns false (after reporting) when the name is already taken.
  bool claim(const LocatedText& name, const std::string& what, const std::string& scope,
             const std::string& scope_rule) {
    auto& seen = claimed_[scope];
    auto it = seen.find(name.text);
    if (it != seen.end()) {
      const SourcePos at = it->second.second;
      diags_.error(name.pos, "duplicate name '" + name.text + "': already used by " +
                                 it->second.first + " '" + name.text + "' at line " +
                                 std::to_string(at.line) + ", column " + std::to_string(at.column) +
                                 " (" + scope_rule + ")");
      return false;
    }
    seen.emplace(name.text, std::make_pair(what, name.pos));
    return true;
  }

  // A symbol whose definition is in error: expressions using it are not checked further, so one
  // mistake does not cascade into spurious "unknown symbol" or "depends on no coordinate" errors.
  void poison(const std::string& name) {
    auto it = symbols_.find(name);
    if (it == symbols_.end()) it = symbols_.emplace(name, GiNaC::realsymbol(name)).first;
    poisoned_.push_back(it->second);
  }
  bool is_poisoned(const GiNaC::ex& e) const {
    return std::any_of(poisoned_.begin(), poisoned_.end(),
                       [&](const GiNaC::ex& s) { return e.has(s); });
  }

  // Parses an expression located in the model file; every error is placed at its exact position
  // in the file (escapes and multi-line strings included). `rewrite` may reword the messages.
  std::optional<GiNaC::ex> parse(
      const LocatedText& text, const SymbolMap& symbols,
      const std::function<std::string(const std::string&)>& rewrite = {},
      const decltype(ExpressionContext::extra_function)& extra_function = {}) {
    Diagnostics local(diags_.file());
    auto result = parse_expression(text.text, {1, 1}, {&symbols, extra_function}, local);
    for (const Diagnostic& d : local.items()) {
      const SourcePos pos = position_in(text, offset_in_text(text.text, d.pos));
      diags_.error(pos, rewrite ? rewrite(d.message) : d.message);
    }
    return result;
  }

  static constexpr const char* kSymbolRule = "parameters and coordinates need distinct names";

  void read_parameters(Model& model) {
    const SymbolMap no_symbols;
    for (const ParsedEntry& entry : parsed_.parameters) {
      bool name_ok = check_name(entry.key, "parameter", NameScope::parameter_member);
      if (name_ok && !claim(entry.key, "parameter", "symbol", kSymbolRule)) {
        poison(entry.key.text);  // which of the two the expressions mean is unknown
        name_ok = false;
      } else if (!name_ok && is_identifier(entry.key.text)) {
        poison(entry.key.text);
      }
      const std::string what = "default of parameter '" + entry.key.text + "'";
      auto value = parse(entry.value, no_symbols, [&](const std::string& message) {
        // "unknown symbol 'b'" or "'sin' is a function; ...": a default cannot use names
        const std::size_t open = message.find('\'');
        const std::size_t close = open == std::string::npos ? open : message.find('\'', open + 1);
        if (close == std::string::npos || (message.rfind("unknown symbol ", 0) != 0 &&
                                           message.find("is a function") == std::string::npos))
          return message;
        return what + " must be a number (e.g. 2, 0.1, \"3/5\"), not an expression in " +
               message.substr(open, close - open + 1);
      });
      const bool value_ok = value && GiNaC::is_a<GiNaC::numeric>(*value) &&
                            GiNaC::ex_to<GiNaC::numeric>(*value).is_rational();
      if (value && !value_ok)
        diags_.error(
            entry.value.pos,
            what + " must be a rational number (e.g. 2, 0.1, \"3/5\"), got " + shown(*value));
      if (!name_ok) continue;
      if (!value_ok) {
        poison(entry.key.text);
        continue;
      }
      Parameter p{entry.key.text, GiNaC::realsymbol(entry.key.text),
                  GiNaC::ex_to<GiNaC::numeric>(*value), entry.key.pos};
      symbols_[p.name] = p.symbol;
      model.parameters.push_back(p);
    }
  }

  void read_points(Model& model) {
    // names and coordinates of every point first, so a mass may be checked against all of them
    for (const ParsedPoint& point : parsed_.points) {
      Point out;
      out.pos = point.pos;
      if (point.name) {
        if (check_name(*point.name, "point name"))
          claim(*point.name, "point", "point", "points need distinct names");
        out.name = point.name->text;
      }
      if (point.coordinates.empty() || point.coordinates.size() > 3) {
        diags_.error(point.coordinates_pos.line ? point.coordinates_pos : point.pos,
                     "point '" + out.name + "' must have 1 to 3 coordinates, got " +
                         std::to_string(point.coordinates.size()));
      }
      for (const LocatedText& coordinate : point.coordinates)
        if (add_coordinate(coordinate, model.points.size(), model))
          out.coordinates.push_back(model.coordinates.size() - 1);
      model.points.push_back(std::move(out));
    }
    for (std::size_t i = 0; i < parsed_.points.size(); ++i) {
      const ParsedPoint& point = parsed_.points[i];
      if (point.mass)
        model.points[i].mass =
            check_mass(*point.mass, "point '" + model.points[i].name + "'", model);
    }
  }

  // a mass expression in parameters, positive at the default parameter values; `subject` is
  // "point 'name'" or "body 'name'"
  GiNaC::ex check_mass(const LocatedText& text, const std::string& subject, const Model& model) {
    return check_parameter_quantity(text, "mass of " + subject, model, Sign::positive);
  }

  // what check_parameter_quantity requires of the value at the default parameters
  enum class Sign { positive, nonnegative, any };

  // an expression in the parameters only, of the given sign at the default parameter values;
  // `what` names it in messages ("mass of point 'p'")
  GiNaC::ex check_parameter_quantity(const LocatedText& text, const std::string& what,
                                     const Model& model, Sign required) {
    const bool zero_allowed = required == Sign::nonnegative;
    auto mass = parse(text, symbols_);
    if (!mass) return 1;
    // the coordinate written first in the text
    const Coordinate* first = nullptr;
    std::size_t first_at = std::string::npos;
    for (const Coordinate& c : model.coordinates) {
      if (!mass->has(c.position)) continue;
      const std::size_t at = find_identifier(text.text, c.name);
      if (first == nullptr || at < first_at) first = &c, first_at = at;
    }
    if (first != nullptr) {
      diags_.error(first_at == std::string::npos ? text.pos : position_in(text, first_at),
                   what + " depends on coordinate '" + first->name + "'; " +
                       (what.rfind("mass", 0) == 0 ? "a mass" : "it") +
                       " may depend only on parameters");
      return 1;
    }
    if (is_poisoned(*mass) || required == Sign::any) return *mass;
    const SignDecision sign = decide_sign(*mass, default_values(model));
    const bool is_number = GiNaC::is_a<GiNaC::numeric>(*mass);
    const std::string got =
        is_number ? "got " + text.text : values_phrase(*mass, model) + " it is " + sign.shown;
    if (!sign.real) {
      diags_.error(text.pos, what + " must be a " + (zero_allowed ? "nonnegative" : "positive") +
                                 " real number; " + got);
    } else if (!sign.decided) {
      diags_.error(text.pos, what + " must be " + (zero_allowed ? "nonnegative" : "positive") +
                                 "; " + got + " (" + sign.why + ")");
    } else if (sign.sign != 1 && !(zero_allowed && sign.sign == 0)) {
      diags_.error(text.pos, what + " must be " + (zero_allowed ? "nonnegative" : "positive") +
                                 (is_number ? ", " : "; ") + got);
    } else if (const std::string why = double_margin_violation(*mass, default_values(model));
               sign.sign == 1 && !why.empty()) {
      // "at the default parameters", or "at the frozen value of 'm' (--freeze m=1e400)"
      const std::string values = values_phrase(*mass, model, "at");
      diags_.error(text.pos,
                   what + " must be a positive normal double with margin " + values + "; " + why);
    }
    return *mass;
  }

  // ---- format v2: generalized coordinates, placed points, rigid bodies ----

  // the top-level coordinates: names claimed like v1's coordinates
  void read_generalized_coordinates(Model& model) {
    model.generalized = true;
    if (parsed_.coordinates->empty())
      diags_.error(parsed_.coordinates_pos,
                   "'coordinates' is empty: a format v2 model needs at least one generalized "
                   "coordinate");
    for (const LocatedText& coordinate : *parsed_.coordinates) add_coordinate(coordinate, 0, model);
  }

  // a coordinate (of point `point` in v1) checked and claimed as a symbol, appended to the
  // model; false (after reporting, its name poisoned) when its name is unusable
  bool add_coordinate(const LocatedText& coordinate, std::size_t point, Model& model) {
    if (!check_name(coordinate, "coordinate")) {
      if (is_identifier(coordinate.text)) poison(coordinate.text);
      return false;
    }
    if (!claim(coordinate, "coordinate", "symbol", kSymbolRule)) {
      poison(coordinate.text);
      return false;
    }
    Coordinate c{coordinate.text, GiNaC::realsymbol(coordinate.text),
                 GiNaC::realsymbol("v_" + coordinate.text), point, coordinate.pos};
    symbols_[c.name] = c.position;
    model.coordinates.push_back(c);
    return true;
  }

  // a name of a point or body (they share one scope: both name masses in the banner)
  std::string read_part_name(const std::optional<LocatedText>& name, const std::string& what) {
    if (!name) return {};
    if (check_name(*name, what + " name"))
      claim(*name, what, "point", "points and bodies need distinct names");
    return name->text;
  }

  // `text` from byte `offset` on, positions kept
  static LocatedText suffix_of(const LocatedText& text, std::size_t offset) {
    LocatedText out{text.text.substr(offset), position_in(text, offset), {}};
    if (!text.byte_pos.empty())
      out.byte_pos.assign(text.byte_pos.begin() + static_cast<std::ptrdiff_t>(offset),
                          text.byte_pos.end());
    return out;
  }

  // an expression placing a part: in the coordinates and parameters (not t), with derivatives
  // code can be generated for, real somewhere; nullopt after reporting
  std::optional<GiNaC::ex> placement(const LocatedText& text, const std::string& subject,
                                     const Model& model) {
    const auto no_time = [](const std::string& message) {
      return message == "unknown symbol 't'"
                 ? std::string(
                       "positions and orientations may not depend on t (the kinetic "
                       "energy must be a quadratic form in the velocities; write a "
                       "moving frame as a moving constraint)")
                 : message;
    };
    auto expr = parse(text, symbols_, no_time, dot_outside_velocity_constraints());
    if (!expr || is_poisoned(*expr)) return std::nullopt;
    std::vector<GiNaC::ex> variables;
    for (const Coordinate& c : model.coordinates) variables.push_back(c.position);
    if (!check_generable(subject, text.pos, *expr, variables, model)) return std::nullopt;
    return expr;
  }

  // a position list (its size checked by the reader); empty after an error
  std::vector<GiNaC::ex> read_position(const std::vector<LocatedText>& texts,
                                       const std::string& subject, const Model& model) {
    std::vector<GiNaC::ex> out;
    bool ok = true;
    for (std::size_t k = 0; k < texts.size(); ++k) {
      auto x = placement(texts[k], "position " + std::to_string(k + 1) + " of " + subject, model);
      ok = ok && x.has_value();
      out.push_back(x ? *x : GiNaC::ex(0));
    }
    return ok ? out : std::vector<GiNaC::ex>{};
  }

  // [[point]] of a v2 model: name, mass, position
  void read_placed_points(Model& model) {
    for (const ParsedPoint& point : parsed_.points) {
      Point out;
      out.pos = point.pos;
      out.name = read_part_name(point.name, "point");
      if (point.mass) out.mass = check_mass(*point.mass, "point '" + out.name + "'", model);
      out.position = read_position(point.position, "point '" + out.name + "'", model);
      model.points.push_back(std::move(out));
    }
  }

  // [[body]]: name, mass, inertia, position and one orientation key (the reader has checked
  // which keys are present and that their kinds match)
  void read_bodies(Model& model) {
    for (const ParsedBody& body : parsed_.bodies) {
      Body out;
      out.pos = body.pos;
      out.name = read_part_name(body.name, "body");
      const std::string subject = "body '" + out.name + "'";
      if (body.mass) out.mass = check_mass(*body.mass, subject, model);
      out.position = read_position(body.position, subject, model);
      out.inertia = read_inertia(body, subject, model);
      if (body.angle) {
        if (auto angle = placement(*body.angle, "the angle of " + subject, model))
          out.rotation.push_back({2, *angle});
      }
      for (const LocatedText& r : body.rotation) {
        const std::size_t axis = r.text.size() > 2 && r.text[1] == ':'
                                     ? std::string_view("xyz").find(r.text[0])
                                     : std::string_view::npos;
        if (axis > 2) {
          diags_.error(r.pos,
                       "rotation axis must be x, y or z, written \"axis:angle\" (e.g. "
                       "\"z:yaw\"), got '" +
                           r.text + "'");
          continue;
        }
        if (auto angle = placement(suffix_of(r, 2), "a rotation angle of " + subject, model))
          out.rotation.push_back({static_cast<int>(axis), *angle});
      }
      model.bodies.push_back(std::move(out));
    }
  }

  // the inertia about the centre of mass in body axes: 1x1 (planar) or a symmetric 3x3 (three
  // principal moments are its diagonal); each moment nonnegative at the defaults
  std::vector<std::vector<GiNaC::ex>> read_inertia(const ParsedBody& body,
                                                   const std::string& subject, const Model& model) {
    const auto moment = [&](const LocatedText& text) {
      return check_parameter_quantity(text, "the inertia of " + subject, model, Sign::nonnegative);
    };
    const std::size_t errors_before = diags_.error_count();
    switch (body.inertia_shape) {
      case InertiaShape::scalar:
        return {{moment(body.inertia.at(0))}};
      case InertiaShape::principal: {
        std::vector<std::vector<GiNaC::ex>> I(3, std::vector<GiNaC::ex>(3, 0));
        for (std::size_t k = 0; k < 3; ++k) I[k][k] = moment(body.inertia.at(k));
        return check_rigid_inertia(I, body, subject, model, errors_before);
      }
      case InertiaShape::matrix: {
        std::vector<std::vector<GiNaC::ex>> I(3, std::vector<GiNaC::ex>(3, 0));
        for (std::size_t r = 0; r < 3; ++r)
          for (std::size_t c = 0; c < 3; ++c) {
            const LocatedText& text = body.inertia.at(3 * r + c);
            I[r][c] = r == c ? moment(text)
                             : check_parameter_quantity(text, "the inertia of " + subject, model,
                                                        Sign::any);
          }
        for (std::size_t r = 0; r < 3; ++r)
          for (std::size_t c = r + 1; c < 3; ++c)
            if (!(I[r][c] - I[c][r]).expand().is_zero())
              diags_.error(body.inertia.at(3 * c + r).pos,
                           "the inertia of " + subject + " must be symmetric: entry (" +
                               std::to_string(c + 1) + ", " + std::to_string(r + 1) +
                               ") differs from entry (" + std::to_string(r + 1) + ", " +
                               std::to_string(c + 1) + ")");
        return check_rigid_inertia(I, body, subject, model, errors_before);
      }
      case InertiaShape::absent:
        break;
    }
    return {};
  }

  // I, after reporting at its first entry when it is not the inertia of a rigid body at the
  // defaults (inertia_rule.hpp); not judged when an entry was refused already
  std::vector<std::vector<GiNaC::ex>> check_rigid_inertia(std::vector<std::vector<GiNaC::ex>> I,
                                                          const ParsedBody& body,
                                                          const std::string& subject,
                                                          const Model& model,
                                                          std::size_t errors_before) {
    if (diags_.error_count() != errors_before) return I;
    const std::string why = inertia_violation(I, default_values(model));
    if (!why.empty())
      diags_.error(body.inertia.at(0).pos,
                   "the inertia of " + subject + " is not that of a rigid body: " + why);
    return I;
  }

  // A coordinate no point or body position or orientation depends on moves no mass: its row of
  // M is zero and every impact would be undefined. (M singular only at special configurations
  // is the analysis stage's sampled check.)
  bool check_every_coordinate_moves_mass(const Model& model) {
    bool ok = true;
    for (std::size_t i = 0; i < model.coordinates.size(); ++i) {
      const bool moves = std::any_of(model.mass_matrix[i].begin(), model.mass_matrix[i].end(),
                                     [](const GiNaC::ex& e) { return !e.is_zero(); });
      if (moves) continue;
      diags_.error(model.coordinates[i].pos,
                   "coordinate '" + model.coordinates[i].name +
                       "' moves no mass: no point's or body's position or orientation depends "
                       "on it, so the mass matrix is singular");
      ok = false;
    }
    return ok;
  }

  // The impact formulas in a non-diagonal M metric carry every contact and bilateral row
  // through M's unrolled LDL^T: their work is bounded (kMaxMetricWork).
  bool check_metric_work(const Model& model) {
    if (model.mass_matrix_is_diagonal()) return true;
    std::size_t weight =
        4 + model.contacts.size() + model.constraints.size() + model.velocity_constraints.size();
    for (const ImpactSet& set : model.impacts) weight += set.contacts.size();
    const std::size_t operations = ldlt_operations(model.mass_matrix);
    if (operations <= limits::kMaxMetricWork / weight) return true;
    diags_.error(parsed_.coordinates_pos,
                 "the impact formulas in the metric of the mass matrix take about " +
                     std::to_string(operations) + " x " + std::to_string(weight) +
                     " operations (its LDL^T x (4 + contacts + bilateral rows + contacts of "
                     "impact sets)), more than the limit of " +
                     std::to_string(limits::kMaxMetricWork) +
                     " (kMaxMetricWork, see Limits in docs/model-format.md); use fewer "
                     "coordinates coupled in the mass matrix, or fewer contacts");
    return false;
  }

  void read_constraint_table(const std::vector<ParsedEntry>& entries, const std::string& what,
                             const Model& model, std::vector<ConstraintExpr>& out) {
    for (const ParsedEntry& entry : entries) {
      const bool name_ok =
          check_name(entry.key, what) &&
          claim(entry.key, what, "routine", "constraints and contacts need distinct names");
      auto expr = parse(entry.value, time_symbols_, {}, dot_outside_velocity_constraints());
      if (!expr || !name_ok || is_poisoned(*expr)) continue;
      const bool uses_coordinate =
          std::any_of(model.coordinates.begin(), model.coordinates.end(),
                      [&](const Coordinate& c) { return expr->has(c.position); });
      if (!uses_coordinate) {
        diags_.error(entry.value.pos,
                     what + " '" + entry.key.text + "' depends on no coordinate: " +
                         (what == "contact" ? "it can never be struck" : "it constrains nothing") +
                         " (expected an expression in the coordinates)");
        continue;
      }
      std::vector<GiNaC::ex> variables = position_variables(model);
      if (!check_generable(what + " '" + entry.key.text + "'", entry.value.pos, *expr, variables,
                           model))
        continue;
      ConstraintExpr parsed{entry.key.text, entry.value.text, *expr, entry.key.pos};
      if (entry.restitution) {
        auto e = check_restitution(*entry.restitution, entry.key.text, model);
        if (!e) continue;
        parsed.restitution = *e;
      }
      out.push_back(std::move(parsed));
    }
  }

  // the variables of a position-level expression: the coordinates and the time
  static std::vector<GiNaC::ex> position_variables(const Model& model) {
    std::vector<GiNaC::ex> out;
    for (const Coordinate& c : model.coordinates) out.push_back(c.position);
    out.push_back(model.time);
    return out;
  }

  // the default value of every parameter
  static GiNaC::exmap default_values(const Model& model) {
    GiNaC::exmap defaults;
    for (const Parameter& p : model.parameters) defaults[p.symbol] = p.default_value;
    return defaults;
  }

  // how a message names the values `e` was checked at: "with the frozen value of 'd'
  // (--freeze d=2)" when --freeze set one of its parameters, else "with the default parameters"
  std::string values_phrase(const GiNaC::ex& e, const Model& model,
                            const std::string& preposition = "with") const {
    std::string frozen;
    std::size_t count = 0;
    for (const Parameter& p : model.parameters) {
      const auto& names = parsed_.frozen_parameters;
      if (!e.has(p.symbol) || std::find(names.begin(), names.end(), p.name) == names.end())
        continue;
      frozen += (frozen.empty() ? "" : ", ") +
                ("'" + p.name + "' (--freeze " + p.name + "=" + shown_value(p.default_value) + ")");
      ++count;
    }
    if (count == 0) return preposition + " the default parameters";
    return preposition + (count == 1 ? " the frozen value of " : " the frozen values of ") + frozen;
  }

  // Refuses an expression whose code cannot be generated (its derivatives in `variables` too
  // large or using a function without a spelling), or which is not real anywhere (not defined
  // at the default parameters, or not real at any sampled configuration, e.g. sqrt(-1 - x^2)).
  bool check_generable(const std::string& subject, SourcePos pos, const GiNaC::ex& expr,
                       const std::vector<GiNaC::ex>& variables, const Model& model) {
    std::string obstacle = code_generation_obstacle(expr);
    for (std::size_t i = 0; i < variables.size() && obstacle.empty(); ++i) {
      const GiNaC::symbol& variable = GiNaC::ex_to<GiNaC::symbol>(variables[i]);
      try {
        obstacle = code_generation_obstacle(real_derivative(expr, variable));
      } catch (const std::exception& e) {  // GiNaC's pole_error: 0^f differentiated, say
        obstacle = std::string("is undefined (GiNaC: ") + e.what() + "; a power of zero?)";
      }
      if (!obstacle.empty()) obstacle = "its derivative in " + variable.get_name() + " " + obstacle;
    }
    if (!obstacle.empty()) {
      diags_.error(pos, "cannot generate code for " + subject + ": " + obstacle);
      return false;
    }
    std::vector<GiNaC::ex> sampled = position_variables(model);
    for (const Coordinate& c : model.coordinates) sampled.push_back(c.velocity);
    const std::string unreal =
        real_somewhere(expr, {sampled, default_values(model), values_phrase(expr, model)});
    if (!unreal.empty()) {
      diags_.error(pos, subject + " " + unreal);
      return false;
    }
    return true;
  }

  // dot(x) is only meaningful in [velocity_constraints]
  std::function<std::optional<GiNaC::ex>(std::string_view, const std::vector<GiNaC::ex>&)>
  dot_outside_velocity_constraints() const {
    return [](std::string_view name, const std::vector<GiNaC::ex>&) -> std::optional<GiNaC::ex> {
      if (name != "dot") return std::nullopt;
      throw std::invalid_argument(
          "dot() may only appear in [velocity_constraints] (positions constraints are "
          "differentiated by impactgen)");
    };
  }

  // a restitution coefficient: an expression in parameters with a default value in [0, 1]
  std::optional<GiNaC::ex> check_restitution(const LocatedText& text, const std::string& contact,
                                             const Model& model) {
    SymbolMap parameters;
    for (const Parameter& p : model.parameters) parameters[p.name] = p.symbol;
    auto e = parse(text, parameters);
    if (!e) return std::nullopt;
    const GiNaC::exmap defaults = default_values(model);
    const SignDecision low = decide_sign(*e, defaults), high = decide_sign(1 - *e, defaults);
    if (low.sign < 0 || high.sign < 0 || !low.decided || !high.decided || !low.real || !high.real) {
      const std::string why = !low.decided ? low.why : !high.decided ? high.why : "";
      diags_.error(text.pos, "restitution of contact '" + contact + "' must lie in [0, 1]; " +
                                 values_phrase(*e, model) + " it is " + low.shown +
                                 (why.empty() ? "" : " (" + why + ")"));
      return std::nullopt;
    }
    return e;
  }

  // [velocity_constraints]: expressions linear in dot(x), meaning expression = 0
  void read_velocity_constraints(Model& model) {
    auto dot = [&](std::string_view name,
                   const std::vector<GiNaC::ex>& args) -> std::optional<GiNaC::ex> {
      if (name != "dot") return std::nullopt;
      if (args.size() != 1) throw std::invalid_argument("dot() takes one coordinate");
      for (const Coordinate& c : model.coordinates)
        if (args[0].is_equal(c.position)) return GiNaC::ex(c.velocity);
      throw std::invalid_argument("dot() takes a coordinate name, e.g. dot(x1)");
    };
    for (const ParsedEntry& entry : parsed_.velocity_constraints) {
      const bool name_ok =
          check_name(entry.key, "velocity constraint") &&
          claim(entry.key, "velocity constraint", "routine",
                "constraints, velocity constraints and contacts need distinct names");
      auto expr = parse(entry.value, time_symbols_, {}, dot);
      if (!expr || !name_ok || is_poisoned(*expr)) continue;
      std::vector<GiNaC::ex> variables;
      for (const Coordinate& c : model.coordinates) variables.push_back(c.velocity);
      const bool uses_velocity = std::any_of(variables.begin(), variables.end(),
                                             [&](const GiNaC::ex& v) { return expr->has(v); });
      if (!uses_velocity) {
        diags_.error(entry.value.pos,
                     "velocity constraint '" + entry.key.text +
                         "' depends on no velocity: write it with dot(x) of the coordinates "
                         "(a position constraint belongs in [constraints])");
        continue;
      }
      // before anything evaluates it: a rate under abs or in a denominator may be undefined
      if (!is_affine_in(*expr, variables)) {
        diags_.error(entry.value.pos,
                     "velocity constraint '" + entry.key.text +
                         "' must be linear in the velocities dot(...): a sum of terms "
                         "coefficient*dot(x) and a term free of them, with no dot(...) inside a "
                         "function, a root or a denominator");
        continue;
      }
      if (!check_generable("velocity constraint '" + entry.key.text + "'", entry.value.pos, *expr,
                           variables, model))
        continue;
      model.velocity_constraints.push_back(
          {entry.key.text, entry.value.text, *expr, entry.key.pos});
    }
  }

  // true when [contacts] declares `name`, whether or not the contact was accepted
  bool declared_contact(const std::string& name) const {
    return std::any_of(parsed_.contacts.begin(), parsed_.contacts.end(),
                       [&](const ParsedEntry& entry) { return entry.key.text == name; });
  }

  // [impacts]: named sets of contacts closed at once
  void read_impact_sets(Model& model) {
    constexpr std::size_t kMaxContacts = limits::kMaxSimultaneousContacts;
    for (const ParsedImpactSet& set : parsed_.impacts) {
      if (!check_name(set.name, "impact set") ||
          !claim(set.name, "impact set", "routine",
                 "impact sets, constraints and contacts need distinct names"))
        continue;
      ImpactSet out{set.name.text, {}, set.name.pos};
      bool ok = true;
      for (const LocatedText& name : set.contacts) {
        std::size_t index = model.contacts.size();
        for (std::size_t c = 0; c < model.contacts.size(); ++c)
          if (model.contacts[c].name == name.text) index = c;
        if (index == model.contacts.size()) {
          // a contact refused already has its error: the set is dropped without another one
          if (!declared_contact(name.text))
            diags_.error(name.pos, "impact set '" + set.name.text + "' names '" + name.text +
                                       "', which is not a contact of this model");
          ok = false;
        } else if (std::find(out.contacts.begin(), out.contacts.end(), index) !=
                   out.contacts.end()) {
          diags_.error(name.pos, "impact set '" + set.name.text + "' lists contact '" + name.text +
                                     "' twice");
          ok = false;
        } else {
          out.contacts.push_back(index);
        }
      }
      if (ok && out.contacts.empty()) {
        diags_.error(set.pos, "impact set '" + set.name.text + "' is empty");
        ok = false;
      }
      if (ok && out.contacts.size() > kMaxContacts) {
        diags_.error(set.pos, "impact set '" + set.name.text + "' has " +
                                  std::to_string(out.contacts.size()) +
                                  " contacts; generated routines handle at most " +
                                  std::to_string(kMaxContacts) +
                                  " (use the generic runtime path for more)");
        ok = false;
      }
      if (ok) model.impacts.push_back(std::move(out));
    }
  }

  const ParsedModel& parsed_;
  Diagnostics& diags_;
  SymbolMap symbols_;
  SymbolMap time_symbols_;  // symbols_ and the time t
  std::vector<GiNaC::ex> poisoned_;
  std::map<std::string, std::map<std::string, std::pair<std::string, SourcePos>>> claimed_;
};

}  // namespace

bool is_reserved_name(const std::string& name, std::string* why, NameScope scope) {
  auto say = [&](const std::string& reason) {
    if (why) *why = reason;
    return true;
  };
  if (is_cxx_keyword(name)) return say("is a C++ keyword");
  const auto& functions = builtin_function_names();
  if (std::find(functions.begin(), functions.end(), name) != functions.end())
    return say("is the name of a built-in function");
  const auto& constants = builtin_constant_names();
  if (std::find(constants.begin(), constants.end(), name) != constants.end())
    return say("is the name of a built-in constant");
  if (expression_words().count(name))
    return say("is a word of the expression language ('t' is the time, 'dot' a velocity)");
  if (name.empty() || name[0] == '_' || name.find("__") != std::string::npos)
    return say("is reserved (names starting with '_' or containing '__' belong to C++)");
  if (is_header_macro(name))
    return say(
        "is a macro of the C/C++ headers generated code is compiled with (it would be "
        "replaced in the header)");
  if (scope == NameScope::model_namespace) {
    if (name == "std" || name == "impactgen" || name == "main")
      return say(
          "would clash, as the generated namespace, with '" + name + "' (" +
          (name == "main" ? "the program's main function)" : "a namespace of the same name)"));
    if (is_global_c_name(name))
      return say("would clash, as the generated namespace, with the C library's global '" + name +
                 "'");
  }
  if (scope == NameScope::parameter_member && (name == "Scalar" || name == "Parameters"))
    return say(std::string("would be a member of the generated struct Parameters<Scalar>, which "
                           "C++ forbids for ") +
               (name == "Scalar" ? "the name of its template parameter" : "the name of its class"));
  return false;
}

std::optional<Model> check_model(const ParsedModel& parsed, const std::string& source_name,
                                 const std::string& source_text, Diagnostics& diags) {
  return Checker(parsed, diags).run(source_name, source_text);
}

}  // namespace impactgen
