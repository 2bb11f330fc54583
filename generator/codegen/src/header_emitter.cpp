// @file header_emitter.cpp: prints the generated header (banner, sizes, parameters, routines).
#include "impactgen/codegen/header_emitter.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "impactgen/codegen/expression_dag.hpp"
#include "impactgen/codegen/template_printer.hpp"
#include "impactgen/support/hashing.hpp"
#include "impactgen/support/text_escape.hpp"
#include "impactgen/support/version.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;

// the inputs of one routine: positions q[i], velocities (named `velocity_array`), parameters
InputNames input_names(const Model& model, const std::string& velocity_array) {
  InputNames names;
  for (std::size_t i = 0; i < model.coordinates.size(); ++i) {
    names[model.coordinates[i].position] = "q[" + std::to_string(i) + "]";
    names[model.coordinates[i].velocity] = velocity_array + "[" + std::to_string(i) + "]";
  }
  for (const Parameter& p : model.parameters) names[p.symbol] = "params." + p.name;
  names[model.time] = "t";
  return names;
}

// one line of a comment, with the model's text made safe for a // comment (text_escape.hpp)
std::string comment_text(const std::string& text) { return comment_safe(text); }

// What a routine takes, in this order: the contact (dispatchers only), q (and t), v, v0, params.
enum RoutineInput : unsigned {
  kPositions = 1,
  kVelocities = 2,
  kInitialVelocities = 4,
  kParams = 8,
};

// One routine of the header: its declaration, and how the dispatchers and `struct Model` reach
// it. A per-contact routine is <name>_<contact>, and <name>(Contact, ...) dispatches to it.
struct RoutineSpec {
  const char* name;
  const char* result;
  unsigned inputs;     // RoutineInput flags
  const char* output;  // the output parameter ("Scalar* m"), "" for a routine returning a value
  bool per_contact;
  const char* fallback;  // per contact: the dispatcher's value for an unknown contact ("": void)
  const char* summary;   // per contact: the dispatcher's comment
};

// every routine the dispatchers and `struct Model` forward, in the order `struct Model` lists
// them (the impact sets have their own types, impact_set_type)
constexpr RoutineSpec kRoutines[] = {
    {"masses", "void", kParams, "Scalar* m", false, "", ""},
    {"kinetic_energy", "Scalar", kVelocities | kParams, "", false, "", ""},
    {"constraint_residuals", "void", kPositions | kParams, "Scalar* f", false, "", ""},
    {"constraint_jacobian", "void", kPositions | kParams, "Scalar* G", false, "", ""},
    {"bilateral_rows", "void", kPositions | kParams, "Scalar* C", false, "", ""},
    {"bilateral_offsets", "void", kPositions | kParams, "Scalar* c", false, "", ""},
    {"state_residuals", "void", kPositions | kVelocities | kParams, "Scalar* r", false, "", ""},
    {"phi", "Scalar", kPositions | kParams, "", true, "Scalar(0)", "phi of the given contact"},
    {"contact_jacobian", "void", kPositions | kParams, "Scalar* b", true, "",
     "gradient of the given contact's phi (b[kNumCoordinates])"},
    {"contact_offset", "Scalar", kPositions | kParams, "", true, "Scalar(0)",
     "dphi/dt of the given contact"},
    {"restitution", "Scalar", kParams, "", true, "Scalar(1)", "restitution of the given contact"},
    {"normal_velocity", "Scalar", kPositions | kInitialVelocities | kParams, "", true, "Scalar(0)",
     "normal velocity of the given contact"},
    {"impact", "::impactgen::ImpactStatus", kPositions | kInitialVelocities | kParams,
     "ImpactResult<Scalar>* out", true, "::impactgen::ImpactStatus::degenerate",
     "impact on the given contact (see impact_<contact>)"},
};

// the table's entry for `name` (the emitter only asks for names it lists)
const RoutineSpec& routine_spec(std::string_view name) {
  for (const RoutineSpec& r : kRoutines)
    if (name == r.name) return r;
  throw std::logic_error("internal: no routine '" + std::string(name) + "' in kRoutines");
}

// the name of a routine's output parameter ("m" of "Scalar* m")
std::string output_name(const RoutineSpec& r) {
  const std::string output = r.output;
  return output.substr(output.rfind(' ') + 1);
}

// a dispatcher: the switch over the contacts calling <name>_<contact>
constexpr const char* kDispatcherTemplate =
    "// $summary$\n"
    "template <typename Scalar>\n"
    "inline $result$ $name$($parameters$) noexcept {\n"
    "  switch (contact) {\n"
    "$cases$"
    "  }\n"
    "$after$"
    "}\n\n";
constexpr const char* kDispatchCaseTemplate =
    "    case Contact::$contact$: return $name$_$contact$($arguments$);\n";
// a static member of `struct Model` forwarding to the namespace-level routine
constexpr const char* kForwardTemplate =
    "  template <typename Scalar>\n"
    "  static $result$ $name$($parameters$) noexcept {\n"
    "    return $namespace$$name$($arguments$);\n"
    "  }\n";

class HeaderWriter {
 public:
  HeaderWriter(const Model& model, const SymbolicModel& symbolic, const EmitOptions& options)
      : model_(model),
        sym_(symbolic),
        options_(options),
        n_(model.coordinates.size()),
        k_(symbolic.bilateral_rows.size()),
        q_in("const Scalar q[kNumCoordinates]" +
             std::string(model.uses_time ? ", const Scalar t" : "")),
        q_args(model.uses_time ? "q, t" : "q") {}

  std::string write() {
    banner();
    sizes_and_parameters();
    basic_routines();
    for (std::size_t c = 0; c < sym_.contacts.size(); ++c) contact_routines(c);
    dispatch_routines();
    for (const SymbolicImpactSet& set : sym_.impact_sets) impact_set_routine(set);
    model_type();
    out_ << "}  // namespace " << model_.name << options_.suffix << "\n";
    return wrap_long_lines(only_used_functions(out_.str()));
  }

  // Breaks every line longer than kLineLimit columns, deterministically. Code breaks at the last
  // space before the limit that follows a comma or precedes + - && || (else * / =), continuing
  // 4 columns deeper; a comment breaks at its last space, continuing as a comment. Lines of
  // the preprocessor or with string literals stay whole.
  static constexpr std::size_t kLineLimit = 100;
  static std::string wrap_long_lines(const std::string& text) {
    std::string out;
    std::size_t start = 0;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      std::string line = text.substr(start, end - start);
      start = end + 1;
      const std::size_t indent = line.find_first_not_of(' ');
      const bool comment = indent != std::string::npos && line.compare(indent, 2, "//") == 0;
      const bool breakable = indent != std::string::npos && line[indent] != '#' &&
                             (comment || line.find('"') == std::string::npos);
      const std::string continuation =
          std::string(indent == std::string::npos ? 0 : indent, ' ') + (comment ? "//   " : "    ");
      while (breakable && line.size() > kLineLimit) {
        const std::size_t cut = break_point(line, comment, continuation.size() + 8);
        if (cut == std::string::npos) break;  // nothing to break at: leave it long
        out += line.substr(0, cut) + "\n";
        line = continuation + line.substr(cut + 1);
      }
      out += line;
      if (end < text.size()) out += "\n";
    }
    return out;
  }

  // where wrap_long_lines breaks a line: the position of a space, npos for none
  static std::size_t break_point(const std::string& line, bool comment, std::size_t least) {
    auto precedes = [&](std::size_t at, std::string_view op) {
      return line.compare(at + 1, op.size(), op) == 0;
    };
    auto low_precedence = [&](std::size_t at) {
      return comment || line[at - 1] == ',' || precedes(at, "+ ") || precedes(at, "- ") ||
             precedes(at, "&& ") || precedes(at, "|| ");
    };
    auto high_precedence = [&](std::size_t at) {
      return precedes(at, "* ") || precedes(at, "/ ") || precedes(at, "= ");
    };
    auto last_space = [&](auto allowed) {
      for (std::size_t at = kLineLimit; at > least; --at)
        if (line[at] == ' ' && allowed(at)) return at;
      return std::string::npos;
    };
    const std::size_t cut = last_space(low_precedence);
    return cut != std::string::npos ? cut : last_space(high_precedence);
  }

  // Replaces each routine's block of `using std::f;` lines (kUsings) by one line naming only
  // the functions its body calls.
  static std::string only_used_functions(const std::string& text) {
    static const char* const kFunctions[] = {"abs",  "acos", "asin", "atan",    "atan2", "cos",
                                             "cosh", "exp",  "log",  "pow",     "sin",   "sinh",
                                             "sqrt", "tan",  "tanh", "copysign"};
    const std::string block = kUsings;
    std::string out;
    std::size_t at = 0;
    for (std::size_t found = text.find(block); found != std::string::npos;
         found = text.find(block, at)) {
      out += text.substr(at, found - at);
      at = found + block.size();
      const std::size_t end = std::min(text.find("\n}\n", at), text.size());
      const std::string body = text.substr(at, end - at);
      std::string usings;
      for (const char* f : kFunctions) {
        const std::string call = std::string(f) + "(";
        for (std::size_t c = body.find(call); c != std::string::npos; c = body.find(call, c + 1)) {
          const char before = c == 0 ? ' ' : body[c - 1];
          if (std::isalnum(static_cast<unsigned char>(before)) || before == '_' || before == ':')
            continue;
          usings += std::string(usings.empty() ? "  " : " ") + "using std::" + f + ";";
          break;
        }
      }
      if (!usings.empty()) out += usings + "\n";
    }
    return out + text.substr(at);
  }

 private:
  void banner() {
    char hash[32];
    std::snprintf(hash, sizeof hash, "%016llx",
                  static_cast<unsigned long long>(fnv1a64(model_.source_text)));
    const std::string source = comment_text(model_.source_name);
    out_ << "// Generated by impactgen " IMPACTGEN_VERSION_STRING " from " << source
         << ". DO NOT EDIT!\n"
         << "// Model file hash (FNV-1a 64): " << hash << "\n"
         << "// Regenerate: impactgen generate " << source << " -o <dir>"
         << (options_.strategy_requested ? std::string(" --strategy ") + to_string(sym_.strategy)
                                         : std::string())
         << (options_.suffix.empty() ? std::string() : " --suffix " + options_.suffix)
         << comment_text(options_.scene_flags) << "\n// Strategy: " << to_string(sym_.strategy)
         << (options_.strategy_requested    ? " (requested)"
             : is_orthogonal(sym_.strategy) ? " (auto: the cheaper of qr and householder)"
                                            : " (auto: at most one bilateral row)")
         << "\n//\n";
    if (!model_.description.empty()) out_ << "// " << comment_text(model_.description) << "\n//\n";
    out_ << "// Coordinates (index: name, point):\n";
    for (std::size_t i = 0; i < n_; ++i)
      out_ << "//   " << i << ": " << model_.coordinates[i].name << " ("
           << model_.points[model_.coordinates[i].point].name << ")\n";
    out_ << "// Bilateral constraints f_a(q) = 0:\n";
    if (model_.constraints.empty()) out_ << "//   (none)\n";
    for (std::size_t a = 0; a < model_.constraints.size(); ++a)
      out_ << "//   " << a << ": " << model_.constraints[a].name << " = "
           << comment_text(model_.constraints[a].text) << "\n";
    if (!model_.velocity_constraints.empty()) {
      out_ << "// Velocity (nonholonomic) constraints, linear in dot(q) = v, = 0:\n";
      for (std::size_t a = 0; a < model_.velocity_constraints.size(); ++a)
        out_ << "//   " << model_.constraints.size() + a << ": "
             << model_.velocity_constraints[a].name << " = "
             << comment_text(model_.velocity_constraints[a].text) << "\n";
    }
    out_ << "// Contacts phi(q) >= 0:\n";
    for (std::size_t c = 0; c < model_.contacts.size(); ++c)
      out_ << "//   " << c << ": " << model_.contacts[c].name << " = "
           << comment_text(model_.contacts[c].text) << "\n";
    if (!model_.impacts.empty()) {
      out_ << "// Simultaneous impacts (two-phase law):\n";
      for (const ImpactSet& set : model_.impacts) {
        out_ << "//   " << set.name << ":";
        for (std::size_t c : set.contacts) out_ << " " << model_.contacts[c].name;
        out_ << "\n";
      }
    }
    if (!model_.frozen.empty()) {
      out_ << "// Frozen parameters (exact constants in the code, not in Parameters):";
      for (std::size_t i = 0; i < model_.frozen.size(); ++i)
        out_ << (i ? ", " : " ") << model_.frozen[i].name << " = " << model_.frozen[i].value;
      out_ << "\n";
    }
    if (model_.uses_time) out_ << "// Moving constraints: routines take the impact instant t.\n";
    out_ << "#pragma once\n\n#include <cmath>\n#include <cstddef>\n#include <limits>\n\n"
         << "#include \"impactgen/impact_types.hpp\"\n"
         << (model_.impacts.empty() ? "" : "#include \"impactgen/small_lcp.hpp\"\n") << "\n"
         << "#if !defined(IMPACTGEN_RUNTIME_VERSION) || IMPACTGEN_RUNTIME_VERSION != "
         << IMPACTGEN_GENERATOR_RUNTIME_VERSION << "\n"
         << "#error \"" << string_literal_safe(model_.source_name)
         << " was compiled by impactgen " IMPACTGEN_VERSION_STRING
            " and needs the matching impactgen runtime headers: regenerate it\"\n"
         << "#endif\n\n";
  }

  void sizes_and_parameters() {
    out_ << "namespace " << model_.name << options_.suffix << " {\n\n"
         << "constexpr std::size_t kNumCoordinates = " << n_ << ";\n"
         << "constexpr std::size_t kNumConstraints = " << model_.constraints.size() << ";\n"
         << "constexpr std::size_t kNumVelocityConstraints = " << model_.velocity_constraints.size()
         << ";\n"
         << "constexpr std::size_t kNumBilateralRows = " << k_
         << ";  // constraints, then velocity constraints\n"
         << "constexpr std::size_t kNumContacts = " << model_.contacts.size() << ";\n"
         << "constexpr std::size_t kNumParameters = " << model_.parameters.size() << ";\n"
         << "// state_residuals: constraints, bilateral rows, contact gaps\n"
         << "constexpr std::size_t kNumStateResiduals = kNumConstraints + kNumBilateralRows + "
            "kNumContacts;\n"
         << "constexpr const char* kStrategy = \"" << to_string(sym_.strategy)
         << "\";  // how the projection is evaluated\n";
    out_ << "constexpr const char* kCoordinateNames[kNumCoordinates] = {";
    for (std::size_t i = 0; i < n_; ++i)
      out_ << (i ? ", " : "") << "\"" << model_.coordinates[i].name << "\"";
    out_ << "};\nconstexpr const char* kContactNames[kNumContacts] = {";
    for (std::size_t c = 0; c < model_.contacts.size(); ++c)
      out_ << (c ? ", " : "") << "\"" << model_.contacts[c].name << "\"";
    out_ << "};\n\n// Contacts by index, for the dispatching routines at the end.\n"
         << "enum class Contact : std::size_t {";
    for (std::size_t c = 0; c < model_.contacts.size(); ++c)
      out_ << (c ? ", " : " ") << model_.contacts[c].name << " = " << c;
    out_ << " };\n\n// Model parameters, initialised to the model file's defaults.\n"
         << "template <typename Scalar>\nstruct Parameters {\n";
    for (const Parameter& p : model_.parameters)
      out_ << "  Scalar " << p.name << " = " << scalar_literal(p.default_value) << ";\n";
    out_ << "};\n\n"
         << "template <typename Scalar>\n"
         << "using ImpactResult = ::impactgen::ImpactResult<Scalar, kNumCoordinates, "
            "kNumBilateralRows>;\n\n"
         << "// true when every parameter is finite\n"
         << "template <typename Scalar>\n"
         << "inline bool parameters_are_finite("
         << (model_.parameters.empty() ? "[[maybe_unused]] " : "")
         << "const Parameters<Scalar>& params) noexcept {\n"
         << "  using std::isfinite;\n  return ";
    for (std::size_t i = 0; i < model_.parameters.size(); ++i)
      out_ << (i ? " && " : "") << "isfinite(params." << model_.parameters[i].name << ")";
    out_ << (model_.parameters.empty() ? "true" : "") << ";\n}\n\n";
    inputs_are_finite();
  }

  // one comparison for all inputs of a routine: x * 0 is 0 for a finite x and NaN otherwise
  void inputs_are_finite() {
    out_
        << "// true when q" << (model_.uses_time ? ", t" : "")
        << ", v and every parameter are finite (x * 0 is 0 for a finite x, NaN otherwise:\n"
        << "// one comparison tests them all)\n"
        << "template <typename Scalar>\n"
        << "inline bool inputs_are_finite(" << q_in << ", const Scalar v[kNumCoordinates], "
        << (model_.parameters.empty() ? "[[maybe_unused]] " : "")
        << "const Parameters<Scalar>& params) noexcept {\n"
        << "  Scalar probe = " << (model_.uses_time ? "t * Scalar(0)" : "Scalar(0)") << ";\n"
        << "  for (std::size_t i = 0; i < kNumCoordinates; ++i) probe += q[i] * Scalar(0) + v[i] * "
           "Scalar(0);\n";
    for (const Parameter& p : model_.parameters)
      out_ << "  probe += params." << p.name << " * Scalar(0);\n";
    out_ << "  return probe == Scalar(0);\n}\n\n";
  }

  // the first statement of an impact routine: non_finite_input unless every input is finite
  std::string input_check() const {
    return "  if (!inputs_are_finite(" + q_args +
           ", v0, params)) return ::impactgen::ImpactStatus::non_finite_input;\n";
  }

  // the strategy in words, for comments
  std::string strategy_text() const {
    switch (sym_.strategy) {
      case Strategy::qr:
        return "qr form: unrolled MGS on J = C M^-1/2, square-root free";
      case Strategy::householder:
        return "householder form: QR of J^T = M^-1/2 C^T following the sparsity of C";
      case Strategy::cofactor:
        break;
    }
    return "cofactor form";
  }
  // the error amplification of the strategy, from the Hadamard ratio d = A / prod a_aa and
  // the normal ratio nr (as the bounds kappa = cond(J) / sqrt(nr), cond(a) / sqrt(nr))
  std::string conditioning_text() const {
    return is_orthogonal(sym_.strategy) ? "1 / sqrt(d nr)" : "1 / (d sqrt(nr))";
  }
  // 1 / conditioning^2 from d and nr: no square root, no division
  std::string inverse_conditioning_squared_of(const std::string& d, const std::string& nr) const {
    return is_orthogonal(sym_.strategy) ? d + " * " + nr : d + " * " + d + " * " + nr;
  }
  // the degenerate test of an impact routine: ratios rounded to <= 0 (cancellation in A) or a
  // conditioning beyond the precision
  static std::string degenerate_test() {
    return "!(det_ratio > Scalar(0)) || !(normal_ratio > Scalar(0)) ||\n"
           "      !::impactgen::conditioning_within_precision<Scalar, kNumCoordinates>(\n"
           "          inverse_conditioning_squared)";
  }

  // prints a routine's header comment, signature and the compiled body up to the outputs
  void body(const CompiledRoutine& routine, std::size_t phase) {
    for (const Statement& s : routine.phases[phase])
      out_ << "  const Scalar " << s.lhs << " = " << s.rhs << ";\n";
  }

  static constexpr const char* kUsings =
      "  using std::abs; using std::acos; using std::asin; using std::atan; using std::atan2;\n"
      "  using std::cos; using std::cosh; using std::exp; using std::log; using std::pow;\n"
      "  using std::sin; using std::sinh; using std::sqrt; using std::tan; using std::tanh;\n"
      "  using std::copysign;\n";

  // a routine writing `count` outputs out[0..count) from expressions
  void array_routine(const std::string& comment, const char* routine, const std::vector<ex>& values,
                     const std::string& contact = "") {
    const RoutineSpec& spec = routine_spec(routine);
    const std::string name = contact.empty() ? spec.name : spec.name + ("_" + contact);
    const std::string inputs = input_parameters(spec, false), output = output_name(spec);
    const std::string velocity_array = spec.inputs & kInitialVelocities ? "v0" : "v";
    std::vector<NamedOutput> outs;
    for (std::size_t i = 0; i < values.size(); ++i)
      outs.push_back({"_out" + std::to_string(i), values[i]});
    const CompiledRoutine r = compile_routine({outs}, input_names(model_, velocity_array),
                                              sym_.definitions.by_symbol, sym_.definitions.grouped);
    // outputs are stored in place, in order (the arrays must not alias the inputs, as
    // docs/generated-api.md says); one that later statements read is kept as a local too
    const std::vector<Statement>& statements = r.phases[0];
    std::string text;
    for (std::size_t s = 0; s < statements.size(); ++s) {
      const Statement& st = statements[s];
      const bool is_output = st.lhs.rfind("_out", 0) == 0;
      const std::string element = is_output ? output + "[" + st.lhs.substr(4) + "]" : "";
      bool read_later = false;
      for (std::size_t later = s + 1; later < statements.size() && !read_later; ++later)
        read_later = uses_name(statements[later].rhs, st.lhs);
      if (is_output && !read_later) {
        text += "  " + element + " = " + st.rhs + ";\n";
      } else {
        text += "  const Scalar " + st.lhs + " = " + st.rhs + ";\n";
        if (is_output) text += "  " + element + " = " + st.lhs + ";\n";
      }
    }
    out_ << "// " << comment << "\n// Total ops: " << r.op_count << "\n"
         << "template <typename Scalar>\ninline void " << name << "(" << mark_unused(inputs, text)
         << ", " << (values.empty() ? "[[maybe_unused]] " : "") << "Scalar* " << output
         << ") noexcept {\n"
         << kUsings << text << "}\n\n";
  }

  // a routine returning one Scalar
  void scalar_routine(const std::string& comment, const char* routine, const ex& value,
                      const std::string& contact = "") {
    const RoutineSpec& spec = routine_spec(routine);
    const std::string name = contact.empty() ? spec.name : spec.name + ("_" + contact);
    const std::string inputs = input_parameters(spec, false);
    const std::string velocity_array = spec.inputs & kInitialVelocities ? "v0" : "v";
    const CompiledRoutine r =
        compile_routine({{{"_value", value}}}, input_names(model_, velocity_array),
                        sym_.definitions.by_symbol, sym_.definitions.grouped);
    std::string text;
    for (const Statement& st : r.phases[0])
      text += st.lhs == "_value" ? "  return " + st.rhs + ";\n"
                                 : "  const Scalar " + st.lhs + " = " + st.rhs + ";\n";
    out_ << "// " << comment << "\n// Total ops: " << r.op_count << "\n"
         << "template <typename Scalar>\ninline Scalar " << name << "(" << mark_unused(inputs, text)
         << ") noexcept {\n"
         << kUsings << text << "}\n\n";
  }

  // true when `text` holds the identifier `name`
  static bool uses_name(const std::string& text, const std::string& name) {
    for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
      const auto part_of_word = [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
      };
      const bool starts = at == 0 || !part_of_word(text[at - 1]);
      const std::size_t end = at + name.size();
      if (starts && (end == text.size() || !part_of_word(text[end]))) return true;
    }
    return false;
  }
  // the parameter list with [[maybe_unused]] before every input the body does not read
  static std::string mark_unused(const std::string& inputs, const std::string& body) {
    std::string out;
    std::size_t start = 0;
    while (start <= inputs.size()) {
      std::size_t end = inputs.find(", ", start);
      if (end == std::string::npos) end = inputs.size();
      const std::string parameter = inputs.substr(start, end - start);
      // the declared name: the last identifier before '[' or the end
      std::size_t name_end = parameter.find('[');
      if (name_end == std::string::npos) name_end = parameter.size();
      std::size_t name_start = name_end;
      while (name_start > 0 &&
             (std::isalnum(static_cast<unsigned char>(parameter[name_start - 1])) ||
              parameter[name_start - 1] == '_'))
        --name_start;
      const std::string name = parameter.substr(name_start, name_end - name_start);
      out += (out.empty() ? "" : ", ") +
             (uses_name(body, name) ? parameter : "[[maybe_unused]] " + parameter);
      start = end + 2;
    }
    return out;
  }

  const std::string v_in = "const Scalar v[kNumCoordinates]";
  const std::string v0_in = "const Scalar v0[kNumCoordinates]";
  const std::string p_in = "const Parameters<Scalar>& params";

  // a routine's inputs as declared (a dispatcher takes the contact first; q carries t)
  std::string input_parameters(const RoutineSpec& r, bool dispatcher) const {
    std::vector<std::string> parts;
    if (dispatcher) parts.push_back("Contact contact");
    if (r.inputs & kPositions) parts.push_back(q_in);
    if (r.inputs & kVelocities) parts.push_back(v_in);
    if (r.inputs & kInitialVelocities) parts.push_back(v0_in);
    if (r.inputs & kParams) parts.push_back(p_in);
    return join(parts);
  }
  // the same inputs as the arguments of a call, and the output parameter when `with_output`
  std::string input_arguments(const RoutineSpec& r, bool dispatcher, bool with_output) const {
    std::vector<std::string> parts;
    if (dispatcher) parts.push_back("contact");
    if (r.inputs & kPositions) parts.push_back(q_args);
    if (r.inputs & kVelocities) parts.push_back("v");
    if (r.inputs & kInitialVelocities) parts.push_back("v0");
    if (r.inputs & kParams) parts.push_back("params");
    if (with_output && *r.output) parts.push_back(output_name(r));
    return join(parts);
  }
  // every parameter of a routine, the output last
  std::string all_parameters(const RoutineSpec& r, bool dispatcher) const {
    const std::string inputs = input_parameters(r, dispatcher);
    return *r.output ? inputs + ", " + r.output : inputs;
  }
  static std::string join(const std::vector<std::string>& parts) {
    std::string out;
    for (const std::string& part : parts) out += (out.empty() ? "" : ", ") + part;
    return out;
  }

  void basic_routines() {
    array_routine("masses m_i, one per coordinate (m[kNumCoordinates])", "masses", sym_.masses);
    scalar_routine("kinetic energy T = 1/2 sum m_i v_i^2", "kinetic_energy", sym_.kinetic_energy);
    array_routine("constraint residuals f_a(q) (f[kNumConstraints])", "constraint_residuals",
                  sym_.constraint_residuals);
    std::vector<ex> jacobian;
    for (const auto& row : sym_.constraint_jacobian)
      jacobian.insert(jacobian.end(), row.begin(), row.end());
    array_routine(
        "constraint Jacobian G_ai = df_a/dq_i, row-major (G[kNumConstraints * "
        "kNumCoordinates])",
        "constraint_jacobian", jacobian);
    std::vector<ex> rows;
    for (const auto& row : sym_.bilateral_rows) rows.insert(rows.end(), row.begin(), row.end());
    if (model_.velocity_constraints.empty()) {  // C = G: one body, the other forwards to it
      out_ << "// velocity-level bilateral rows C (admissible: C v + c = 0): without velocity "
              "constraints, the\n// constraint Jacobian G (C[kNumBilateralRows * "
              "kNumCoordinates])\n"
           << "template <typename Scalar>\ninline void bilateral_rows("
           << all_parameters(routine_spec("bilateral_rows"), false)
           << ") noexcept {\n  constraint_jacobian(" << q_args << ", params, C);\n}\n\n";
    } else {
      array_routine(
          "velocity-level bilateral rows C (admissible: C v + c = 0): the constraint "
          "Jacobian, then the\n// velocity constraints' coefficients, row-major "
          "(C[kNumBilateralRows * kNumCoordinates])",
          "bilateral_rows", rows);
    }
    array_routine(
        "velocity-level bilateral offsets c: df/dt, then the velocity-free parts "
        "(c[kNumBilateralRows])",
        "bilateral_offsets", sym_.bilateral_offsets);
    std::vector<ex> residuals = sym_.constraint_residuals;
    for (std::size_t a = 0; a < k_; ++a) {
      ex row = sym_.bilateral_offsets[a];
      for (std::size_t i = 0; i < n_; ++i)
        row += sym_.bilateral_rows[a][i] * model_.coordinates[i].velocity;
      residuals.push_back(row);
    }
    for (const SymbolicContact& contact : sym_.contacts) residuals.push_back(contact.phi);
    array_routine(
        "residuals of a state (r[kNumStateResiduals]), all 0 for an admissible state at "
        "contact: the\n// constraints f_a(q), the velocity-level rows C v + c, then every "
        "contact's gap phi_j(q)",
        "state_residuals", residuals);
  }

  void contact_routines(std::size_t c) {
    const SymbolicContact& contact = sym_.contacts[c];
    const ContactImpact& imp = contact.impact;
    out_ << "// ---- contact '" << contact.name
         << "': phi = " << comment_text(model_.contacts[c].text) << " >= 0 ----\n\n";
    scalar_routine("phi of contact '" + contact.name + "' (>= 0 when not penetrating)", "phi",
                   contact.phi, contact.name);
    array_routine("gradient b_i = dphi/dq_i of contact '" + contact.name + "' (b[kNumCoordinates])",
                  "contact_jacobian", contact.gradient, contact.name);
    scalar_routine("dphi/dt of contact '" + contact.name + "' (0 unless it moves)",
                   "contact_offset", contact.time_derivative, contact.name);
    scalar_routine("restitution e of contact '" + contact.name + "' (1: absolutely elastic)",
                   "restitution", contact.restitution, contact.name);
    scalar_routine("normal velocity gamma = b . v + dphi/dt of contact '" + contact.name +
                       "' (< 0 when approaching)",
                   "normal_velocity", imp.normal_velocity_before, contact.name);

    std::vector<NamedOutput> before = {{"gamma0", imp.normal_velocity_before}};
    std::vector<NamedOutput> after;
    for (std::size_t i = 0; i < n_; ++i)
      after.push_back({"v_after_" + std::to_string(i), imp.velocities_after[i]});
    for (std::size_t a = 0; a < k_; ++a)
      after.push_back({"lambda_" + std::to_string(a), imp.multipliers[a]});
    after.push_back({"mu", imp.mu});
    after.push_back({"gamma_after", imp.normal_velocity_after});
    after.push_back({"det_ratio", imp.det_ratio});
    after.push_back({"normal_ratio", imp.normal_ratio});
    const CompiledRoutine r = compile_routine({before, after}, input_names(model_, "v0"),
                                              sym_.definitions.by_symbol, sym_.definitions.grouped);
    out_ << "// Absolutely elastic impact on contact '" << contact.name
         << "' (Kirgetov (1.3)-(1.6), " << strategy_text() << "):\n";
    if (sym_.strategy == Strategy::qr)
      out_ << "//   C = U W by MGS in <x, y> = x M^-1 y (W M^-1 W^T = diag d), t = b - sum_a "
              "(<W_a, t> / d_a) W_a,\n"
           << "//   R = -M^-1 t, mu = (1 + e) gamma0 / <t, t>, v = v0 + mu R, lambda = -mu U^-T c, "
              "c_a = <W_a, b> / d_a.\n";
    else if (sym_.strategy == Strategy::householder)
      out_
          << "//   H_c = I - beta_c v_c (M^-1 v_c)^T on the rows where column c of C^T is nonzero, "
             "C^T -> Rt\n"
          << "//   (Rt_cc = alpha_c), y = Rt^-1 (H b)_pivots, t = b - C^T y, R = -M^-1 t, "
             "mu = (1 + e) gamma0 / <t, t>,\n"
          << "//   v = v0 + mu R, lambda = -mu y.\n";
    else
      out_ << "//   a_ab = sum G_ai G_bi / m_i, a_b = sum G_bi b_i / m_i, A = det a, A_ab "
              "cofactors,\n"
           << "//   R_i = (sum A_ba/A G_ai a_b - b_i) / m_i, mu = (1 + e) gamma0 / sum m_i R_i^2,\n"
           << "//   v = v0 + mu R, lambda_a = -mu sum A_ba/A a_b.\n";
    out_ << "// Status: ok; not_approaching (gamma0 >= 0: velocities unchanged, mu = 0);\n"
         << "// degenerate (kNumCoordinates * conditioning * epsilon >= 1, or a NaN or overflow, "
            "gamma0 too) and\n"
         << "// non_finite_input leave *out untouched. conditioning = " << conditioning_text()
         << " with\n// d = A / prod a_aa and nr = sum m R^2 / (b M^-1 b), both in [0, 1] "
            "(degenerate unless > 0);\n// the relative error of v is about kNumCoordinates * "
            "conditioning * epsilon. The result holds\n// 1 / conditioning^2 (no square root "
            "here); out->conditioning() takes the root.\n"
         << "// Total ops: " << r.op_count << "\n"
         << "template <typename Scalar>\n"
         << "inline ::impactgen::ImpactStatus impact_" << contact.name << "("
         << all_parameters(routine_spec("impact"), false) << ") noexcept {\n"
         << kUsings << input_check();
    body(r, 0);
    out_ << "  if (!(gamma0 < Scalar(0))) {\n"
         << "    // NaN or +inf at finite inputs (a contact undefined there, or an overflow): no "
            "verdict\n"
         << "    if (!(gamma0 <= std::numeric_limits<Scalar>::max())) {\n"
         << "      return ::impactgen::ImpactStatus::degenerate;\n    }\n"
         << "    for (std::size_t i = 0; i < kNumCoordinates; ++i) out->velocities_after[i] = "
            "v0[i];\n"
         << "    for (std::size_t a = 0; a < kNumBilateralRows; ++a) out->multipliers[a] = "
            "Scalar(0);\n"
         << "    out->mu = Scalar(0);\n    out->normal_velocity_before = gamma0;\n"
         << "    out->normal_velocity_after = gamma0;\n    out->inverse_conditioning_squared = "
            "Scalar(1);\n"
         << "    return ::impactgen::ImpactStatus::not_approaching;\n  }\n";
    body(r, 1);
    out_ << "  const Scalar inverse_conditioning_squared = "
         << inverse_conditioning_squared_of("det_ratio", "normal_ratio") << ";\n"
         << "  // an output that overflowed makes the sum NaN (x * 0 is 0 only for a finite x)\n"
         << "  const Scalar overflow_probe = gamma0 * Scalar(0) + mu * Scalar(0) + gamma_after * "
            "Scalar(0) + inverse_conditioning_squared * Scalar(0)";
    for (std::size_t i = 0; i < n_; ++i) out_ << " + v_after_" << i << " * Scalar(0)";
    for (std::size_t a = 0; a < k_; ++a) out_ << " + lambda_" << a << " * Scalar(0)";
    out_ << ";\n  if (" << degenerate_test() << " ||\n      !(overflow_probe == Scalar(0))) {\n"
         << "    return ::impactgen::ImpactStatus::degenerate;\n  }\n";
    for (std::size_t i = 0; i < n_; ++i)
      out_ << "  out->velocities_after[" << i << "] = v_after_" << i << ";\n";
    for (std::size_t a = 0; a < k_; ++a)
      out_ << "  out->multipliers[" << a << "] = lambda_" << a << ";\n";
    out_ << "  out->mu = mu;\n  out->normal_velocity_before = gamma0;\n"
         << "  out->normal_velocity_after = gamma_after;\n"
         << "  out->inverse_conditioning_squared = inverse_conditioning_squared;\n"
         << "  return ::impactgen::ImpactStatus::ok;\n}\n\n";
  }

  // the branch of a set routine where no contact approaches: velocities and energy unchanged,
  // unless a normal velocity or the energy is NaN or overflows (then no verdict: degenerate, as
  // in the one-contact routines)
  void set_not_approaching(const std::string& name, std::size_t p) {
    out_ << "  if (";
    for (std::size_t j = 0; j < p; ++j)
      out_ << (j ? " && " : "") << "!(gamma0_" << j << " < Scalar(0))";
    out_ << ") {\n    const Scalar energy = kinetic_energy(v0, params);\n"
         << "    if (!(energy * Scalar(0)";
    for (std::size_t j = 0; j < p; ++j) out_ << " + gamma0_" << j << " * Scalar(0)";
    out_ << " == Scalar(0))) {\n      return ::impactgen::ImpactStatus::degenerate;\n    }\n"
         << "    *out = MultiImpactResult_" << name << "<Scalar>{};\n"
         << "    for (std::size_t i = 0; i < kNumCoordinates; ++i) {\n"
         << "      out->velocities_after[i] = v0[i];\n      out->velocities_inelastic[i] = v0[i];\n"
         << "    }\n";
    for (std::size_t j = 0; j < p; ++j)
      out_ << "    out->normal_velocity_before[" << j << "] = out->normal_velocity_after[" << j
           << "] = gamma0_" << j << ";\n";
    out_ << "    out->kinetic_energy_before = out->kinetic_energy_after = energy;\n"
         << "    return ::impactgen::ImpactStatus::not_approaching;\n  }\n";
  }

  // the two-phase law on a declared set of contacts
  void impact_set_routine(const SymbolicImpactSet& set) {
    const std::size_t p = set.contacts.size();
    std::vector<NamedOutput> before, after;
    for (std::size_t j = 0; j < p; ++j)
      before.push_back({"gamma0_" + std::to_string(j), set.normal_velocities_before[j]});
    for (std::size_t i = 0; i < n_; ++i)
      after.push_back({"u_free_" + std::to_string(i), set.u_free[i]});
    for (std::size_t j = 0; j < p; ++j)
      for (std::size_t i = 0; i < n_; ++i)
        after.push_back({"R_" + std::to_string(j) + "_" + std::to_string(i), set.R[j][i]});
    for (std::size_t j = 0; j < p; ++j)
      for (std::size_t l = j; l < p; ++l)
        after.push_back({"D_" + std::to_string(j) + "_" + std::to_string(l), set.delassus[j][l]});
    for (std::size_t j = 0; j < p; ++j) {
      after.push_back({"q1_" + std::to_string(j), set.q1[j]});
      after.push_back({"e_" + std::to_string(j), set.restitution[j]});
    }
    for (std::size_t i = 0; i < n_; ++i)
      after.push_back({"m_" + std::to_string(i), sym_.masses[i]});
    for (std::size_t j = 0; j < p; ++j)
      after.push_back({"nr_" + std::to_string(j), set.normal_ratios[j]});
    after.push_back({"det_ratio", set.det_ratio});
    const CompiledRoutine r = compile_routine({before, after}, input_names(model_, "v0"),
                                              sym_.definitions.by_symbol, sym_.definitions.grouped);
    const std::string P = std::to_string(p);
    out_ << "// ---- impact set '" << set.name << "':";
    for (std::size_t c : set.contacts) out_ << " " << model_.contacts[c].name;
    out_ << " ----\n\n"
         << "constexpr std::size_t kImpactSet_" << set.name << "[" << p << "] = {";
    for (std::size_t j = 0; j < p; ++j) out_ << (j ? ", " : "") << set.contacts[j];
    out_ << "};  // contact indices\n\n"
         << "template <typename Scalar>\nusing MultiImpactResult_" << set.name
         << " = ::impactgen::MultiImpactResult<Scalar, kNumCoordinates, " << p << ">;\n\n"
         << "// Two-phase impact law on the contacts of '" << set.name
         << "' closed at once (theory.md section 3):\n"
         << "// phase 1 inelastic LCP (D, q1), release w = u + P B^T (e lambda1), phase 2 Mayer "
            "LCP, by active-set\n"
         << "// enumeration (2^" << p << " sets, bounded time); projection: " << strategy_text()
         << ".\n// Status: ok; not_approaching (no contact approaches: velocities unchanged); "
            "degenerate\n// (kNumCoordinates * conditioning * epsilon >= 1, conditioning = "
         << conditioning_text()
         << " with\n// d = A / prod a_aa and nr the least normal ratio of the set's contacts; no "
            "active set solves\n// the LCP; or a NaN or overflow in any output, energies and "
            "normal velocities too) and\n// non_finite_input leave *out untouched.\n"
         << "// Total ops (before the LCP): " << r.op_count << "\n"
         << "template <typename Scalar>\n"
         << "inline ::impactgen::ImpactStatus impact_" << set.name << "(" << q_in << ", " << v0_in
         << ", " << p_in << ", MultiImpactResult_" << set.name << "<Scalar>* out) noexcept {\n"
         << kUsings << input_check();
    body(r, 0);
    set_not_approaching(set.name, p);
    body(r, 1);
    // the least strikeable contact bounds the accuracy of D (as nr does for one contact)
    out_ << "  Scalar normal_ratio = nr_0;\n";
    for (std::size_t j = 1; j < p; ++j)
      out_ << "  if (!(nr_" << j << " >= normal_ratio)) normal_ratio = nr_" << j
           << ";  // NaN too\n";
    out_ << "  const Scalar inverse_conditioning_squared = "
         << inverse_conditioning_squared_of("det_ratio", "normal_ratio") << ";\n"
         << "  if (" << degenerate_test() << ") {\n"
         << "    return ::impactgen::ImpactStatus::degenerate;\n  }\n";
    auto list = [&](const std::string& prefix, std::size_t count) {
      std::string s;
      for (std::size_t i = 0; i < count; ++i) s += (i ? ", " : "") + prefix + std::to_string(i);
      return s;
    };
    out_ << "  const Scalar u_free[kNumCoordinates] = {" << list("u_free_", n_) << "};\n"
         << "  const Scalar m[kNumCoordinates] = {" << list("m_", n_) << "};\n"
         << "  const Scalar gamma0[" << P << "] = {" << list("gamma0_", p) << "};\n"
         << "  const Scalar q1[" << P << "] = {" << list("q1_", p) << "};\n"
         << "  const Scalar e[" << P << "] = {" << list("e_", p) << "};\n"
         << "  const Scalar R[" << P << "][kNumCoordinates] = {";
    for (std::size_t j = 0; j < p; ++j)
      out_ << (j ? ", " : "") << "{" << list("R_" + std::to_string(j) + "_", n_) << "}";
    out_ << "};\n  const Scalar D[" << P << "][" << P << "] = {";
    for (std::size_t j = 0; j < p; ++j) {
      out_ << (j ? ", " : "") << "{";
      for (std::size_t l = 0; l < p; ++l)
        out_ << (l ? ", " : "") << "D_" << std::min(j, l) << "_" << std::max(j, l);
      out_ << "}";
    }
    out_ << "};\n"
         << "  return ::impactgen::two_phase_law(u_free, R, D, q1, e, m, gamma0, v0, out, "
            "inverse_conditioning_squared);\n}\n\n";
    impact_set_type(set);
  }

  // the set as a type with its sizes, contacts, result type and routine (in Model::ImpactSets)
  void impact_set_type(const SymbolicImpactSet& set) {
    const std::size_t p = set.contacts.size();
    out_ << "// Impact set '" << set.name << "' as a type (listed in Model::ImpactSets).\n"
         << "struct ImpactSet_" << set.name << " {\n"
         << "  static constexpr const char* kName = \"" << set.name << "\";\n"
         << "  static constexpr std::size_t kNumContacts = " << p << ";\n"
         << "  static constexpr std::size_t kContacts[kNumContacts] = {";
    for (std::size_t j = 0; j < p; ++j) out_ << (j ? ", " : "") << set.contacts[j];
    out_ << "};  // contact indices\n"
         << "  template <typename Scalar>\n  using Result = MultiImpactResult_" << set.name
         << "<Scalar>;\n"
         << "  template <typename Scalar>\n  static ::impactgen::ImpactStatus impact(" << q_in
         << ", " << v0_in << ", " << p_in << ", Result<Scalar>* out) noexcept {\n"
         << "    return impact_" << set.name << "(" << q_args << ", v0, params, out);\n  }\n"
         << "};\n\n";
  }

  void dispatch_routines() {
    out_ << "// ---- dispatch by contact index ----\n\n";
    for (const RoutineSpec& r : kRoutines) {
      if (!r.per_contact) continue;
      std::string cases;
      for (const auto& c : model_.contacts)
        cases +=
            substitute(kDispatchCaseTemplate, {{"contact", c.name},
                                               {"name", r.name},
                                               {"arguments", input_arguments(r, false, true)}});
      out_ << substitute(
          kDispatcherTemplate,
          {{"summary", r.summary},
           {"result", r.result},
           {"name", r.name},
           {"parameters", all_parameters(r, true)},
           {"cases", cases},
           {"after", *r.fallback ? std::string("  return ") + r.fallback + ";\n" : std::string()}});
    }
  }

  // the header's routines as static members of one type, so generic code (tests, benchmarks,
  // a controller's templates) can take a model as a template argument
  void model_type() {
    const std::string ns = "::" + model_.name + options_.suffix + "::";
    out_ << "// ---- the model as a type ----\n\n"
         << "// Every routine above as a static member: pass `Model` as a template argument.\n"
         << "struct Model {\n"
         << "  static constexpr const char* kName = \"" << model_.name << options_.suffix << "\";\n"
         << "  static constexpr const char* kStrategy = " << ns << "kStrategy;\n"
         << "  static constexpr bool kUsesTime = " << (model_.uses_time ? "true" : "false")
         << ";  // routines take t after q\n";
    for (const char* size :
         {"kNumCoordinates", "kNumConstraints", "kNumVelocityConstraints", "kNumBilateralRows",
          "kNumContacts", "kNumParameters", "kNumStateResiduals"})
      out_ << "  static constexpr std::size_t " << size << " = " << ns << size << ";\n";
    out_ << "  static constexpr std::size_t kNumImpactSets = " << sym_.impact_sets.size()
         << ";\n  using ImpactSets = ::impactgen::TypeList<";
    for (std::size_t s = 0; s < sym_.impact_sets.size(); ++s)
      out_ << (s ? ", " : "") << ns << "ImpactSet_" << sym_.impact_sets[s].name;
    out_ << ">;  // ImpactSet_<set> types\n";
    out_ << "  using Contact = " << ns << "Contact;\n"
         << "  static constexpr const char* const* kCoordinateNames = " << ns
         << "kCoordinateNames;\n"
         << "  static constexpr const char* const* kContactNames = " << ns << "kContactNames;\n"
         << "  template <typename Scalar>\n  using Parameters = " << ns << "Parameters<Scalar>;\n"
         << "  template <typename Scalar>\n  using ImpactResult = " << ns
         << "ImpactResult<Scalar>;\n";
    // Generic code calls every model alike: a model without moving constraints also takes t
    // after q (ignored), and a per-contact routine also takes the contact as its index.
    const std::string q_decl = "const Scalar q[kNumCoordinates]";
    // `text` with `with` in place of the first `from`
    const auto replaced = [](std::string text, const std::string& from, const std::string& with) {
      return text.replace(text.find(from), from.size(), with);
    };
    for (const RoutineSpec& r : kRoutines) {
      const std::string parameters = all_parameters(r, r.per_contact);
      const std::string arguments = input_arguments(r, r.per_contact, true);
      const auto forward = [&](const std::string& declared, const std::string& namespace_prefix,
                               const std::string& passed) {
        out_ << substitute(kForwardTemplate, {{"result", r.result},
                                              {"name", r.name},
                                              {"parameters", declared},
                                              {"namespace", namespace_prefix},
                                              {"arguments", passed}});
      };
      forward(parameters, ns, arguments);
      std::vector<std::pair<std::string, std::string>> forms = {{parameters, arguments}};
      if (!model_.uses_time && (r.inputs & kPositions)) {
        forward(replaced(parameters, q_decl, q_decl + ", const Scalar"), "", arguments);
        forms.emplace_back(replaced(parameters, q_decl, q_decl + ", const Scalar t"),
                           replaced(arguments, "q", "q, t"));
      }
      if (!r.per_contact) continue;
      for (const auto& [declared, passed] : forms)
        forward(replaced(declared, "Contact contact", "std::size_t contact"), "",
                replaced(passed, "contact", "static_cast<Contact>(contact)"));
    }
    out_ << "};\n\n";
  }

  const Model& model_;
  const SymbolicModel& sym_;
  const EmitOptions& options_;
  const std::size_t n_, k_;  // coordinates, bilateral rows (holonomic + nonholonomic)
  const std::string q_in;    // the configuration inputs: q, and t for moving constraints
  const std::string q_args;  // the same as call arguments
  std::ostringstream out_;
};

}  // namespace

std::string emit_header(const Model& model, const SymbolicModel& symbolic,
                        const EmitOptions& options) {
  return HeaderWriter(model, symbolic, options).write();
}

}  // namespace impactgen
