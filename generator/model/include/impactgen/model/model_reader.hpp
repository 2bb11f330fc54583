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
  std::vector<LocatedText> coordinates;
  SourcePos coordinates_pos;  // the '[' of the coordinates array (0:0 when absent)
};

struct ParsedModel {
  std::optional<LocatedText> name;
  std::optional<LocatedText> description;
  std::vector<ParsedEntry> parameters;
  std::vector<ParsedPoint> points;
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
