// @file toml_value_reader.hpp (private to the model stage): what the readers of the [[point]] and
// [[body]] tables (point_body_reader.cpp) need from the model reader (model_reader.cpp): TOML
// values read with their file positions, and the error collector.
#pragma once

#include <optional>
#include <string>
#include <toml.hpp>
#include <utility>
#include <vector>

#include "impactgen/model/model_reader.hpp"

namespace impactgen::reader_detail {

// The entries of a TOML table as (key, value), in file order.
using TableEntries = std::vector<std::pair<std::string, const toml::value*>>;

// Values of the model file with positions, and errors; implemented by the model reader, which
// owns the text index and the diagnostics.
class ValueReader {
 public:
  virtual ~ValueReader() = default;
  // the position of a value's first character
  virtual SourcePos position(const toml::value& value) const = 0;
  // the position of `key` on the line of its value (the value's position when not found)
  virtual SourcePos key_position(const std::string& key, const toml::value& value) const = 0;
  // a table's entries in file order
  virtual TableEntries entries(const toml::value& table) const = 0;
  // a TOML string with the position of each of its bytes
  virtual LocatedText located_string(const toml::value& value) = 0;
  // a string-valued key, or an error at the value
  virtual std::optional<LocatedText> string_value(const std::string& key,
                                                  const toml::value& value) = 0;
  // a string holding an expression or (numbers_allowed) a number literal, or an error
  virtual std::optional<LocatedText> expression_value(const std::string& what,
                                                      const toml::value& value,
                                                      bool numbers_allowed) = 0;
  // reports an error
  virtual void error(SourcePos pos, const std::string& message) = 0;
};

// a human name of the TOML type of value ("an integer", "an array", ...)
const char* type_name(const toml::value& value);

// "; did you mean 'x'?" for the closest expected key within two edits, or ""
std::string suggestion(const std::string& key, const std::vector<std::string>& expected);

// The [[point]] array of tables into model.points: v1 points name their Cartesian coordinates,
// v2 points (`v2`: the model has a top-level 'coordinates') are placed by 'position'. The
// limit on the number of tables is checked by the caller.
void read_point_tables(ValueReader& reader, const toml::value& value, bool v2, ParsedModel& model);

// The [[body]] array of tables of a format v2 model into model.bodies.
void read_body_tables(ValueReader& reader, const toml::value& value, ParsedModel& model);

}  // namespace impactgen::reader_detail
