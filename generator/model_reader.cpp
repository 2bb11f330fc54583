// @file model_reader.cpp: TOML model file -> parsed model, with file:line:col diagnostics.
#include "model_reader.hpp"

#include <algorithm>
#include <sstream>
#include <toml.hpp>

namespace impactgen {
namespace {

using TomlValue = toml::value;

// position of the value's first character as toml11 reports it
SourcePos position_of(const TomlValue& value) {
  const auto loc = value.location();
  return {static_cast<std::uint32_t>(loc.line()), static_cast<std::uint32_t>(loc.column())};
}

// position of the first character inside a string literal (after the opening quotes)
SourcePos content_position_of(const TomlValue& value) {
  SourcePos pos = position_of(value);
  const auto loc = value.location();
  const std::string& line = loc.line_str();
  const std::size_t at = pos.column == 0 ? 0 : pos.column - 1;
  if (line.compare(at, 3, "\"\"\"") == 0 || line.compare(at, 3, "'''") == 0) {
    if (at + 3 >= line.size()) return {pos.line + 1, 1};  // the newline after """ is trimmed
    pos.column += 3;
  } else {
    pos.column += 1;
  }
  return pos;
}

// position of `key` on the line of its value, or the value's position when not found
SourcePos key_position_of(const std::string& key, const TomlValue& value) {
  const auto loc = value.location();
  const std::string& line = loc.line_str();
  std::size_t from = 0;
  while (true) {
    const std::size_t at = line.find(key, from);
    if (at == std::string::npos || at + 1 > loc.column()) break;
    std::size_t after = at + key.size();
    while (after < line.size() && (line[after] == ' ' || line[after] == '\t')) ++after;
    const bool starts_token = at == 0 || !(std::isalnum(static_cast<unsigned char>(line[at - 1])) ||
                                           line[at - 1] == '_');
    if (starts_token && after < line.size() && line[after] == '=')
      return {static_cast<std::uint32_t>(loc.line()), static_cast<std::uint32_t>(at + 1)};
    from = at + 1;
  }
  return position_of(value);
}

// table entries sorted by source position (toml11 tables are unordered)
std::vector<std::pair<std::string, const TomlValue*>> entries_in_file_order(
    const TomlValue& table) {
  std::vector<std::pair<std::string, const TomlValue*>> entries;
  for (const auto& [key, value] : table.as_table()) entries.emplace_back(key, &value);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    const SourcePos pa = position_of(*a.second), pb = position_of(*b.second);
    if (pa.line != pb.line) return pa.line < pb.line;
    if (pa.column != pb.column) return pa.column < pb.column;
    return a.first < b.first;
  });
  return entries;
}

// the literal text of a number value exactly as written (so 0.1 stays the decimal 0.1)
std::string number_literal_of(const TomlValue& value) {
  const auto loc = value.location();
  const std::size_t at = loc.column() - 1;
  std::string literal = loc.line_str().substr(at, loc.region());
  literal.erase(std::remove(literal.begin(), literal.end(), '_'), literal.end());
  return literal;
}

// a human name of the TOML type of value
const char* type_name(const TomlValue& value) {
  switch (value.type()) {
    case toml::value_t::boolean: return "a boolean";
    case toml::value_t::integer: return "an integer";
    case toml::value_t::floating: return "a number";
    case toml::value_t::string: return "a string";
    case toml::value_t::array: return "an array";
    case toml::value_t::table: return "a table";
    default: return "a date or time";
  }
}

class Reader {
 public:
  explicit Reader(Diagnostics& diags) : diags_(diags) {}

  // reads the whole document
  std::optional<ParsedModel> read(const std::string& text) {
    TomlValue root;
    try {
      std::istringstream stream(text);
      root = toml::parse(stream, diags_.file());
    } catch (const toml::exception& e) {
      report_syntax_error(e);
      return std::nullopt;
    } catch (const std::exception& e) {
      diags_.error({1, 1}, std::string("cannot read TOML: ") + e.what());
      return std::nullopt;
    }
    ParsedModel model;
    for (const auto& [key, value] : entries_in_file_order(root)) {
      if (key == "name") {
        model.name = string_value(key, *value);
      } else if (key == "description") {
        model.description = string_value(key, *value);
      } else if (key == "parameters") {
        model.parameters = entry_table(key, *value, /*numbers_allowed=*/true);
      } else if (key == "constraints") {
        model.constraints = entry_table(key, *value, /*numbers_allowed=*/false);
      } else if (key == "contacts") {
        model.contacts = entry_table(key, *value, /*numbers_allowed=*/false);
      } else if (key == "point") {
        read_points(*value, model);
      } else {
        diags_.error(key_position_of(key, *value),
                     "unknown key '" + key +
                         "' (expected name, description, parameters, point, constraints, "
                         "contacts)");
      }
    }
    if (!model.name) diags_.error({1, 1}, "missing key 'name' (the model's C++ identifier)");
    if (model.points.empty() && !diags_.has_errors())
      diags_.error({1, 1}, "the model has no [[point]]: at least one material point is needed");
    if (diags_.has_errors()) return std::nullopt;
    return model;
  }

 private:
  // turns toml11's multi-line message into one diagnostic line
  void report_syntax_error(const toml::exception& e) {
    std::string what = e.what();
    std::string first = what.substr(0, what.find('\n'));
    if (first.rfind("[error] ", 0) == 0) first = first.substr(8);
    if (first.rfind("toml::", 0) == 0) {
      const std::size_t colon = first.find(": ");
      if (colon != std::string::npos) first = first.substr(colon + 2);
    }
    const std::size_t hint = what.find("^--- ");
    if (hint != std::string::npos) {
      first += ": " + what.substr(hint + 5, what.find('\n', hint) - hint - 5);
    }
    const auto& loc = e.location();
    diags_.error({static_cast<std::uint32_t>(loc.line()), static_cast<std::uint32_t>(loc.column())},
                 "TOML syntax: " + first);
  }

  // a string-valued key, or an error
  std::optional<LocatedText> string_value(const std::string& key, const TomlValue& value) {
    if (!value.is_string()) {
      diags_.error(position_of(value),
                   "'" + key + "' must be a string, got " + type_name(value));
      return std::nullopt;
    }
    return LocatedText{value.as_string().str, content_position_of(value)};
  }

  // a string or number (number literal text kept exactly)
  std::optional<LocatedText> expression_value(const std::string& what, const TomlValue& value,
                                              bool numbers_allowed) {
    if (value.is_string()) return LocatedText{value.as_string().str, content_position_of(value)};
    if (numbers_allowed && (value.is_integer() || value.is_floating()))
      return LocatedText{number_literal_of(value), position_of(value)};
    diags_.error(position_of(value), what + " must be " +
                                         (numbers_allowed ? "a number or a string expression"
                                                          : "a string expression") +
                                         ", got " + type_name(value));
    return std::nullopt;
  }

  // [parameters], [constraints] or [contacts]: name = value entries
  std::vector<ParsedEntry> entry_table(const std::string& table_key, const TomlValue& table,
                                       bool numbers_allowed) {
    std::vector<ParsedEntry> entries;
    if (!table.is_table()) {
      diags_.error(position_of(table), "'" + table_key + "' must be a table, got " +
                                           type_name(table));
      return entries;
    }
    for (const auto& [key, value] : entries_in_file_order(table)) {
      auto text = expression_value(table_key + " '" + key + "'", *value, numbers_allowed);
      if (text) entries.push_back({LocatedText{key, key_position_of(key, *value)}, *text});
    }
    return entries;
  }

  // the [[point]] array of tables
  void read_points(const TomlValue& value, ParsedModel& model) {
    if (!value.is_array()) {
      diags_.error(position_of(value), "'point' must be an array of tables ([[point]]), got " +
                                           std::string(type_name(value)));
      return;
    }
    for (const TomlValue& item : value.as_array()) {
      if (!item.is_table()) {
        diags_.error(position_of(item), "each point must be a table");
        continue;
      }
      ParsedPoint point;
      point.pos = position_of(item);
      for (const auto& [key, field] : entries_in_file_order(item)) {
        if (key == "name") {
          point.name = string_value(key, *field);
        } else if (key == "mass") {
          point.mass = expression_value("point 'mass'", *field, /*numbers_allowed=*/true);
        } else if (key == "coordinates") {
          point.coordinates_pos = position_of(*field);
          read_coordinates(*field, point);
        } else {
          diags_.error(key_position_of(key, *field),
                       "unknown key '" + key + "' in [[point]] (expected name, mass, coordinates)");
        }
      }
      if (!point.name) diags_.error(point.pos, "[[point]] is missing key 'name'");
      if (!point.mass) diags_.error(point.pos, "[[point]] is missing key 'mass'");
      if (!item.as_table().count("coordinates"))
        diags_.error(point.pos, "[[point]] is missing key 'coordinates'");
      model.points.push_back(std::move(point));
    }
  }

  // coordinates = ["x", "y"]
  void read_coordinates(const TomlValue& field, ParsedPoint& point) {
    if (!field.is_array()) {
      diags_.error(position_of(field), "'coordinates' must be an array of 1 to 3 names, got " +
                                           std::string(type_name(field)));
      return;
    }
    for (const TomlValue& name : field.as_array()) {
      if (!name.is_string()) {
        diags_.error(position_of(name),
                     "a coordinate name must be a string, got " + std::string(type_name(name)));
        continue;
      }
      point.coordinates.push_back({name.as_string().str, content_position_of(name)});
    }
  }

  Diagnostics& diags_;
};

}  // namespace

std::optional<ParsedModel> read_model(const std::string& text, Diagnostics& diags) {
  return Reader(diags).read(text);
}

}  // namespace impactgen
