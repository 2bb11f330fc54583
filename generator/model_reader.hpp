// @file model_reader.hpp: TOML model file -> parsed model (raw texts with source positions).
// Checks TOML syntax, keys and value types only; meaning is checked by model_checker.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "diagnostics.hpp"

namespace impactgen {

// A piece of text from the model file and the position of its first character.
struct LocatedText {
  std::string text;
  SourcePos pos;
};

// `key = value` in a table; value.text is an expression or a number literal as written.
struct ParsedEntry {
  LocatedText key;
  LocatedText value;
};

struct ParsedPoint {
  SourcePos pos;  // the [[point]] header
  std::optional<LocatedText> name;
  std::optional<LocatedText> mass;
  std::vector<LocatedText> coordinates;
  SourcePos coordinates_pos;
};

struct ParsedModel {
  std::optional<LocatedText> name;
  std::optional<LocatedText> description;
  std::vector<ParsedEntry> parameters;
  std::vector<ParsedPoint> points;
  std::vector<ParsedEntry> constraints;
  std::vector<ParsedEntry> contacts;
};

// parses TOML text; entries keep file order; errors go to diags (file name taken from diags)
std::optional<ParsedModel> read_model(const std::string& text, Diagnostics& diags);

}  // namespace impactgen
