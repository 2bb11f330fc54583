// @file write_oracle_cases.cpp: the printer oracle's build-time writer. It parses expressions
// with the model parser (parse_expression): the regression file's, then random ones
// (random_expression.hpp, fixed seed); differentiates them as the symbolic stage does
// (real_derivative); builds from each a routine of the shapes the generated headers print (the
// value, then in a second phase the gradient, the normal velocity and an impact-like update
// v - 2 (n.v) n / (n.n), with the gradient and those sums as definitions, some grouped, in every
// other case); prints it with compile_routine as header_emitter does; and writes C++ translation
// units holding the routines, their admissible points and, per output and point, the 50-digit
// reference and the error bounds (reference_bound.hpp). Deterministic: the same text on every
// run for the same arguments.
//
// usage: write_oracle_cases --cases N --seed S --chunks C --regressions FILE --out DIR
#include <cln/rational.h>
#include <cln/real.h>
#include <ginac/ginac.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "impactgen/codegen/expression_dag.hpp"
#include "impactgen/codegen/header_text_passes.hpp"
#include "impactgen/model/expression_checks.hpp"
#include "impactgen/model/expression_parser.hpp"
#include "impactgen/support/decimal_text.hpp"
#include "impactgen/support/text_escape.hpp"
#include "oracle_case.hpp"
#include "random_expression.hpp"
#include "reference_bound.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::realsymbol;
using printer_oracle::kCoordinates;
using printer_oracle::kParameters;
using printer_oracle::kPrecisions;
using printer_oracle::kUnitRoundoff;
using printer_oracle::SplitMix;

// the test's bound is kSafetyFactor times the running error bound (reference_bound.hpp), plus
// the rounding of the reference to long double
constexpr double kSafetyFactor = 2;
constexpr std::size_t kRandomPoints = 3, kRegressionPoints = 8;  // admissible points kept
constexpr int kRandomTries = 16, kRegressionTries = 200;         // points drawn at most
constexpr int kDepth = 4;                                        // of a random expression
constexpr std::size_t kAttemptsPerCase = 20;                     // random texts per case asked
// a point is refused where an output's double bound exceeds this relative to 1 + |value|
// (a meaningless comparison) or an output exceeds kMaxValue
constexpr double kMaxRelativeBound = 1e-6, kMaxValue = 1e8;

// the oracle's variables and how the printed code reads them
struct Symbols {
  std::array<realsymbol, kCoordinates> q{realsymbol("x"), realsymbol("y"), realsymbol("z")};
  std::array<realsymbol, kCoordinates> v{realsymbol("vx"), realsymbol("vy"), realsymbol("vz")};
  std::array<realsymbol, kParameters> params{realsymbol("k"), realsymbol("l"), realsymbol("m1"),
                                             realsymbol("m2"), realsymbol("c")};

  // the names an expression's text may use
  impactgen::SymbolMap names() const {
    impactgen::SymbolMap out;
    for (const realsymbol& s : q) out.emplace(s.get_name(), s);
    for (const realsymbol& s : params) out.emplace(s.get_name(), s);
    return out;
  }
  // the C++ text of each input, as header_emitter's input_names writes it
  impactgen::InputNames inputs() const {
    impactgen::InputNames out;
    for (std::size_t i = 0; i < kCoordinates; ++i) {
      out[q[i]] = "q[" + std::to_string(i) + "]";
      out[v[i]] = "v[" + std::to_string(i) + "]";
    }
    for (const realsymbol& s : params) out[s] = "params." + s.get_name();
    return out;
  }
};

// one case's routine: what compile_routine takes, and a name per output
struct RoutineSpec {
  std::vector<std::vector<impactgen::NamedOutput>> phases;
  GiNaC::exmap definitions;
  GiNaC::exset grouped;
  std::vector<std::string> output_names;
  std::vector<ex> outputs;  // flattened, in output order
};

// the value of phi, then its gradient, normal velocity and impact-like update (see the file
// comment); with_definitions: the gradient and the sums as definitions, each grouped or not
RoutineSpec build_routine(const ex& phi, const Symbols& s, bool with_definitions, SplitMix& rng) {
  RoutineSpec r;
  std::array<ex, kCoordinates> gradient;
  ex normal_velocity = 0, norm2 = 0, norm2_value = 0;
  for (std::size_t i = 0; i < kCoordinates; ++i) {
    const ex d = impactgen::real_derivative(phi, s.q[i]);
    norm2_value += GiNaC::pow(d, 2);
    if (with_definitions) {
      const realsymbol g("grad_" + s.q[i].get_name());
      r.definitions[g] = d;
      if (rng.chance(1, 2)) r.grouped.insert(g);
      gradient[i] = g;
    } else {
      gradient[i] = d;
    }
    normal_velocity += gradient[i] * s.v[i];
    norm2 += GiNaC::pow(gradient[i], 2);
  }
  if (with_definitions) {
    const realsymbol nv("normal_velocity"), n2("gradient_norm2");
    r.definitions[nv] = normal_velocity;
    r.definitions[n2] = norm2;
    if (rng.chance(1, 2)) r.grouped.insert(nv);
    if (rng.chance(1, 2)) r.grouped.insert(n2);
    normal_velocity = nv;
    norm2 = n2;
  }
  auto add = [&](std::size_t phase, const std::string& name, const ex& value) {
    r.phases[phase].push_back({"_out" + std::to_string(r.outputs.size()), value});
    r.output_names.push_back(name);
    r.outputs.push_back(value);
  };
  r.phases.resize(2);
  add(0, "phi", phi);
  for (std::size_t i = 0; i < kCoordinates; ++i) add(1, "dphi/d" + s.q[i].get_name(), gradient[i]);
  add(1, "normal velocity", normal_velocity);
  if (!norm2_value.is_zero())
    for (std::size_t i = 0; i < kCoordinates; ++i)
      add(1, "impact v" + s.q[i].get_name(), s.v[i] - 2 * normal_velocity * gradient[i] / norm2);
  return r;
}

// a drawn input point: the exact substitution and the numerators over 16 of each input
struct DrawnPoint {
  GiNaC::exmap values;
  std::array<long, kCoordinates> q{}, v{};
  std::array<long, kParameters> params{};
};

// coordinates and velocities in [-3, 3], parameters in (0, 4], all multiples of 1/16 (exact in
// every precision)
DrawnPoint draw_point(SplitMix& rng, const Symbols& s) {
  DrawnPoint p;
  auto signed_sixteenths = [&](long lowest) {
    const long n = lowest + static_cast<long>(rng.below(static_cast<std::uint64_t>(49 - lowest)));
    return rng.chance(1, 2) ? -n : n;
  };
  for (std::size_t i = 0; i < kCoordinates; ++i) {
    p.q[i] = signed_sixteenths(1);
    p.v[i] = signed_sixteenths(0);
    p.values[s.q[i]] = numeric(p.q[i], 16);
    p.values[s.v[i]] = numeric(p.v[i], 16);
  }
  for (std::size_t i = 0; i < kParameters; ++i) {
    p.params[i] = 1 + static_cast<long>(rng.below(64));
    p.values[s.params[i]] = numeric(p.params[i], 16);
  }
  return p;
}

// one admissible point with the reference and bounds of every output
struct CheckedPoint {
  DrawnPoint point;
  std::vector<printer_oracle::BoundedValue> outputs;
};

// the point's references when every output is admissible there
std::optional<CheckedPoint> check_point(const DrawnPoint& point, const RoutineSpec& r) {
  printer_oracle::ReferenceEvaluator evaluator(point.values, r.definitions);
  CheckedPoint out{point, {}};
  for (const ex& e : r.outputs) {
    auto value = evaluator.evaluate(e);
    if (!value) return std::nullopt;
    const double m = std::abs(value->value.to_double());
    if (m > kMaxValue || value->error[0] > kMaxRelativeBound * (1 + m)) return std::nullopt;
    out.outputs.push_back(*value);
  }
  return out;
}

// a C++ string literal
std::string cxx_string(const std::string& text) {
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (ch == '\n') {
      out += "\\n";
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

// a 50-digit value as a long double literal (30 significant digits: the rounding to long double
// is the only error)
std::string long_double_literal(const numeric& value) {
  if (value.is_zero()) return "0.0L";
  const cln::cl_R real = cln::the<cln::cl_R>(value.to_cl_N());
  return impactgen::decimal_literal(numeric(cln::cl_N(cln::rational(real))), 30) + "L";
}

// a bound as a long double literal, rounded up to 4 significant digits: the bound's last bits
// follow GiNaC's term order (which sums its double arithmetic adds first), 4 digits do not, so
// the written file is the same on every run (the 1e-9 below the grid is far below the safety
// factor)
std::string bound_literal(double bound) {
  if (bound == 0) return "0.0L";
  const int exponent = static_cast<int>(std::floor(std::log10(bound))) - 3;
  const double scaled = bound / std::pow(10.0, exponent);
  const long long digits = static_cast<long long>(std::ceil(scaled - 1e-9));
  return std::to_string(digits) + "e" + std::to_string(exponent) + "L";
}

// one case ready to write
struct WrittenCase {
  std::string text, origin, code;
  std::vector<std::string> output_names;
  std::vector<CheckedPoint> points;
};

// the routine's body as header_emitter's array_routine writes it: locals, then out[i]
std::string routine_body(const impactgen::CompiledRoutine& compiled) {
  std::string body;
  for (std::size_t p = 0; p < compiled.phases.size(); ++p) {
    if (p) body += "  // phase " + std::to_string(p) + "\n";
    for (const impactgen::Statement& st : compiled.phases[p]) {
      if (st.lhs.rfind("_out", 0) == 0)
        body += "  out[" + st.lhs.substr(4) + "] = " + st.rhs + ";\n";
      else
        body += "  const Scalar " + st.lhs + " = " + st.rhs + ";\n";
    }
  }
  return body;
}

// The case of one expression: nullopt when the parser refuses it (error set) or no point drawn
// is admissible (error empty). Throws when compile_routine fails on an expression the checker
// would accept: a printer bug.
std::optional<WrittenCase> make_case(const std::string& text, const std::string& origin,
                                     const std::string& file, impactgen::SourcePos pos,
                                     const Symbols& s, bool with_definitions, std::size_t wanted,
                                     int tries, SplitMix& rng, std::string& error) {
  const impactgen::SymbolMap names = s.names();
  impactgen::ExpressionContext context;
  context.symbols = &names;
  impactgen::Diagnostics diags(file);
  const auto phi = impactgen::parse_expression(text, pos, context, diags);
  if (!phi) {
    error = impactgen::Diagnostics::format(diags.items().front());
    return std::nullopt;
  }
  const std::string where =
      file + ":" + std::to_string(pos.line) + ":" + std::to_string(pos.column) + ": error: ";
  RoutineSpec routine;
  try {
    routine = build_routine(*phi, s, with_definitions, rng);
    for (const ex& e : routine.outputs) {
      const ex expanded = e.subs(routine.definitions).subs(routine.definitions);
      const std::string obstacle = impactgen::code_generation_obstacle(expanded);
      if (!obstacle.empty()) {
        error = where + "the checker refuses it: its routine " + obstacle;
        return std::nullopt;
      }
    }
  } catch (const std::exception& x) {  // a derivative with a pole everywhere: refused too
    error = where + "the checker refuses it: its derivatives " + x.what();
    return std::nullopt;
  }
  WrittenCase out{text, origin, "", routine.output_names, {}};
  for (int t = 0; t < tries && out.points.size() < wanted; ++t)
    if (auto checked = check_point(draw_point(rng, s), routine)) out.points.push_back(*checked);
  if (out.points.empty()) return std::nullopt;
  const impactgen::CompiledRoutine compiled =
      impactgen::compile_routine(routine.phases, s.inputs(), routine.definitions, routine.grouped);
  out.code = routine_body(compiled);
  return out;
}

// the C++ text of one case
std::string case_text(const WrittenCase& c, std::size_t id) {
  const std::string n = std::to_string(id);
  std::ostringstream out;
  out << "// " << c.origin << ": " << impactgen::comment_safe(c.text) << "\n"
      << "template <typename Scalar>\nvoid routine_" << n
      << "([[maybe_unused]] const Scalar* q, [[maybe_unused]] const Scalar* v,\n"
      << "    [[maybe_unused]] const Params<Scalar>& params, Scalar* out) {\n"
      << impactgen::kMathUsings << c.code << "}\n";
  out << "const char* const names_" << n << "[] = {";
  for (std::size_t i = 0; i < c.output_names.size(); ++i)
    out << (i ? ", " : "") << cxx_string(c.output_names[i]);
  out << "};\nconst Point points_" << n << "[] = {\n";
  auto sixteenths = [](auto const& values) {
    std::string s = "{";
    for (std::size_t i = 0; i < values.size(); ++i)
      s += (i ? ", " : "") + std::to_string(values[i]) + ".0L / 16";
    return s + "}";
  };
  for (const CheckedPoint& p : c.points)
    out << "    {" << sixteenths(p.point.q) << ", " << sixteenths(p.point.v) << ", "
        << sixteenths(p.point.params) << "},\n";
  out << "};\nconst Expected expected_" << n << "[] = {\n";
  for (const CheckedPoint& p : c.points) {
    for (const printer_oracle::BoundedValue& o : p.outputs) {
      const double rounding = kUnitRoundoff[1] * std::abs(o.value.to_double());
      out << "    {" << long_double_literal(o.value);
      for (std::size_t q = 0; q < kPrecisions; ++q)
        out << ", " << bound_literal(kSafetyFactor * o.error[q] + rounding);
      out << "},\n";
    }
  }
  out << "};\n\n";
  return out.str();
}

// the entry of one case in its chunk's table
std::string case_entry(const WrittenCase& c, std::size_t id) {
  const std::string n = std::to_string(id);
  return "    {" + cxx_string(c.text) + ", " + cxx_string(c.origin) + ", " + cxx_string(c.code) +
         ", &routine_" + n + "<double>, &routine_" + n + "<long double>, " +
         std::to_string(c.output_names.size()) + ", names_" + n + ", " +
         std::to_string(c.points.size()) + ", points_" + n + ", expected_" + n + "},\n";
}

constexpr const char* kBanner =
    "// Generated by write_oracle_cases (tests/generator/codegen/printer_oracle/). DO NOT EDIT.\n";

// writes `text` to `path`; false on failure
bool write_file(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  return static_cast<bool>(file);
}

// the command-line arguments
struct Arguments {
  std::size_t cases = 0, chunks = 1;
  std::uint64_t seed = 0;
  std::string regressions, out;
};

// parses --cases N --seed S --chunks C --regressions FILE --out DIR; nullopt on a bad one
std::optional<Arguments> parse_arguments(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--cases")
      a.cases = std::stoul(value);
    else if (key == "--seed")
      a.seed = std::stoull(value);
    else if (key == "--chunks")
      a.chunks = std::max<std::size_t>(1, std::stoul(value));
    else if (key == "--regressions")
      a.regressions = value;
    else if (key == "--out")
      a.out = value;
    else
      return std::nullopt;
  }
  if (argc % 2 != 1 || a.regressions.empty() || a.out.empty()) return std::nullopt;
  return a;
}

// the counts the index reports
struct Counts {
  std::size_t regressions_read = 0, regressions_written = 0;
  std::size_t random_written = 0, refused = 0, inadmissible = 0;
};

// the cases of the regression file: every line an expression (# comments); each must parse
// (else false, the error printed); one without an admissible point is kept without points, and
// the test fails on it
bool add_regression_cases(const Arguments& args, const Symbols& symbols, SplitMix& rng,
                          std::vector<WrittenCase>& cases, Counts& counts) {
  std::ifstream regressions(args.regressions);
  if (!regressions) {
    std::cerr << args.regressions << ": error: cannot read the regression file\n";
    return false;
  }
  std::string line;
  const std::string file_name = args.regressions.substr(args.regressions.rfind('/') + 1);
  for (std::uint32_t number = 1; std::getline(regressions, line); ++number) {
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    ++counts.regressions_read;
    std::string error;
    const std::string origin = file_name + ":" + std::to_string(number);
    auto c = make_case(line, origin, args.regressions, {number, 1}, symbols,
                       counts.regressions_read % 2 == 0, kRegressionPoints, kRegressionTries, rng,
                       error);
    if (!c && !error.empty()) {
      std::cerr << error << "\n";
      return false;
    }
    if (!c) {
      std::cerr << args.regressions << ":" << number << ":1: warning: no admissible point found\n";
      c = WrittenCase{line, origin, "", {}, {}};
    }
    cases.push_back(std::move(*c));
  }
  counts.regressions_written = cases.size();
  return true;
}

// random cases until args.cases have an admissible point (at most kAttemptsPerCase texts each)
void add_random_cases(const Arguments& args, const Symbols& symbols, SplitMix& rng,
                      std::vector<WrittenCase>& cases, Counts& counts) {
  for (std::size_t attempt = 0;
       counts.random_written < args.cases && attempt < kAttemptsPerCase * args.cases; ++attempt) {
    const std::string text = printer_oracle::random_expression(rng, kDepth);
    std::string error;
    auto c = make_case(
        text,
        "random case " + std::to_string(attempt) + " (seed " + std::to_string(args.seed) + ")",
        "random", {1, 1}, symbols, attempt % 2 == 1, kRandomPoints, kRandomTries, rng, error);
    if (!c) {
      ++(error.empty() ? counts.inadmissible : counts.refused);
      continue;
    }
    cases.push_back(std::move(*c));
    ++counts.random_written;
  }
}

// writes the chunks (cases dealt round-robin) and the index; false when a file cannot be written
bool write_cases(const Arguments& args, const std::vector<WrittenCase>& cases,
                 const Counts& counts) {
  std::vector<std::string> chunks(args.chunks), entries(args.chunks);
  std::vector<std::size_t> sizes(args.chunks, 0);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::size_t k = i % args.chunks;
    if (cases[i].points.empty()) {
      entries[k] += "    {" + cxx_string(cases[i].text) + ", " + cxx_string(cases[i].origin) +
                    ", \"\", nullptr, nullptr, 0, nullptr, 0, nullptr, nullptr},\n";
    } else {
      chunks[k] += case_text(cases[i], i);
      entries[k] += case_entry(cases[i], i);
    }
    ++sizes[k];
  }
  std::string index =
      std::string(kBanner) + "#include \"oracle_case.hpp\"\n\nnamespace printer_oracle {\n";
  std::string table;
  for (std::size_t k = 0; k < args.chunks; ++k) {
    const std::string name = "kChunk" + std::to_string(k);
    const std::string text = std::string(kBanner) +
                             "#include <cmath>\n\n#include \"oracle_case.hpp\"\n\n"
                             "namespace printer_oracle {\nnamespace {\n\n" +
                             chunks[k] + "}  // namespace\n\nextern const Case " + name + "[];\n" +
                             "const Case " + name + "[] = {\n" + entries[k] +
                             (sizes[k] ? "" : "    {},\n") + "};\n}  // namespace printer_oracle\n";
    if (!write_file(args.out + "/printer_oracle_chunk" + std::to_string(k) + ".cpp", text))
      return false;
    index += "extern const Case " + name + "[];\n";
    table += "      {" + name + ", " + std::to_string(sizes[k]) + "},\n";
  }
  index += "\nconst CaseIndex& case_index() {\n  static const CaseChunk chunks[] = {\n" + table +
           "  };\n  static const CaseIndex index{chunks, " + std::to_string(args.chunks) + ", " +
           std::to_string(args.cases) + ", " + std::to_string(counts.random_written) + ", " +
           std::to_string(counts.regressions_read) + ", " +
           std::to_string(counts.regressions_written) + ", " + std::to_string(args.seed) +
           "ULL};\n  return index;\n}\n\n}  // namespace printer_oracle\n";
  return write_file(args.out + "/printer_oracle_index.cpp", index);
}

}  // namespace

// writes the chunks and the index (see the file comment); 1 on bad arguments or input
int main(int argc, char** argv) {
  std::optional<Arguments> args;
  try {
    args = parse_arguments(argc, argv);
  } catch (const std::exception&) {
  }
  if (!args) {
    std::cerr << "usage: write_oracle_cases --cases N --seed S --chunks C --regressions FILE "
                 "--out DIR\n";
    return 1;
  }
  const Symbols symbols;
  std::vector<WrittenCase> cases;
  Counts counts;
  // the random cases draw from their own generator: a line added to the regression file does
  // not change them ("random case N (seed S)" stays reproducible)
  SplitMix regression_rng(args->seed ^ 0x5eed5eed5eed5eedULL), rng(args->seed);
  if (!add_regression_cases(*args, symbols, regression_rng, cases, counts)) return 1;
  add_random_cases(*args, symbols, rng, cases, counts);
  if (!write_cases(*args, cases, counts)) {
    std::cerr << args->out << ": error: cannot write the cases\n";
    return 1;
  }
  std::cout << "printer oracle: " << counts.random_written << " random cases (seed " << args->seed
            << "; " << counts.refused << " texts refused by the parser or checker, "
            << counts.inadmissible << " without an admissible point), "
            << counts.regressions_written << " regression cases\n";
  return 0;
}
