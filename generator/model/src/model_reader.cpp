// @file model_reader.cpp: TOML model file -> parsed model, with file:line:col diagnostics.
//
// About 700 lines on purpose: the Reader reads every table into the ParsedModel and reports
// every way a value can be wrong, where it is; its members share the diagnostics and the text
// index, and the position helpers above it need toml11 (private to this stage). The pre-scan
// of the text (toml_shape_scan), the decoding of string literals (model_source_text) and the
// [[point]] and [[body]] tables (point_body_reader, through the ValueReader interface of
// toml_value_reader.hpp, which the Reader implements) are apart.
#include "impactgen/model/model_reader.hpp"

#include <cln/integer.h>
#include <cln/integer_io.h>

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <toml.hpp>

#include "impactgen/model/model_source_text.hpp"
#include "impactgen/model/toml_shape_scan.hpp"
#include "impactgen/support/input_limits.hpp"
#include "impactgen/support/utf8.hpp"
#include "toml_value_reader.hpp"

namespace impactgen {
namespace reader_detail {

// a human name of the TOML type of value
const char* type_name(const toml::value& value) {
  switch (value.type()) {
    case toml::value_t::boolean:
      return "a boolean";
    case toml::value_t::integer:
      return "an integer";
    case toml::value_t::floating:
      return "a floating-point number";
    case toml::value_t::string:
      return "a string";
    case toml::value_t::array:
      return "an array";
    case toml::value_t::table:
      return "a table";
    default:
      return "a date or time";
  }
}

namespace {

// Levenshtein distance, for "did you mean" hints on unknown keys
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

// "; did you mean 'x'?" for the closest expected key within two edits, or ""
std::string suggestion(const std::string& key, const std::vector<std::string>& expected) {
  std::string best;
  std::size_t best_distance = 3;
  for (const std::string& candidate : expected) {
    const std::size_t d = edit_distance(key, candidate);
    if (d < best_distance) best_distance = d, best = candidate;
  }
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

}  // namespace reader_detail

namespace {

using reader_detail::suggestion;
using reader_detail::type_name;

// two hexadecimal digits of a byte, for messages about bytes that are not text
std::string hex_byte(char c) {
  static const char digits[] = "0123456789abcdef";
  const auto byte = static_cast<unsigned char>(c);
  return {digits[byte >> 4], digits[byte & 15]};
}

using TomlValue = toml::value;

// Line starts of the model text: a byte offset to a 1-based line and column in O(log lines)
// (toml11's own locations count the lines from the start of the file on every call).
class TextIndex {
 public:
  explicit TextIndex(const std::string& text) : text_(text) {
    line_start_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') line_start_.push_back(i + 1);
  }
  // the line and column of a byte offset
  SourcePos at(std::size_t offset) const {
    const auto next = std::upper_bound(line_start_.begin(), line_start_.end(), offset);
    const std::size_t line = static_cast<std::size_t>(next - line_start_.begin());
    return {static_cast<std::uint32_t>(line),
            static_cast<std::uint32_t>(offset - line_start_[line - 1] + 1)};
  }
  // the whole line holding a byte offset, without its newline
  std::string line_at(std::size_t offset) const {
    const std::size_t start = line_start_[at(offset).line - 1];
    const std::size_t end = text_.find('\n', start);
    return text_.substr(start, end == std::string::npos ? end : end - start);
  }
  // the text of a value (its region in the file): offset and size, false when toml11 kept none
  static bool region_of(const TomlValue& value, std::size_t& offset, std::size_t& size) {
    const auto* region = dynamic_cast<const toml::detail::region*>(toml::detail::get_region(value));
    if (region == nullptr || !region->is_ok()) return false;
    offset = static_cast<std::size_t>(region->first() - region->begin());
    size = region->size();
    return true;
  }

 private:
  const std::string& text_;
  std::vector<std::size_t> line_start_;
};

// position of the value's first character as toml11 reports it
SourcePos position_of(const TextIndex& index, const TomlValue& value) {
  std::size_t offset = 0, size = 0;
  if (TextIndex::region_of(value, offset, size)) return index.at(offset);
  const auto loc = value.location();
  return {static_cast<std::uint32_t>(loc.line()), static_cast<std::uint32_t>(loc.column())};
}

// true for the characters of a TOML bare key
bool is_bare_key_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
}

// the 1-based column of `key` in `line` (bare, "quoted" or 'quoted', followed by '=', '.' or
// ']') nearest before byte `limit`, or 0 when it is not found there
std::uint32_t key_column_in(const std::string& line, const std::string& key, std::size_t limit) {
  const std::string forms[] = {key, "\"" + key + "\"", "'" + key + "'"};
  std::size_t best = std::string::npos;  // the last match: the key just before its value
  for (const std::string& form : forms) {
    if (form.empty()) continue;
    for (std::size_t at = line.find(form); at != std::string::npos && at < limit;
         at = line.find(form, at + 1)) {
      if (at > 0 && std::string(" \t[.{,").find(line[at - 1]) == std::string::npos) continue;
      std::size_t after = at + form.size();
      if (form == key && after < line.size() && is_bare_key_char(line[after])) continue;
      while (after < line.size() && (line[after] == ' ' || line[after] == '\t')) ++after;
      if (after < line.size() && (line[after] == '=' || line[after] == '.' || line[after] == ']')) {
        best = best == std::string::npos ? at : std::max(best, at);
      }
    }
  }
  return best == std::string::npos ? 0 : static_cast<std::uint32_t>(best + 1);
}

// the 1-based column of `key` on the line of `value`, or 0 when it is not found there
std::uint32_t key_column_on_line(const TextIndex& index, const std::string& key,
                                 const TomlValue& value) {
  std::size_t offset = 0, size = 0;
  if (!TextIndex::region_of(value, offset, size)) return 0;
  const std::string line = index.line_at(offset);
  // a key comes before its value, except for tables, whose location is their [header]
  return key_column_in(line, key, value.is_table() ? line.size() : index.at(offset).column - 1);
}

// position of `key` on the line of its value, or the value's position when not found
SourcePos key_position_of(const TextIndex& index, const std::string& key, const TomlValue& value) {
  const std::uint32_t column = key_column_on_line(index, key, value);
  const SourcePos pos = position_of(index, value);
  if (column == 0) return pos;
  return {pos.line, column};
}

// table entries sorted by source position (toml11 tables are unordered)
std::vector<std::pair<std::string, const TomlValue*>> entries_in_file_order(
    const TextIndex& index, const TomlValue& table) {
  struct Entry {
    SourcePos pos;
    std::pair<std::string, const TomlValue*> item;
  };
  std::vector<Entry> entries;  // each position computed once
  for (const auto& [key, value] : table.as_table())
    entries.push_back({position_of(index, value), {key, &value}});
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    if (a.pos.line != b.pos.line) return a.pos.line < b.pos.line;
    if (a.pos.column != b.pos.column) return a.pos.column < b.pos.column;
    return a.item.first < b.item.first;
  });
  std::vector<std::pair<std::string, const TomlValue*>> out;
  out.reserve(entries.size());
  for (Entry& e : entries) out.push_back(std::move(e.item));
  return out;
}

// One "^--- hint" annotation of a toml11 error message: the position it points at and its text.
struct TomlMarker {
  SourcePos pos;
  std::string hint;
};

// the annotations of a toml11 error message, in order
std::vector<TomlMarker> toml_markers(const std::string& what) {
  std::vector<TomlMarker> markers;
  std::uint32_t source_line = 0;
  std::istringstream lines(what);
  std::string l;
  while (std::getline(lines, l)) {
    const std::size_t first = l.find_first_not_of(' ');
    if (first == std::string::npos) continue;
    if (std::isdigit(static_cast<unsigned char>(l[first]))) {  // " 12 | source text"
      std::size_t end = first;
      while (end < l.size() && std::isdigit(static_cast<unsigned char>(l[end]))) ++end;
      if (l.compare(end, 2, " |") == 0)
        source_line = static_cast<std::uint32_t>(std::stoul(l.substr(first, end - first)));
      continue;
    }
    if (l[first] != '|' || source_line == 0) continue;  // "    |      ^--- hint"
    const std::size_t mark = l.find_first_not_of(' ', first + 1);
    if (mark == std::string::npos || (l[mark] != '^' && l[mark] != '~') || mark < first + 2)
      continue;
    std::size_t text = mark;
    while (text < l.size() && (l[text] == '^' || l[text] == '~' || l[text] == '-')) ++text;
    std::string hint = l.substr(std::min(text, l.size()));
    hint.erase(0, hint.find_first_not_of(' '));
    while (!hint.empty() && (hint.back() == ' ' || hint.back() == '.')) hint.pop_back();
    markers.push_back({{source_line, static_cast<std::uint32_t>(mark - first - 1)}, hint});
  }
  return markers;
}

class Reader : public reader_detail::ValueReader {
 public:
  Reader(const std::string& text, Diagnostics& diags)
      : text_(text), source_(text), index_(text), diags_(diags) {}

  // reads the whole document
  std::optional<ParsedModel> read() {
    std::optional<TomlValue> root = parse_document();
    if (!root) return std::nullopt;
    ParsedModel model;
    const bool v2 = root->as_table().count("coordinates") > 0;
    for (const auto& [key, value] : entries_in_file_order(index_, *root)) {
      if (key == "point" || key == "body")
        read_mass_tables(key, *value, *root, v2, model);
      else
        read_top_level_key(key, *value, v2, model);
    }
    check_counts(model);
    report_missing_top_level_keys(*root, v2);
    if (diags_.has_errors()) return std::nullopt;
    return model;
  }

  // ValueReader: the position of a value's first character
  SourcePos position(const TomlValue& value) const override { return position_of(index_, value); }

  // ValueReader: the position of a key on the line of its value
  SourcePos key_position(const std::string& key, const TomlValue& value) const override {
    return key_position_of(index_, key, value);
  }

  // ValueReader: a table's entries in file order
  reader_detail::TableEntries entries(const TomlValue& table) const override {
    return entries_in_file_order(index_, table);
  }

  // ValueReader: reports an error
  void error(SourcePos pos, const std::string& message) override { diags_.error(pos, message); }

 private:
  // The checks before toml11 (size, UTF-8, shape), then the TOML parse; nullopt after an error.
  std::optional<TomlValue> parse_document() {
    if (text_.size() > limits::kMaxModelFileBytes) {
      diags_.error({1, 1}, "the model file has " + std::to_string(text_.size()) +
                               " bytes, more than the limit of " +
                               std::to_string(limits::kMaxModelFileBytes) +
                               " (kMaxModelFileBytes, see Limits in docs/model-format.md); a "
                               "model needs a few kilobytes");
      return std::nullopt;
    }
    // TOML is UTF-8, and toml11 reads past its buffer on some invalid bytes (in literal strings)
    if (const std::size_t bad = first_invalid_utf8(text_); bad != std::string::npos) {
      const std::string byte = hex_byte(text_[bad]);
      diags_.error(index_.at(bad),
                   "the model file is not UTF-8 text (a TOML file must be): the byte 0x" + byte +
                       " here starts no UTF-8 character; save the file as UTF-8");
      return std::nullopt;
    }
    const ShapeExcess excess = too_large_shape(text_);
    if (excess.kind != ShapeExcess::Kind::none) {
      diags_.error(index_.at(excess.offset), shape_message(excess.kind));
      return std::nullopt;
    }
    try {
      std::istringstream stream(text_);
      return toml::parse(stream, diags_.file());
    } catch (const toml::exception& e) {
      report_syntax_error(e);
    } catch (const std::exception& e) {
      diags_.error({1, 1}, std::string("TOML syntax: ") + e.what());
    }
    return std::nullopt;
  }

  // One top-level key other than point and body.
  void read_top_level_key(const std::string& key, const TomlValue& value, bool v2,
                          ParsedModel& model) {
    if (key == "name") {
      model.name = string_value(key, value);
    } else if (key == "description") {
      model.description = string_value(key, value);
    } else if (key == "coordinates") {
      read_model_coordinates(value, model);
    } else if (key == "parameters") {
      model.parameters = entry_table("parameter", key, value, /*numbers_allowed=*/true);
    } else if (key == "constraints") {
      model.constraints = entry_table("constraint", key, value, /*numbers_allowed=*/false);
    } else if (key == "contacts") {
      model.contacts = contact_table(key, value);
      model.contacts_pos = position_of(index_, value);
    } else if (key == "velocity_constraints") {
      model.velocity_constraints =
          entry_table("velocity constraint", key, value, /*numbers_allowed=*/false);
    } else if (key == "impacts") {
      model.impacts = impact_table(key, value);
    } else {
      static const std::vector<std::string> expected = {
          "name", "description", "coordinates", "parameters",           "point",
          "body", "constraints", "contacts",    "velocity_constraints", "impacts"};
      // a format v1 model lists the keys of v1 (its messages predate v2)
      const std::string listed =
          v2 ? "name, description, coordinates, parameters, point, body, constraints, contacts, "
               "velocity_constraints, impacts"
             : "name, description, parameters, point, constraints, contacts, "
               "velocity_constraints, impacts";
      diags_.error(
          key_position_of(index_, key, value),
          "unknown key '" + key + "' (expected " + listed + ")" + suggestion(key, expected));
    }
  }

  // [[point]] or [[body]] (format v2 only), unless the model has more of them than the limit
  void read_mass_tables(const std::string& key, const TomlValue& value, const TomlValue& root,
                        bool v2, ParsedModel& model) {
    if (!mass_tables_fit_) mass_tables_fit_ = mass_tables_within_limit(root, v2);
    if (!*mass_tables_fit_) return;
    if (key == "point") {
      reader_detail::read_point_tables(*this, value, v2, model);
    } else if (v2) {
      reader_detail::read_body_tables(*this, value, model);
    } else {
      diags_.error(key_position_of(index_, key, value),
                   "[[body]] needs format v2: list the generalized coordinates in a top-level "
                   "'coordinates' key");
    }
  }

  // The limit on the [[point]] tables (v1) or on the [[point]] and [[body]] tables together
  // (v2), refused at the first table beyond it; false when there are too many.
  bool mass_tables_within_limit(const TomlValue& root, bool v2) {
    const auto& table = root.as_table();
    const auto points = table.find("point");
    if (!v2) {
      if (points == table.end() || !points->second.is_array() ||
          points->second.as_array().size() <= limits::kMaxPoints)
        return true;
      const auto& items = points->second.as_array();
      diags_.error(position_of(index_, items[limits::kMaxPoints]),
                   "the model has " + std::to_string(items.size()) +
                       " points, more than the limit of " + std::to_string(limits::kMaxPoints) +
                       " (kMaxPoints, see Limits in docs/model-format.md)");
      return false;
    }
    std::vector<SourcePos> tables;
    for (const auto& found : {points, table.find("body")})
      if (found != table.end() && found->second.is_array())
        for (const TomlValue& item : found->second.as_array())
          tables.push_back(position_of(index_, item));
    if (tables.size() <= limits::kMaxPoints) return true;
    std::sort(tables.begin(), tables.end(), [](SourcePos a, SourcePos b) {
      return a.line != b.line ? a.line < b.line : a.column < b.column;
    });
    check_count(tables, limits::kMaxPoints, "points and bodies", "kMaxPoints");
    return false;
  }

  // coordinates = ["q1", "q2"] at the top level: the generalized coordinates of format v2
  void read_model_coordinates(const TomlValue& value, ParsedModel& model) {
    model.coordinates_pos = position_of(index_, value);
    model.coordinates.emplace();
    if (!value.is_array()) {
      diags_.error(model.coordinates_pos,
                   "'coordinates' must be an array of the names of the generalized coordinates, "
                   "got " +
                       std::string(type_name(value)));
      return;
    }
    std::vector<SourcePos> positions;
    for (const TomlValue& name : value.as_array()) {
      positions.push_back(position_of(index_, name));
      if (!name.is_string()) {
        diags_.error(positions.back(),
                     "a coordinate name must be a string, got " + std::string(type_name(name)));
        continue;
      }
      model.coordinates->push_back(located_string(name));
    }
    check_count(positions, limits::kMaxCoordinates, "coordinates", "kMaxCoordinates");
  }

  // the top-level keys a model cannot do without: name, and a point (v1) or a point or body (v2)
  void report_missing_top_level_keys(const TomlValue& root, bool v2) {
    const auto& table = root.as_table();
    if (!table.count("name"))
      diags_.error({1, 1}, "missing key 'name' (the model's C++ identifier, e.g. name = \"ball\")");
    if (!v2 && !table.count("point"))
      diags_.error({1, 1}, "the model has no [[point]]: at least one material point is needed");
    if (v2 && !table.count("point") && !table.count("body"))
      diags_.error({1, 1},
                   "the model has no [[point]] and no [[body]]: at least one point or body is "
                   "needed");
  }

  // turns toml11's multi-line message into one diagnostic at the spot it points at
  void report_syntax_error(const toml::exception& e) {
    const std::string what = e.what();
    std::string head = what.substr(0, what.find('\n'));
    if (head.rfind("[error] ", 0) == 0) head = head.substr(8);
    if (head.rfind("toml::", 0) == 0 || head.rfind("parse_", 0) == 0) {
      const std::size_t colon = head.find(": ");
      if (colon != std::string::npos) head = head.substr(colon + 2);
    }
    if (head.rfind("bad format: ", 0) == 0) head = head.substr(12);
    while (!head.empty() && (head.back() == '.' || head.back() == ' ')) head.pop_back();

    const std::vector<TomlMarker> markers = toml_markers(what);
    const auto& loc = e.location();
    SourcePos pos{static_cast<std::uint32_t>(loc.line()), static_cast<std::uint32_t>(loc.column())};
    std::string hint;
    if (!markers.empty()) {
      pos = markers.back().pos;
      hint = markers.back().hint;
    }

    std::string message;
    const std::size_t exists = head.find(") already exists");
    const std::size_t open = head.find("(\"");
    if (exists != std::string::npos && open != std::string::npos && open < exists) {
      // value ("name") already exists / table ("contacts") already exists
      const std::string name = head.substr(open + 2, exists - open - 3);
      const bool table = head.rfind("table", 0) == 0;
      message = (table ? "table [" + name + "]" : "key '" + name + "'") + " is defined twice";
      if (!table) {  // toml11 points at the second value: report its key
        const std::uint32_t column = key_column_in(source_.line(pos.line), name, pos.column - 1);
        if (column != 0) pos.column = column;
      }
      if (markers.size() >= 2 && markers.front().pos.line != pos.line)
        message += " (first at line " + std::to_string(markers.front().pos.line) + ")";
    } else if (head.find("not a valid string") != std::string::npos ||
               head.find("not a valid multiline string") != std::string::npos) {
      message = "invalid string: missing closing quote or invalid escape sequence";
    } else if (head == "unknown value appeared") {
      message = "invalid value (text must be quoted, e.g. mass = \"m1\")";
    } else if (head == "an invalid key appeared") {
      message =
          "invalid key or table header (a header needs its closing ']'; bare keys use "
          "only A-Z a-z 0-9 _ -)";
    } else if (head == "invalid line format" && hint.rfind("expected newline, but got ", 0) == 0) {
      message = "unexpected " + hint.substr(26) + " after the value (expected the end of the line)";
    } else if (head.rfind("missing value after key-value separator", 0) == 0) {
      message = "missing value after '='";
    } else {
      message = head;
      if (!hint.empty() && hint != "here") message += " (" + hint + ")";
    }
    diags_.error(pos, "TOML syntax: " + message);
  }

  // Refuses a table with more entries than its limit, at the first entry beyond it.
  void check_count(const std::vector<SourcePos>& positions, std::size_t limit,
                   const std::string& what, const char* name) {
    if (positions.size() <= limit) return;
    diags_.error(positions[limit], "the model has " + std::to_string(positions.size()) + " " +
                                       what + ", more than the limit of " + std::to_string(limit) +
                                       " (" + name + ", see Limits in docs/model-format.md)");
  }

  // the limits on the number of parameters, constraints, contacts and impact sets
  void check_counts(const ParsedModel& model) {
    auto keys = [](const std::vector<ParsedEntry>& entries) {
      std::vector<SourcePos> out;
      out.reserve(entries.size());
      for (const ParsedEntry& e : entries) out.push_back(e.key.pos);
      return out;
    };
    check_count(keys(model.parameters), limits::kMaxParameters, "parameters", "kMaxParameters");
    std::vector<SourcePos> rows = keys(model.constraints);
    for (const SourcePos& pos : keys(model.velocity_constraints)) rows.push_back(pos);
    check_count(rows, limits::kMaxConstraints, "constraints and velocity constraints",
                "kMaxConstraints");
    check_count(keys(model.contacts), limits::kMaxContacts, "contacts", "kMaxContacts");
    std::vector<SourcePos> sets;
    for (const ParsedImpactSet& set : model.impacts) sets.push_back(set.name.pos);
    check_count(sets, limits::kMaxImpactSets, "impact sets", "kMaxImpactSets");
  }

  // the text of a TOML string value with the file position of each of its bytes
  LocatedText located_string(const TomlValue& value) override {
    LocatedText out{value.as_string().str, position_of(index_, value), {}};
    std::string decoded;
    std::vector<SourcePos> where;
    if (source_.decode_string(out.pos, decoded, where) && decoded == out.text) {
      out.byte_pos = std::move(where);
      out.pos = out.byte_pos.front();
    } else {
      ++out.pos.column;  // not recognised: assume the text starts after the opening quote
    }
    return out;
  }

  // the literal text of a number value, read from the file (toml11 clamps integers to 64
  // bits and rounds floats): decimal integers and floats exactly as written without '_',
  // hexadecimal, octal and binary integers converted to decimal
  std::optional<LocatedText> number_value(const std::string& what, const TomlValue& value) {
    std::size_t offset = 0, size = 0;
    std::string literal;
    if (TextIndex::region_of(value, offset, size)) {
      literal = text_.substr(offset, size);
    } else if (value.is_integer()) {  // not expected: fall back to the value
      literal = std::to_string(value.as_integer());
    } else {
      std::ostringstream shown;
      shown.precision(17);
      shown << value.as_floating();
      literal = shown.str();
    }
    literal.erase(std::remove(literal.begin(), literal.end(), '_'), literal.end());
    const SourcePos pos = position_of(index_, value);
    if (literal.find("inf") != std::string::npos || literal.find("nan") != std::string::npos) {
      diags_.error(pos, what + " must be a finite number, got " + literal);
      return std::nullopt;
    }
    if (value.is_integer() && literal.size() > 2 && literal[0] == '0' &&
        (literal[1] == 'x' || literal[1] == 'o' || literal[1] == 'b')) {
      const auto decimal = based_integer(literal);
      if (!decimal) {
        diags_.error(pos, what + " is out of range: it has more than " +
                              std::to_string(limits::kMaxLiteralDigits) +
                              " digits (kMaxLiteralDigits, see Limits in docs/model-format.md)");
        return std::nullopt;
      }
      literal = *decimal;
    }
    return LocatedText{literal, pos, {}};
  }

  // 0x.., 0o.. or 0b.. (validated by toml11) in decimal; nullopt beyond the literal limit
  static std::optional<std::string> based_integer(const std::string& literal) {
    if (literal.size() > limits::kMaxLiteralDigits) return std::nullopt;
    const int base = literal[1] == 'x' ? 16 : literal[1] == 'o' ? 8 : 2;
    cln::cl_I n = 0;
    for (std::size_t i = 2; i < literal.size(); ++i) {
      const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(literal[i])));
      n = n * base + (std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : c - 'a' + 10);
    }
    std::ostringstream out;
    out << n;
    return out.str();
  }

  // a string-valued key, or an error
  std::optional<LocatedText> string_value(const std::string& key, const TomlValue& value) override {
    if (!value.is_string()) {
      diags_.error(position_of(index_, value),
                   "'" + key + "' must be a string, got " + type_name(value));
      return std::nullopt;
    }
    return located_string(value);
  }

  // a string or number (number literal text kept exactly)
  std::optional<LocatedText> expression_value(const std::string& what, const TomlValue& value,
                                              bool numbers_allowed) override {
    if (value.is_string()) return located_string(value);
    if (numbers_allowed && (value.is_integer() || value.is_floating()))
      return number_value(what, value);
    diags_.error(position_of(index_, value),
                 what + " must be " +
                     (numbers_allowed ? "a number or a string holding an expression"
                                      : "a string holding an expression") +
                     ", got " + type_name(value));
    return std::nullopt;
  }

  // [parameters], [constraints] or [contacts]: name = value entries
  std::vector<ParsedEntry> entry_table(const std::string& what, const std::string& table_key,
                                       const TomlValue& table, bool numbers_allowed) {
    std::vector<ParsedEntry> entries;
    if (!table.is_table()) {
      diags_.error(position_of(index_, table), "'" + table_key + "' must be a table ([" +
                                                   table_key + "]), got " + type_name(table));
      return entries;
    }
    for (const auto& [key, value] : entries_in_file_order(index_, table)) {
      auto text = expression_value(what + " '" + key + "'", *value, numbers_allowed);
      if (text)
        entries.push_back(
            {LocatedText{key, key_position_of(index_, key, *value), {}}, *text, std::nullopt});
    }
    return entries;
  }

  // [contacts]: name = "phi" or name = { phi = "...", restitution = e }
  std::vector<ParsedEntry> contact_table(const std::string& table_key, const TomlValue& table) {
    std::vector<ParsedEntry> entries;
    if (!table.is_table()) {
      diags_.error(position_of(index_, table), "'" + table_key + "' must be a table ([" +
                                                   table_key + "]), got " + type_name(table));
      return entries;
    }
    for (const auto& [key, value] : entries_in_file_order(index_, table)) {
      const LocatedText name{key, key_position_of(index_, key, *value), {}};
      if (!value->is_table()) {
        auto text = expression_value("contact '" + key + "'", *value, /*numbers_allowed=*/false);
        if (text) entries.push_back({name, *text, std::nullopt});
        continue;
      }
      ParsedEntry entry{name, {}, std::nullopt};
      bool has_phi = false;
      for (const auto& [field, field_value] : entries_in_file_order(index_, *value)) {
        if (field == "phi") {
          auto text = expression_value("'phi' of contact '" + key + "'", *field_value, false);
          if (text) entry.value = *text;
          has_phi = text.has_value();
        } else if (field == "restitution") {
          entry.restitution = expression_value("'restitution' of contact '" + key + "'",
                                               *field_value, /*numbers_allowed=*/true);
        } else {
          static const std::vector<std::string> expected = {"phi", "restitution"};
          diags_.error(key_position_of(index_, field, *field_value),
                       "unknown key '" + field + "' in contact '" + key +
                           "' (expected phi, restitution)" + suggestion(field, expected));
        }
      }
      if (!value->as_table().count("phi"))
        diags_.error(position_of(index_, *value),
                     "contact '" + key + "' is missing key 'phi' (the expression phi >= 0)");
      else if (has_phi)
        entries.push_back(std::move(entry));
    }
    return entries;
  }

  // [impacts]: name = ["contact", ...]
  std::vector<ParsedImpactSet> impact_table(const std::string& table_key, const TomlValue& table) {
    std::vector<ParsedImpactSet> sets;
    if (!table.is_table()) {
      diags_.error(position_of(index_, table), "'" + table_key + "' must be a table ([" +
                                                   table_key + "]), got " + type_name(table));
      return sets;
    }
    for (const auto& [key, value] : entries_in_file_order(index_, table)) {
      ParsedImpactSet set{
          {key, key_position_of(index_, key, *value), {}}, {}, position_of(index_, *value)};
      if (!value->is_array()) {
        diags_.error(
            position_of(index_, *value),
            "impact set '" + key + "' must be an array of contact names, got " + type_name(*value));
        continue;
      }
      for (const TomlValue& item : value->as_array()) {
        if (!item.is_string()) {
          diags_.error(position_of(index_, item),
                       "a contact name must be a string, got " + std::string(type_name(item)));
          continue;
        }
        set.contacts.push_back(located_string(item));
      }
      sets.push_back(std::move(set));
    }
    return sets;
  }

  const std::string& text_;
  SourceText source_;
  TextIndex index_;
  Diagnostics& diags_;
  std::optional<bool> mass_tables_fit_;  // the limit on [[point]] and [[body]], once checked
};

}  // namespace

SourcePos position_in(const LocatedText& t, std::size_t offset) {
  if (!t.byte_pos.empty()) return t.byte_pos[std::min(offset, t.byte_pos.size() - 1)];
  SourcePos pos = t.pos;
  if (pos.line == 0) return pos;
  for (std::size_t i = 0; i < offset && i < t.text.size(); ++i) {
    if (t.text[i] == '\n') {
      ++pos.line;
      pos.column = 1;
    } else if (pos.column != 0) {
      ++pos.column;
    }
  }
  return pos;
}

std::optional<ParsedModel> read_model(const std::string& text, Diagnostics& diags) {
  return Reader(text, diags).read();
}

}  // namespace impactgen
