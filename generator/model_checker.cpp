// @file model_checker.cpp: semantic checks of a parsed model and construction of the model IR.
#include "model_checker.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "expression_parser.hpp"
#include "rank_check.hpp"

namespace impactgen {
namespace {

const std::set<std::string>& cxx_keywords() {
  static const std::set<std::string> words = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break",
      "case", "catch", "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept",
      "const", "consteval", "constexpr", "constinit", "const_cast", "continue", "co_await",
      "co_return", "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast",
      "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto",
      "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
      "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register",
      "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static",
      "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local",
      "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using",
      "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq", "final", "override",
      "import", "module"};
  return words;
}

// names the generated code or the expression language uses itself
const std::set<std::string>& reserved_words() {
  static const std::set<std::string> words = {
      "t",       "dot",   "I",      "Pi",     "Euler",   "Catalan", "std",  "impactgen",
      "Scalar",  "q",     "v0",     "params", "out",     "status",  "NULL", "assert",
      "errno",   "main",  "inf",    "nan",    "INFINITY", "NAN"};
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

class Checker {
 public:
  Checker(const ParsedModel& parsed, Diagnostics& diags) : parsed_(parsed), diags_(diags) {}

  // runs every check; returns the model when there were no errors
  std::optional<Model> run(const std::string& source_name, const std::string& source_text) {
    Model model;
    model.source_name = source_name;
    model.source_text = source_text;
    if (parsed_.name && check_name(*parsed_.name, "model name")) model.name = parsed_.name->text;
    if (parsed_.description) model.description = parsed_.description->text;
    read_parameters(model);
    read_points(model);
    read_constraint_table(parsed_.constraints, "constraint", model, model.constraints);
    read_constraint_table(parsed_.contacts, "contact", model, model.contacts);
    if (parsed_.contacts.empty())
      diags_.error({1, 1}, "the model has no [contacts]: at least one contact phi >= 0 is needed");
    if (diags_.has_errors()) return std::nullopt;
    check_rank(model);
    if (diags_.has_errors()) return std::nullopt;
    return model;
  }

 private:
  // reports invalid, reserved or duplicate names; returns true when the name is usable
  bool check_name(const LocatedText& name, const std::string& what) {
    if (!is_identifier(name.text)) {
      diags_.error(name.pos, what + " '" + name.text +
                                 "' is not a valid identifier (letters, digits and '_', not "
                                 "starting with a digit)");
      return false;
    }
    std::string why;
    if (is_reserved_name(name.text, &why)) {
      diags_.error(name.pos, what + " '" + name.text + "' " + why);
      return false;
    }
    return true;
  }

  // names shared by one C++ scope must be unique: `scope` groups them
  bool claim(const LocatedText& name, const std::string& what, const std::string& scope) {
    auto& seen = claimed_[scope];
    auto it = seen.find(name.text);
    if (it != seen.end()) {
      diags_.error(name.pos, "duplicate name '" + name.text + "': already used by " +
                                 it->second.first + " at line " +
                                 std::to_string(it->second.second.line));
      return false;
    }
    seen.emplace(name.text, std::make_pair(what, name.pos));
    return true;
  }

  void read_parameters(Model& model) {
    const SymbolMap no_symbols;
    for (const ParsedEntry& entry : parsed_.parameters) {
      const bool name_ok = check_name(entry.key, "parameter") &&
                           claim(entry.key, "parameter '" + entry.key.text + "'", "symbol");
      auto value = parse_expression(entry.value.text, entry.value.pos, {&no_symbols, {}}, diags_);
      if (!value) continue;
      if (!GiNaC::is_a<GiNaC::numeric>(*value) ||
          !GiNaC::ex_to<GiNaC::numeric>(*value).is_rational()) {
        diags_.error(entry.value.pos, "default of parameter '" + entry.key.text +
                                          "' must be a rational number (e.g. 2, 0.1, \"3/5\")");
        continue;
      }
      if (!name_ok) continue;
      Parameter p{entry.key.text, GiNaC::realsymbol(entry.key.text),
                  GiNaC::ex_to<GiNaC::numeric>(*value), entry.key.pos};
      symbols_[p.name] = p.symbol;
      parameter_symbols_[p.name] = p.symbol;
      model.parameters.push_back(p);
    }
  }

  void read_points(Model& model) {
    for (const ParsedPoint& point : parsed_.points) {
      Point out;
      out.pos = point.pos;
      if (point.name) {
        if (check_name(*point.name, "point name")) claim(*point.name, "point", "point");
        out.name = point.name->text;
      }
      if (point.coordinates.empty() || point.coordinates.size() > 3) {
        diags_.error(point.coordinates_pos.line ? point.coordinates_pos : point.pos,
                     "a point has 1 to 3 coordinates, got " +
                         std::to_string(point.coordinates.size()));
      }
      for (const LocatedText& coordinate : point.coordinates) {
        if (!check_name(coordinate, "coordinate") ||
            !claim(coordinate, "coordinate '" + coordinate.text + "'", "symbol"))
          continue;
        Coordinate c{coordinate.text, GiNaC::realsymbol(coordinate.text),
                     GiNaC::realsymbol("v_" + coordinate.text), model.points.size(),
                     coordinate.pos};
        symbols_[c.name] = c.position;
        out.coordinates.push_back(model.coordinates.size());
        model.coordinates.push_back(c);
      }
      if (point.mass) out.mass = check_mass(*point.mass, out.name, model);
      model.points.push_back(std::move(out));
    }
  }

  // a mass expression in parameters, positive at the default parameter values
  GiNaC::ex check_mass(const LocatedText& text, const std::string& point, const Model& model) {
    auto mass = parse_expression(text.text, text.pos, {&symbols_, {}}, diags_);
    if (!mass) return 1;
    for (const Coordinate& c : model.coordinates) {
      if (mass->has(c.position)) {
        diags_.error(text.pos, "mass of point '" + point + "' depends on coordinate '" + c.name +
                                   "'; a mass may depend only on parameters");
        return 1;
      }
    }
    GiNaC::exmap defaults;
    for (const Parameter& p : model.parameters) defaults[p.symbol] = p.default_value;
    GiNaC::ex value;
    try {
      value = mass->subs(defaults).evalf();
    } catch (const std::exception& e) {
      diags_.error(text.pos, "mass of point '" + point + "' cannot be evaluated: " + e.what());
      return 1;
    }
    if (!GiNaC::is_a<GiNaC::numeric>(value) || !GiNaC::ex_to<GiNaC::numeric>(value).is_real() ||
        !GiNaC::ex_to<GiNaC::numeric>(value).is_positive()) {
      std::ostringstream shown;
      shown << value;
      diags_.error(text.pos, "mass of point '" + point +
                                 "' must be positive; with the default parameters it is " +
                                 shown.str());
    }
    return *mass;
  }

  void read_constraint_table(const std::vector<ParsedEntry>& entries, const std::string& what,
                             const Model& model, std::vector<ConstraintExpr>& out) {
    for (const ParsedEntry& entry : entries) {
      const bool name_ok = check_name(entry.key, what) &&
                           claim(entry.key, what + " '" + entry.key.text + "'", "routine");
      auto expr = parse_expression(entry.value.text, entry.value.pos, {&symbols_, {}}, diags_);
      if (!expr || !name_ok) continue;
      const bool uses_coordinate =
          std::any_of(model.coordinates.begin(), model.coordinates.end(),
                      [&](const Coordinate& c) { return expr->has(c.position); });
      if (!uses_coordinate) {
        diags_.error(entry.value.pos, what + " '" + entry.key.text +
                                          "' depends on no coordinate: it constrains nothing");
        continue;
      }
      out.push_back({entry.key.text, entry.value.text, *expr, entry.key.pos});
    }
  }

  // bilateral gradients must be independent, and each contact must be strikeable
  void check_rank(const Model& model) {
    const RankReport report = generic_rank(model);
    if (report.first_dependent_constraint) {
      const ConstraintExpr& c = model.constraints[*report.first_dependent_constraint];
      diags_.error(c.pos, "constraint '" + c.name +
                              "' is redundant: its gradient is a combination of the gradients of "
                              "the constraints before it at every configuration (the Gram matrix "
                              "a is identically singular)");
    }
    for (std::size_t contact : report.unstrikeable_contacts) {
      const ConstraintExpr& c = model.contacts[contact];
      diags_.error(c.pos, "contact '" + c.name +
                              "' can never be struck: its gradient lies in the span of the "
                              "constraint gradients at every configuration");
    }
  }

  const ParsedModel& parsed_;
  Diagnostics& diags_;
  SymbolMap symbols_;
  SymbolMap parameter_symbols_;
  std::map<std::string, std::map<std::string, std::pair<std::string, SourcePos>>> claimed_;
};

}  // namespace

bool is_reserved_name(const std::string& name, std::string* why) {
  auto say = [&](const std::string& reason) {
    if (why) *why = reason;
    return true;
  };
  if (cxx_keywords().count(name)) return say("is a C++ keyword");
  const auto& functions = builtin_function_names();
  if (std::find(functions.begin(), functions.end(), name) != functions.end())
    return say("is the name of a built-in function");
  const auto& constants = builtin_constant_names();
  if (std::find(constants.begin(), constants.end(), name) != constants.end())
    return say("is the name of a built-in constant");
  if (reserved_words().count(name)) return say("is reserved by impactgen");
  if (name[0] == '_' || name.find("__") != std::string::npos)
    return say("is reserved (names starting with '_' or containing '__' belong to C++)");
  return false;
}

std::optional<Model> check_model(const ParsedModel& parsed, const std::string& source_name,
                                 const std::string& source_text, Diagnostics& diags) {
  return Checker(parsed, diags).run(source_name, source_text);
}

std::optional<Model> load_model(const std::string& path, Diagnostics& diags) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diags.error({}, "cannot open model file");
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  auto parsed = read_model(text.str(), diags);
  if (!parsed) return std::nullopt;
  const std::size_t slash = path.find_last_of('/');
  const std::string source_name = slash == std::string::npos ? path : path.substr(slash + 1);
  return check_model(*parsed, source_name, text.str(), diags);
}

}  // namespace impactgen
