// @file state_file.cpp: exact reading of impact states from JSON.
#include "state_file.hpp"

#include <cln/float_io.h>
#include <cln/rational.h>
#include <cln/real.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>

namespace impactgen {

std::optional<GiNaC::numeric> parse_exact_number(const std::string& text) {
  static const std::regex fraction(R"(^\s*([+-]?\d+)\s*/\s*(\d+)\s*$)");
  static const std::regex decimal(R"(^\s*([+-]?)(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?\s*$)");
  std::smatch m;
  if (std::regex_match(text, m, fraction)) {
    const GiNaC::numeric den(m[2].str().c_str());
    if (den.is_zero()) return std::nullopt;
    return GiNaC::numeric(m[1].str().c_str()) / den;
  }
  if (!std::regex_match(text, m, decimal)) return std::nullopt;
  const std::string whole = m[2].str(), frac = m[3].str();
  if (whole.empty() && frac.empty()) return std::nullopt;
  const std::string digits = (whole.empty() ? "0" : whole) + frac;
  long exponent = m[4].matched ? std::stol(m[4].str()) : 0;
  exponent -= static_cast<long>(frac.size());
  GiNaC::numeric value(digits.c_str());
  const GiNaC::numeric scale = GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(std::labs(exponent)));
  value = exponent >= 0 ? value * scale : value / scale;
  return m[1].str() == "-" ? -value : value;
}

GiNaC::numeric exact_value_of(double value) {
  return GiNaC::numeric(cln::cl_N(cln::rational(cln::cl_DF(value))));
}

namespace {

// one JSON value -> exact rational
std::optional<GiNaC::numeric> exact_from_json(const nlohmann::json& value) {
  if (value.is_number_integer()) {
    return value.is_number_unsigned()
               ? GiNaC::numeric(std::to_string(value.get<unsigned long long>()).c_str())
               : GiNaC::numeric(std::to_string(value.get<long long>()).c_str());
  }
  if (value.is_number_float()) {
    const double d = value.get<double>();
    if (!std::isfinite(d)) return std::nullopt;
    return exact_value_of(d);
  }
  if (value.is_string()) return parse_exact_number(value.get<std::string>());
  return std::nullopt;
}

// fills `out` from the object `section`, keyed by the given names
bool read_section(const nlohmann::json& root, const std::string& section,
                  const std::vector<std::string>& names, bool required,
                  std::vector<GiNaC::numeric>& out, std::string& error) {
  if (!root.contains(section)) {
    if (required) error = "missing \"" + section + "\"";
    return !required;
  }
  const auto& table = root[section];
  if (!table.is_object()) {
    error = "\"" + section + "\" must be an object keyed by name";
    return false;
  }
  for (const auto& [key, value] : table.items()) {
    auto it = std::find(names.begin(), names.end(), key);
    if (it == names.end()) {
      error = "\"" + section + "\" has unknown name \"" + key + "\"";
      return false;
    }
    auto exact = exact_from_json(value);
    if (!exact) {
      error = "\"" + section + "\".\"" + key +
              "\" must be a finite number or a string holding a decimal or a fraction";
      return false;
    }
    out[static_cast<std::size_t>(it - names.begin())] = *exact;
  }
  if (required) {
    for (const std::string& name : names) {
      if (!table.contains(name)) {
        error = "\"" + section + "\" is missing \"" + name + "\"";
        return false;
      }
    }
  }
  return true;
}

}  // namespace

std::optional<ExactState> read_state(const std::string& json_text, const Model& model,
                                     std::string& error) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(json_text);
  } catch (const std::exception& e) {
    error = std::string("invalid JSON: ") + e.what();
    return std::nullopt;
  }
  if (!root.is_object()) {
    error = "the state must be a JSON object";
    return std::nullopt;
  }
  for (const auto& [key, value] : root.items()) {
    (void)value;
    if (key != "positions" && key != "velocities" && key != "parameters" && key != "t") {
      error = "unknown key \"" + key + "\" (expected positions, velocities, parameters, t)";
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
  if (!read_section(root, "positions", coordinates, true, state.positions, error) ||
      !read_section(root, "velocities", coordinates, true, state.velocities, error) ||
      !read_section(root, "parameters", parameters, false, state.parameters, error))
    return std::nullopt;
  if (root.contains("t")) {
    auto t = exact_from_json(root["t"]);
    if (!t) {
      error = "\"t\" must be a finite number or a string holding a decimal or a fraction";
      return std::nullopt;
    }
    state.time = *t;
  }
  return state;
}

}  // namespace impactgen
