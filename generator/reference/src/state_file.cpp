// @file state_file.cpp: exact reading of impact states from JSON, bounded (input_limits.hpp):
// the file's size and nesting, the digits and exponents of its numbers; every key once at any
// depth; parameters within their domain (masses positive, restitutions in [0, 1]).
#include "impactgen/reference/state_file.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string_view>

#include "impactgen/model/decimal_literal.hpp"
#include "impactgen/model/double_margin.hpp"
#include "impactgen/model/inertia_rule.hpp"
#include "impactgen/reference/json_positions.hpp"
#include "impactgen/support/exact_sign.hpp"
#include "impactgen/support/input_limits.hpp"
#include "impactgen/support/text_escape.hpp"

namespace impactgen {
namespace {

// `text` without the ASCII blanks at its ends
std::string_view trimmed(std::string_view text) {
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

// "p/q" with an optional sign on p and blanks around '/'; nullopt (error set or not) otherwise
std::optional<GiNaC::numeric> read_fraction(std::string_view text, std::size_t slash,
                                            std::string& error) {
  std::string_view p = trimmed(text.substr(0, slash)), q = trimmed(text.substr(slash + 1));
  const bool negative = !p.empty() && p.front() == '-';
  if (!p.empty() && (p.front() == '-' || p.front() == '+')) p.remove_prefix(1);
  const auto numerator = read_integer_literal(p, error);
  if (!numerator) return std::nullopt;
  const auto denominator = read_integer_literal(q, error);
  if (!denominator || denominator->is_zero()) return std::nullopt;
  const GiNaC::numeric value = *numerator / *denominator;
  return negative ? -value : value;
}

}  // namespace

std::optional<GiNaC::numeric> parse_exact_number(const std::string& text, std::string& error) {
  error.clear();
  std::string_view body = trimmed(text);
  const std::size_t slash = body.find('/');
  if (slash != std::string_view::npos) return read_fraction(body, slash, error);
  const bool negative = !body.empty() && body.front() == '-';
  if (!body.empty() && (body.front() == '-' || body.front() == '+')) body.remove_prefix(1);
  const auto value = read_decimal_literal(body, error);
  if (!value) return std::nullopt;
  return negative ? -*value : *value;
}

std::optional<GiNaC::numeric> parse_exact_number(const std::string& text) {
  std::string error;
  return parse_exact_number(text, error);
}

GiNaC::numeric exact_value_of(double value) {
  // value = fraction * 2^exponent, fraction in [1/2, 1) with 53 bits: exact, subnormals too
  int exponent = 0;
  const double fraction = std::frexp(value, &exponent);
  const auto mantissa = static_cast<long long>(std::ldexp(fraction, 53));
  const GiNaC::numeric two(2);
  return GiNaC::numeric(std::to_string(mantissa).c_str()) * two.power(exponent - 53);
}

namespace {

// Thrown by the JSON parser's callback: a duplicate key or too deep a nesting, and where
// (a path with a duplicate key, or the depth of the first container too deep)
struct StateFileError {
  std::string message;
  std::vector<std::string> duplicate_path;
  std::size_t depth = 0;
};

// the path of the keys open at a point of the parse, for messages ("velocities")
std::string key_path(const std::vector<std::string>& keys) {
  std::string out;
  for (const std::string& k : keys) out += (out.empty() ? "\"" : ".\"") + k + "\"";
  return out.empty() ? "the top level" : out;
}

// Parses JSON text refusing duplicate keys at any depth and nesting beyond the limit.
nlohmann::json parse_json_strictly(const std::string& text) {
  std::vector<std::set<std::string>> seen;  // the keys of each open object (arrays: none)
  std::vector<std::string> path;            // the key of each open container
  std::string last_key;
  auto callback = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start || event == Event::array_start) {
      if (depth >= limits::kMaxNestingDepth)
        throw StateFileError{"arrays and objects are nested more than " +
                                 std::to_string(limits::kMaxNestingDepth) +
                                 " levels deep (kMaxNestingDepth, see Limits in "
                                 "docs/model-format.md); a state needs 2",
                             {},
                             static_cast<std::size_t>(depth)};
      if (depth > 0) path.push_back(last_key);
      seen.emplace_back();
    } else if (event == Event::object_end || event == Event::array_end) {
      if (!seen.empty()) seen.pop_back();
      if (!path.empty() && depth > 0) path.pop_back();
    } else if (event == Event::key) {
      last_key = parsed.get<std::string>();
      if (!seen.empty() && !seen.back().insert(last_key).second) {
        std::vector<std::string> duplicate = path;
        duplicate.push_back(last_key);
        throw StateFileError{"duplicate key \"" + last_key + "\" in " + key_path(path) +
                                 " (each key may appear once)",
                             duplicate, 0};
      }
    }
    return true;
  };
  return nlohmann::json::parse(text, callback);
}

// one JSON value -> exact rational; `error` says why not (empty: not a number)
std::optional<GiNaC::numeric> exact_from_json(const nlohmann::json& value, std::string& error) {
  error.clear();
  if (value.is_number_unsigned())
    return GiNaC::numeric(std::to_string(value.get<unsigned long long>()).c_str());
  if (value.is_number_integer())
    return GiNaC::numeric(std::to_string(value.get<long long>()).c_str());
  if (value.is_number_float()) {
    const double d = value.get<double>();
    if (!std::isfinite(d)) return std::nullopt;
    return exact_value_of(d);
  }
  if (value.is_string()) return parse_exact_number(value.get<std::string>(), error);
  return std::nullopt;
}

// the message for a value that is not a usable number
std::string bad_number(const std::string& where, const std::string& why) {
  if (!why.empty()) return where + " is out of range: " + why;
  return where + " must be a finite number or a string holding a decimal or a fraction";
}

// an error of a state file: its message and the byte offset it points at
struct LocatedError {
  std::string message;
  std::size_t offset = 0;
};

// fills `out` from the object `section`, keyed by the given names; `at` places the errors
bool read_section(const nlohmann::json& root, const std::string& section,
                  const std::vector<std::string>& names, bool required,
                  std::vector<GiNaC::numeric>& out, const JsonPositions& at, LocatedError& error) {
  if (!root.contains(section)) {
    if (required) error = {"missing \"" + section + "\"", at.offset({})};
    return !required;
  }
  const auto& table = root[section];
  if (!table.is_object()) {
    error = {"\"" + section + "\" must be an object keyed by name", at.offset({section})};
    return false;
  }
  for (const auto& [key, value] : table.items()) {
    auto it = std::find(names.begin(), names.end(), key);
    if (it == names.end()) {
      error = {"\"" + section + "\" has unknown name \"" + key + "\"",
               at.offset({section, key}, true)};
      return false;
    }
    std::string why;
    auto exact = exact_from_json(value, why);
    if (!exact) {
      error = {bad_number("\"" + section + "\".\"" + key + "\"", why), at.offset({section, key})};
      return false;
    }
    out[static_cast<std::size_t>(it - names.begin())] = *exact;
  }
  if (required) {
    for (const std::string& name : names) {
      if (!table.contains(name)) {
        error = {"\"" + section + "\" is missing \"" + name + "\"", at.offset({section})};
        return false;
      }
    }
  }
  return true;
}

// the parameters' values substituted for their symbols
GiNaC::exmap parameter_values(const Model& model, const ExactState& state) {
  GiNaC::exmap at;
  for (std::size_t p = 0; p < model.parameters.size(); ++p)
    at[model.parameters[p].symbol] = state.parameters[p];
  return at;
}

// the error when `mass` (of the point or body `what`) is not positive at `at`, else empty
std::string mass_domain_error(const std::string& what, const GiNaC::ex& mass,
                              const GiNaC::exmap& at) {
  const SignDecision sign = decide_sign(mass, at);
  if (sign.sign == 1) {
    const std::string why = double_margin_violation(mass, at);
    if (why.empty()) return {};
    return "the \"parameters\" give " + what + " a mass that is not a positive normal double " +
           "with margin: " + why;
  }
  return "the \"parameters\" give " + what + " the mass " + sign.shown +
         (sign.decided ? "" : " (" + sign.why + ")") +
         ": masses must be positive (see the [parameters] of the model)";
}

// the parameters keep every mass (of points, and of bodies in format v2) positive, every inertia
// that of a rigid body and every restitution in [0, 1]; else the error
std::string parameter_domain_error(const Model& model, const ExactState& state) {
  const GiNaC::exmap at = parameter_values(model, state);
  for (const Point& point : model.points) {
    std::string error = mass_domain_error("point '" + point.name + "'", point.mass, at);
    if (!error.empty()) return error;
  }
  for (const Body& body : model.bodies) {
    std::string error = mass_domain_error("body '" + body.name + "'", body.mass, at);
    if (!error.empty()) return error;
    const std::string why = inertia_violation(body.inertia, at);
    if (!why.empty())
      return "the \"parameters\" give body '" + body.name +
             "' an inertia that is not that of a rigid body: " + why +
             " (see the [parameters] of the model)";
  }
  for (const ConstraintExpr& contact : model.contacts) {
    const SignDecision low = decide_sign(contact.restitution, at);
    const SignDecision high = decide_sign(1 - contact.restitution, at);
    if (low.sign < 0 || high.sign < 0 || !low.decided || !high.decided || !low.real || !high.real)
      return "the \"parameters\" give contact '" + contact.name + "' the restitution " + low.shown +
             ": a restitution must lie in [0, 1]";
  }
  return {};
}

}  // namespace

namespace {

// read_state with the error's offset (see the header)
std::optional<ExactState> read_located_state(const std::string& json_text, const Model& model,
                                             LocatedError& error) {
  if (json_text.size() > limits::kMaxStateFileBytes) {
    error = {"the state file has " + std::to_string(json_text.size()) +
                 " bytes, more than the limit of " + std::to_string(limits::kMaxStateFileBytes) +
                 " (kMaxStateFileBytes, see Limits in docs/model-format.md)",
             0};
    return std::nullopt;
  }
  const JsonPositions at(json_text);
  nlohmann::json root;
  try {
    root = parse_json_strictly(json_text);
  } catch (const StateFileError& e) {
    error = {e.message, e.duplicate_path.empty() ? at.first_at_depth(e.depth)
                                                 : at.duplicate(e.duplicate_path)};
    return std::nullopt;
  } catch (const nlohmann::json::parse_error& e) {
    error = {std::string("invalid JSON: ") + e.what(), e.byte == 0 ? 0 : e.byte - 1};
    return std::nullopt;
  } catch (const std::exception& e) {
    error = {std::string("invalid JSON: ") + e.what(), at.offset({})};
    return std::nullopt;
  }
  if (!root.is_object()) {
    error = {"the state must be a JSON object", at.offset({})};
    return std::nullopt;
  }
  for (const auto& [key, value] : root.items()) {
    (void)value;
    if (key != "positions" && key != "velocities" && key != "parameters" && key != "t") {
      error = {"unknown key \"" + key + "\" (expected positions, velocities, parameters, t)",
               at.offset({key}, true)};
      return std::nullopt;
    }
  }
  std::vector<std::string> coordinates, parameters;
  for (const Coordinate& c : model.coordinates) coordinates.push_back(c.name);
  ExactState state;
  state.positions.resize(coordinates.size());
  state.velocities.resize(coordinates.size());
  for (const Parameter& p : model.parameters) {
    parameters.push_back(p.name);
    state.parameters.push_back(p.default_value);
  }
  if (!read_section(root, "positions", coordinates, true, state.positions, at, error) ||
      !read_section(root, "velocities", coordinates, true, state.velocities, at, error) ||
      !read_section(root, "parameters", parameters, false, state.parameters, at, error))
    return std::nullopt;
  if (root.contains("t")) {
    std::string why;
    auto t = exact_from_json(root["t"], why);
    if (!t) {
      error = {bad_number("\"t\"", why), at.offset({"t"})};
      return std::nullopt;
    }
    state.time = *t;
  }
  error = {parameter_domain_error(model, state), at.offset({"parameters"})};
  if (!error.message.empty()) return std::nullopt;
  return state;
}

}  // namespace

std::optional<ExactState> read_state(const std::string& json_text, const Model& model,
                                     std::string& error, SourcePos* error_pos) {
  LocatedError located;
  std::optional<ExactState> state = read_located_state(json_text, model, located);
  error = message_safe(located.message);
  if (error_pos) *error_pos = JsonPositions(json_text).position(located.offset);
  return state;
}

}  // namespace impactgen
