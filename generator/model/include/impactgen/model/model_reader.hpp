// @file model_reader.hpp: TOML model file -> parsed model (raw texts with source positions).
// Checks TOML syntax, keys and value types only; meaning is checked by model_checker.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "impactgen/model/diagnostics.hpp"

namespace impactgen {

// A piece of text from the model file and the position of its first character.
struct LocatedText {
  std::string text;
  SourcePos pos;
  // Position in the file of every byte of `text`, plus one entry for the end of the text (the
  // closing quote), when text comes from a TOML string: escapes such as \t and the trimmed
  // newlines of multi-line strings make the text differ from the file. Empty when `text` is
  // laid out in the file exactly as written from `pos` on (e.g. a number literal).
  std::vector<SourcePos> byte_pos;
};

// The file position of byte `offset` of t.text (offset == t.text.size() is the end of the text).
// Without byte_pos, columns count bytes from t.pos and a '\n' starts a new line at column 1.
SourcePos position_in(const LocatedText& t, std::size_t offset);

// `key = value` in a table; value.text is an expression or a number literal as written.
struct ParsedEntry {
  LocatedText key;
  LocatedText value;
  std::optional<LocatedText> restitution;  // contacts written { phi = ..., restitution = ... }
};

// `name = ["contact_a", "contact_b"]` in [impacts]
struct ParsedImpactSet {
  LocatedText name;
  std::vector<LocatedText> contacts;
  SourcePos pos;  // the '[' of the list
};

struct ParsedPoint {
  SourcePos pos;  // the [[point]] header
  std::optional<LocatedText> name;
  std::optional<LocatedText> mass;
  std::vector<LocatedText> coordinates;  // format v1: its Cartesian coordinates' names
  SourcePos coordinates_pos;             // the '[' of the coordinates array (0:0 when absent)
  std::vector<LocatedText> position;     // format v2: 1 to 3 expressions in the coordinates
  SourcePos position_pos;                // the '[' of the position array (0:0 when absent)
};

// How a body's inertia was written.
enum class InertiaShape {
  absent,
  scalar,     // inertia = "I": a planar body's moment about its centre of mass
  principal,  // inertia = ["Ixx", "Iyy", "Izz"]: principal moments in body axes
  matrix,     // inertia = [[...], [...], [...]]: the 3x3 tensor in body axes, row by row
};

// [[body]] of a format v2 model: a rigid body placed by expressions in the coordinates.
struct ParsedBody {
  SourcePos pos;  // the [[body]] header
  std::optional<LocatedText> name;
  std::optional<LocatedText> mass;
  InertiaShape inertia_shape = InertiaShape::absent;
  std::vector<LocatedText> inertia;   // 1, 3 or 9 entries (row-major) as inertia_shape says
  SourcePos inertia_pos;              // the value of 'inertia' (0:0 when absent)
  std::vector<LocatedText> position;  // centre of mass: 2 entries (planar) or 3 (spatial)
  SourcePos position_pos;             // the '[' of the position array (0:0 when absent)
  std::optional<LocatedText> angle;   // planar orientation
  std::vector<LocatedText> rotation;  // spatial orientation: "axis:angle" texts, as written
  SourcePos rotation_pos;             // the '[' of the rotation array (0:0 when absent)
};

struct ParsedModel {
  std::optional<LocatedText> name;
  std::optional<LocatedText> description;
  // format v2: the generalized coordinates (present, even empty, = v2)
  std::optional<std::vector<LocatedText>> coordinates;
  SourcePos coordinates_pos;  // the '[' of the top-level coordinates array
  std::vector<ParsedEntry> parameters;
  // the parameters whose value --freeze NAME=VALUE set (apply_frozen_values), so that an error
  // the value causes says so
  std::vector<std::string> frozen_parameters;
  std::vector<ParsedPoint> points;
  std::vector<ParsedBody> bodies;  // format v2 only
  std::vector<ParsedEntry> constraints;
  std::vector<ParsedEntry> contacts;
  SourcePos contacts_pos;  // the [contacts] header (0:0 when there is no such table)
  std::vector<ParsedEntry> velocity_constraints;
  std::vector<ParsedImpactSet> impacts;
};

// parses TOML text; entries keep file order; errors go to diags (file name taken from diags).
// Returns nullopt when any error was found (all of the reader's errors are collected first).
std::optional<ParsedModel> read_model(const std::string& text, Diagnostics& diags);

}  // namespace impactgen
