// @file point_body_reader.cpp: the [[point]] and [[body]] tables of a model file -> ParsedPoint
// and ParsedBody, with file:line:col diagnostics for every key and value that is wrong.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "toml_value_reader.hpp"

namespace impactgen::reader_detail {
namespace {

// the positions of the keys of one [[body]] that decide its orientation, for the checks
// between them
struct BodyKeyPlaces {
  std::optional<SourcePos> angle;     // the 'angle' key
  std::optional<SourcePos> rotation;  // the 'rotation' key
  bool rotation_last = false;         // 'rotation' comes after 'angle' in the file
  std::size_t position_count = 0;     // the entries of the 'position' array as written
};

// Checks that value is a non-empty array of tables ([[key]]); false (after an error) when it is
// not an array. `empty_hint` ends the message for an empty array.
bool is_table_array(ValueReader& reader, const toml::value& value, const std::string& key,
                    const std::string& empty_hint) {
  if (!value.is_array()) {
    reader.error(reader.position(value), "'" + key + "' must be an array of tables ([[" + key +
                                             "]]), got " + type_name(value));
    return false;
  }
  if (value.as_array().empty())
    reader.error(reader.position(value), "'" + key + "' is empty: " + empty_hint);
  return true;
}

// coordinates = ["x", "y"] of a format v1 point
void read_coordinates(ValueReader& reader, const toml::value& field, ParsedPoint& point) {
  if (!field.is_array()) {
    reader.error(reader.position(field), "'coordinates' must be an array of 1 to 3 names, got " +
                                             std::string(type_name(field)));
    return;
  }
  for (const toml::value& name : field.as_array()) {
    if (!name.is_string()) {
      reader.error(reader.position(name),
                   "a coordinate name must be a string, got " + std::string(type_name(name)));
      continue;
    }
    point.coordinates.push_back(reader.located_string(name));
  }
}

// The entries of an array of expressions (numbers or strings) into out; false (after an error
// saying `expected`, e.g. "an array of 1 to 3 expressions") when value is not an array.
bool read_expression_array(ValueReader& reader, const std::string& key, const toml::value& value,
                           const std::string& expected, std::vector<LocatedText>& out) {
  if (!value.is_array()) {
    reader.error(reader.position(value),
                 "'" + key + "' must be " + expected + ", got " + type_name(value));
    return false;
  }
  for (const toml::value& item : value.as_array()) {
    auto text =
        reader.expression_value("an entry of '" + key + "'", item, /*numbers_allowed=*/true);
    if (text) out.push_back(std::move(*text));
  }
  return true;
}

// position = [...] of a format v2 point: 1 to 3 expressions in the coordinates
void read_point_position(ValueReader& reader, const toml::value& field, ParsedPoint& point) {
  point.position_pos = reader.position(field);
  if (!read_expression_array(reader, "position", field, "an array of 1 to 3 expressions",
                             point.position))
    return;
  const std::size_t count = field.as_array().size();
  if (count == 0 || count > 3)
    reader.error(point.position_pos,
                 "'position' of a point must have 1 to 3 entries, got " + std::to_string(count));
}

// One [[point]] table: name, mass and (v1) coordinates or (v2) position.
ParsedPoint read_point(ValueReader& reader, const toml::value& item, bool v2) {
  ParsedPoint point;
  point.pos = reader.position(item);
  for (const auto& [key, field] : reader.entries(item)) {
    if (key == "name") {
      point.name = reader.string_value(key, *field);
    } else if (key == "mass") {
      point.mass = reader.expression_value("'mass'", *field, /*numbers_allowed=*/true);
    } else if (key == "coordinates" && v2) {
      reader.error(reader.key_position(key, *field),
                   "in format v2 (top-level 'coordinates') a point is placed by 'position', not "
                   "'coordinates'");
    } else if (key == "coordinates") {
      point.coordinates_pos = reader.position(*field);
      read_coordinates(reader, *field, point);
    } else if (key == "position" && v2) {
      read_point_position(reader, *field, point);
    } else if (key == "position") {
      reader.error(reader.key_position(key, *field),
                   "'position' needs format v2: list the generalized coordinates in a top-level "
                   "'coordinates' key (a point of format v1 names its own 'coordinates')");
    } else {
      const std::string placement = v2 ? "position" : "coordinates";
      reader.error(reader.key_position(key, *field),
                   "unknown key '" + key + "' in [[point]] (expected name, mass, " + placement +
                       ")" + suggestion(key, {"name", "mass", placement}));
    }
  }
  const auto& keys = item.as_table();
  for (const char* key : {"name", "mass"})
    if (!keys.count(key))
      reader.error(point.pos, std::string("[[point]] is missing key '") + key + "'");
  // a point placed by the other format's key has its error already
  const std::string placement = v2 ? "position" : "coordinates";
  if (!keys.count(placement) && !keys.count(v2 ? "coordinates" : "position"))
    reader.error(point.pos, "[[point]] is missing key '" + placement + "'");
  return point;
}

// The message for an inertia of none of the accepted shapes; `got` says what it is.
std::string inertia_shape_message(const std::string& got) {
  return "'inertia' must be one moment (a number or an expression: a planar body), 3 principal "
         "moments [\"Ixx\", \"Iyy\", \"Izz\"] or a 3x3 array of 3 rows of 3 (a spatial body), "
         "got " +
         got;
}

// The rows of inertia = [[...], [...], [...]] (a 3x3 array) into body.inertia, row by row.
void read_inertia_matrix(ValueReader& reader, const toml::value& field, ParsedBody& body) {
  body.inertia_shape = InertiaShape::matrix;
  for (const toml::value& row : field.as_array()) {
    if (!row.is_array() || row.as_array().size() != 3) {
      const std::string got =
          row.is_array() ? "an array of " + std::to_string(row.as_array().size()) + " entries"
                         : std::string(type_name(row));
      reader.error(reader.position(row),
                   "a row of the 3x3 'inertia' must be an array of 3 entries, got " + got);
      continue;
    }
    for (const toml::value& entry : row.as_array()) {
      auto text = reader.expression_value("an entry of 'inertia'", entry, /*numbers_allowed=*/true);
      if (text) body.inertia.push_back(std::move(*text));
    }
  }
}

// inertia = "I" (scalar), ["Ixx", "Iyy", "Izz"] (principal) or a 3x3 array (matrix)
void read_inertia(ValueReader& reader, const toml::value& field, ParsedBody& body) {
  body.inertia_pos = reader.position(field);
  if (field.is_string() || field.is_integer() || field.is_floating()) {
    body.inertia_shape = InertiaShape::scalar;
    auto text = reader.expression_value("'inertia'", field, /*numbers_allowed=*/true);
    if (text) body.inertia.push_back(std::move(*text));
    return;
  }
  if (!field.is_array() || field.as_array().size() != 3) {
    const std::string got =
        field.is_array() ? "an array of " + std::to_string(field.as_array().size()) + " entries"
                         : std::string(type_name(field));
    reader.error(body.inertia_pos, inertia_shape_message(got));
    return;
  }
  if (field.as_array().front().is_array()) {
    read_inertia_matrix(reader, field, body);
    return;
  }
  body.inertia_shape = InertiaShape::principal;
  for (const toml::value& entry : field.as_array()) {
    auto text = reader.expression_value("an entry of 'inertia'", entry, /*numbers_allowed=*/true);
    if (text) body.inertia.push_back(std::move(*text));
  }
}

// Checks the form "x:angle" (axis x, y or z, then an expression) of one rotation, each error at
// its place in the string.
void check_rotation_text(ValueReader& reader, const LocatedText& rotation) {
  const std::size_t colon = rotation.text.find(':');
  if (colon == std::string::npos) {
    reader.error(position_in(rotation, 0),
                 "a rotation must be written \"axis:angle\" with axis x, y or z (e.g. \"z:yaw\")");
    return;
  }
  const std::string axis = rotation.text.substr(0, colon);
  if (axis != "x" && axis != "y" && axis != "z")
    reader.error(position_in(rotation, 0), "rotation axis must be x, y or z, got '" + axis + "'");
  if (rotation.text.find_first_not_of(" \t", colon + 1) == std::string::npos)
    reader.error(position_in(rotation, colon + 1),
                 "a rotation needs an angle after its axis (e.g. \"z:yaw\")");
}

// rotation = ["z:yaw", "y:pitch", "x:roll"]: the texts kept as written
void read_rotation(ValueReader& reader, const toml::value& field, ParsedBody& body) {
  body.rotation_pos = reader.position(field);
  if (!field.is_array()) {
    reader.error(body.rotation_pos,
                 "'rotation' must be an array of \"axis:angle\" strings (axis x, y or z), got " +
                     std::string(type_name(field)));
    return;
  }
  if (field.as_array().empty())
    reader.error(body.rotation_pos,
                 "'rotation' is empty: give at least one \"axis:angle\" (e.g. [\"z:yaw\"])");
  for (const toml::value& item : field.as_array()) {
    if (!item.is_string()) {
      reader.error(reader.position(item),
                   "a rotation must be a string \"axis:angle\" (e.g. \"z:yaw\"), got " +
                       std::string(type_name(item)));
      continue;
    }
    LocatedText text = reader.located_string(item);
    check_rotation_text(reader, text);
    body.rotation.push_back(std::move(text));
  }
}

// why a planar orientation ('angle') does not fit the body, or "" when it does
std::string planar_misfit(const ParsedBody& body, std::size_t position_count) {
  if (position_count == 3) return "this body has 3 position entries";
  if (body.inertia_shape == InertiaShape::principal) return "its inertia is 3 principal moments";
  if (body.inertia_shape == InertiaShape::matrix) return "its inertia is a 3x3 array";
  return "";
}

// why a spatial orientation ('rotation') does not fit the body, or "" when it does
std::string spatial_misfit(const ParsedBody& body, std::size_t position_count) {
  if (position_count == 2) return "this body has 2 position entries";
  if (body.inertia_shape == InertiaShape::scalar) return "its inertia is one moment";
  return "";
}

// Exactly one of 'angle' and 'rotation', and of the kind the position and inertia say.
void check_orientation(ValueReader& reader, const ParsedBody& body, const BodyKeyPlaces& places) {
  if (places.angle.has_value() == places.rotation.has_value()) {
    const SourcePos pos = !places.angle          ? body.pos
                          : places.rotation_last ? *places.rotation
                                                 : *places.angle;
    reader.error(pos,
                 "a body needs exactly one orientation: 'angle' (planar) or 'rotation' (spatial)");
    return;
  }
  if (places.angle) {
    const std::string misfit = planar_misfit(body, places.position_count);
    if (!misfit.empty())
      reader.error(*places.angle,
                   "an orientation key of the wrong kind: 'angle' orients a planar body (2 "
                   "position entries, one moment of inertia), but " +
                       misfit);
    return;
  }
  const std::string misfit = spatial_misfit(body, places.position_count);
  if (!misfit.empty())
    reader.error(*places.rotation,
                 "an orientation key of the wrong kind: 'rotation' orients a spatial body (3 "
                 "position entries, 3 principal moments or a 3x3 inertia), but " +
                     misfit);
}

// position = [...] of a body: its centre of mass, 2 (planar) or 3 (spatial) expressions
void read_body_position(ValueReader& reader, const toml::value& field, ParsedBody& body,
                        BodyKeyPlaces& places) {
  body.position_pos = reader.position(field);
  if (!read_expression_array(reader, "position", field, "an array of 2 or 3 expressions",
                             body.position))
    return;
  const std::size_t count = field.as_array().size();
  if (count == 2 || count == 3) {
    places.position_count = count;
    return;
  }
  reader.error(body.position_pos,
               "'position' of a body must have 2 entries (planar) or 3 (spatial), got " +
                   std::to_string(count));
}

// One [[body]] table: name, mass, inertia, position and one orientation key.
ParsedBody read_body(ValueReader& reader, const toml::value& item) {
  ParsedBody body;
  body.pos = reader.position(item);
  BodyKeyPlaces places;
  for (const auto& [key, field] : reader.entries(item)) {
    if (key == "name") {
      body.name = reader.string_value(key, *field);
    } else if (key == "mass") {
      body.mass = reader.expression_value("'mass'", *field, /*numbers_allowed=*/true);
    } else if (key == "inertia") {
      read_inertia(reader, *field, body);
    } else if (key == "position") {
      read_body_position(reader, *field, body, places);
    } else if (key == "angle") {
      places.angle = reader.key_position(key, *field);
      body.angle = reader.expression_value("'angle'", *field, /*numbers_allowed=*/true);
    } else if (key == "rotation") {
      places.rotation = reader.key_position(key, *field);
      places.rotation_last = places.angle.has_value();
      read_rotation(reader, *field, body);
    } else {
      reader.error(
          reader.key_position(key, *field),
          "unknown key '" + key +
              "' in [[body]] (expected name, mass, inertia, position, angle, rotation)" +
              suggestion(key, {"name", "mass", "inertia", "position", "angle", "rotation"}));
    }
  }
  for (const char* key : {"name", "mass", "inertia", "position"})
    if (!item.as_table().count(key))
      reader.error(body.pos, std::string("[[body]] is missing key '") + key + "'");
  check_orientation(reader, body, places);
  return body;
}

}  // namespace

void read_point_tables(ValueReader& reader, const toml::value& value, bool v2, ParsedModel& model) {
  const std::string empty_hint = v2 ? "give at least one [[point]] or leave 'point' out"
                                    : "at least one material point ([[point]]) is needed";
  if (!is_table_array(reader, value, "point", empty_hint)) return;
  for (const toml::value& item : value.as_array()) {
    if (!item.is_table()) {
      reader.error(reader.position(item),
                   "each point must be a table ([[point]]), got " + std::string(type_name(item)));
      continue;
    }
    model.points.push_back(read_point(reader, item, v2));
  }
}

void read_body_tables(ValueReader& reader, const toml::value& value, ParsedModel& model) {
  if (!is_table_array(reader, value, "body", "give at least one [[body]] or leave 'body' out"))
    return;
  for (const toml::value& item : value.as_array()) {
    if (!item.is_table()) {
      reader.error(reader.position(item),
                   "each body must be a table ([[body]]), got " + std::string(type_name(item)));
      continue;
    }
    model.bodies.push_back(read_body(reader, item));
  }
}

}  // namespace impactgen::reader_detail
