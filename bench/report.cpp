// @file report.cpp: impactgen_report, the benchmark report. Reads the Google Benchmark JSON of
// impactgen_bench, the CSV of impactgen_error_sweep and the generation records of the sympy peer
// (<stem>_sympy.json of bench/sympy_closed_form.py), writes docs/benchmarks.md (tables), one
// SVG per model (time per impact against error over the hard cases) and the README's headline
// table between its markers. scripts/report.sh runs the whole chain.
//
//   impactgen_report --bench BENCH.json --sweep SWEEP.csv --markdown docs/benchmarks.md
//                    --svg-dir docs/benchmarks [--readme README.md] [--command "..."]
//                    [--revision REV] [--models-dir models] [--sympy-dir DIR]
//
// Timings are the median over the repetitions of the CPU time per iteration (one impact).
// Errors are rel_error = |v - v_ref|_M / |v0|_M from the sweep, over the rows whose status is
// ok; u is the unit roundoff of the row's scalar (2^-53 double, 2^-24 float).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kCondLimit = 1e6;  // the accuracy target covers hard cases with cond(J) <= this
constexpr const char* kCondLimitText = "1e6";
constexpr double kErrorTarget = 10;  // ... and asks for rel_error <= 10 cond(J) u
constexpr double kSpeedTarget = 10;  // default generated >= 10x the dynamic generic path
constexpr const char* kSpeedModel = "double_pendulum_wall";
constexpr double kEigenTarget = 20;  // issue 9: default >= 20x Eigen with dynamic sizes
constexpr const char* kBeginMarker = "<!-- benchmarks:headline:begin -->";
constexpr const char* kEndMarker = "<!-- benchmarks:headline:end -->";

// printf into a std::string (not inlined: GCC 12 would check the sizing call's format against
// the literal and warn of a truncation that cannot happen)
template <class... A>
[[gnu::noinline]] std::string format(const char* fmt, A... args) {
  const int size = std::snprintf(nullptr, 0, fmt, args...);
  std::string out(static_cast<std::size_t>(size) + 1, '\0');
  std::snprintf(out.data(), out.size(), fmt, args...);
  out.resize(static_cast<std::size_t>(size));
  return out;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

double unit_roundoff(const std::string& scalar) {
  return scalar == "float" ? std::ldexp(1.0, -24) : std::ldexp(1.0, -53);
}

// ---------------------------------------------------------------------------------------------
// Inputs.

struct Timing {
  double ns = kNaN;  // median CPU time per iteration
  std::map<std::string, double> counters;
};

struct Bench {
  nlohmann::json context;
  std::map<std::string, Timing> runs;  // by run name
  int repetitions = 1;

  const Timing* find(const std::string& name) const {
    const auto it = runs.find(name);
    return it == runs.end() || !std::isfinite(it->second.ns) ? nullptr : &it->second;
  }
  double ns(const std::string& name) const {
    const Timing* t = find(name);
    return t ? t->ns : kNaN;
  }
  double counter(const std::string& name, const std::string& key) const {
    const Timing* t = find(name);
    if (t == nullptr) return kNaN;
    const auto it = t->counters.find(key);
    return it == t->counters.end() ? kNaN : it->second;
  }
};

double to_ns(double value, const std::string& unit) {
  if (unit == "us") return value * 1e3;
  if (unit == "ms") return value * 1e6;
  if (unit == "s") return value * 1e9;
  return value;
}

Bench read_bench(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  // Google Benchmark writes NaN / inf for statistics of constant counters (a cv of 0 / 0),
  // which JSON has no literal for: read them as null
  std::string text = buffer.str();
  for (const char* bad : {": NaN", ": -NaN", ": nan", ": -nan", ": inf", ": -inf"}) {
    for (std::size_t pos = text.find(bad); pos != std::string::npos; pos = text.find(bad, pos))
      text.replace(pos, std::string(bad).size(), ": null");
  }
  const nlohmann::json json = nlohmann::json::parse(text);
  static const std::set<std::string> fields = {"name",
                                               "family_index",
                                               "per_family_instance_index",
                                               "run_name",
                                               "run_type",
                                               "repetitions",
                                               "repetition_index",
                                               "threads",
                                               "iterations",
                                               "real_time",
                                               "cpu_time",
                                               "time_unit",
                                               "aggregate_name",
                                               "aggregate_unit",
                                               "items_per_second",
                                               "error_occurred",
                                               "error_message"};
  Bench bench;
  bench.context = json.at("context");
  // the median aggregate where there are repetitions, else the single iteration run
  std::map<std::string, Timing> single;
  for (const auto& b : json.at("benchmarks")) {
    if (b.value("error_occurred", false)) continue;
    const std::string run = b.at("run_name");
    const std::string type = b.value("run_type", "iteration");
    const bool median = type == "aggregate" && b.value("aggregate_name", "") == "median";
    if (type == "aggregate" && !median) continue;
    Timing t;
    t.ns = to_ns(b.at("cpu_time").get<double>(), b.value("time_unit", "ns"));
    for (const auto& [key, value] : b.items())
      if (!fields.count(key) && value.is_number()) t.counters[key] = value.get<double>();
    bench.repetitions = std::max(bench.repetitions, b.value("repetitions", 1));
    if (median) {
      bench.runs[run] = t;
    } else if (!single.count(run)) {
      single[run] = t;
    }
  }
  for (const auto& [run, t] : single)
    if (!bench.runs.count(run)) bench.runs[run] = t;
  return bench;
}

struct SweepRow {
  std::string model, family, method, scalar, status;
  double parameter = kNaN, cond_j = kNaN, cond_a = kNaN, rel_error = kNaN;
};

std::vector<SweepRow> read_sweep(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line, ',');
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  for (const char* name : {"model", "family", "parameter", "method", "scalar", "cond_j", "cond_a",
                           "rel_error", "status"})
    if (!column.count(name)) throw std::runtime_error(path + ": no column " + name);
  std::vector<SweepRow> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line, ',');
    if (f.size() < header.size()) throw std::runtime_error(path + ": short line: " + line);
    auto number = [&](const char* name) { return std::strtod(f[column[name]].c_str(), nullptr); };
    SweepRow r;
    r.model = f[column["model"]];
    r.family = f[column["family"]];
    r.method = f[column["method"]];
    r.scalar = f[column["scalar"]];
    r.status = f[column["status"]];
    r.parameter = number("parameter");
    r.cond_j = number("cond_j");
    r.cond_a = number("cond_a");
    r.rel_error = number("rel_error");
    rows.push_back(r);
  }
  return rows;
}

// The generation record of one model's sympy peer (<stem>_sympy.json).
struct SympyRecord {
  bool available = false;
  std::string reason;         // why not, when unavailable
  double ops = kNaN;          // `// Total ops` of impact_sympy
  double cpu_seconds = kNaN;  // parsing to printing, without starting Python and importing sympy
  double import_seconds = kNaN;
  std::string version;
};

// every <stem>_sympy.json of dir, by stem
std::map<std::string, SympyRecord> read_sympy_records(const std::string& dir) {
  std::map<std::string, SympyRecord> records;
  const std::string suffix = "_sympy.json";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= suffix.size() ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    std::ifstream in(entry.path());
    const nlohmann::json json = nlohmann::json::parse(in);
    SympyRecord r;
    r.available = json.at("available").get<bool>();
    r.reason = json.value("reason", "");
    if (json.at("ops").is_number()) r.ops = json.at("ops").get<double>();
    r.cpu_seconds = json.at("generation_cpu_seconds").get<double>();
    r.import_seconds = json.value("import_cpu_seconds", kNaN);
    r.version = json.value("sympy_version", "");
    records[name.substr(0, name.size() - suffix.size())] = r;
  }
  return records;
}

// ---------------------------------------------------------------------------------------------
// Error statistics over the hard cases of one (model, method, scalar).

struct ErrorStats {
  int cases = 0;
  int not_ok = 0;              // status other than ok (no error to compare)
  std::vector<double> errors;  // rel_error of the ok cases, sorted
  int bound_cases = 0;         // cases with cond(J) <= kCondLimit
  int bound_not_ok = 0;        // ... whose status is not ok
  int bound_violations = 0;    // ... ok with rel_error > kErrorTarget cond(J) u
  double worst_ratio = kNaN;   // max rel_error / (cond(J) u) over the ok ones

  double median() const {
    if (errors.empty()) return kNaN;
    const std::size_t m = errors.size() / 2;
    return errors.size() % 2 ? errors[m] : 0.5 * (errors[m - 1] + errors[m]);
  }
  double worst() const { return errors.empty() ? kNaN : errors.back(); }
  bool target_met() const { return bound_cases > 0 && bound_not_ok == 0 && bound_violations == 0; }
};

using StatsKey = std::tuple<std::string, std::string, std::string>;  // model, method, scalar

// by (model, method, scalar), or with by_family by ("model / family", method, scalar)
std::map<StatsKey, ErrorStats> error_stats(const std::vector<SweepRow>& rows, bool by_family) {
  std::map<StatsKey, ErrorStats> stats;
  for (const SweepRow& r : rows) {
    ErrorStats& s = stats[{by_family ? r.model + " / " + r.family : r.model, r.method, r.scalar}];
    ++s.cases;
    const bool ok = r.status == "ok" && std::isfinite(r.rel_error);
    if (!ok) ++s.not_ok;
    if (ok) s.errors.push_back(r.rel_error);
    if (r.cond_j <= kCondLimit) {
      ++s.bound_cases;
      if (!ok) {
        ++s.bound_not_ok;
      } else {
        const double ratio = r.rel_error / (r.cond_j * unit_roundoff(r.scalar));
        if (ratio > kErrorTarget) ++s.bound_violations;
        if (!(ratio <= s.worst_ratio)) s.worst_ratio = ratio;
      }
    }
  }
  for (auto& [key, s] : stats) std::sort(s.errors.begin(), s.errors.end());
  return stats;
}

// ---------------------------------------------------------------------------------------------
// Names and formatting.

struct MethodInfo {
  const char* key;
  const char* label;
};

// one-contact methods in table order
const std::vector<MethodInfo>& methods() {
  static const std::vector<MethodInfo> list = {
      {"generated_cofactor", "generated, cofactor"},
      {"generated_qr", "generated, qr"},
      {"generic_qr_fixed", "generic QR, fixed sizes"},
      {"generic_qr_dynamic", "generic QR, dynamic sizes"},
      {"dense_kkt_lu", "dense KKT, FullPivLU"},
      {"dense_kkt_partial_lu", "dense KKT, PartialPivLU"},
      {"sympy", "sympy closed form"},
  };
  return list;
}

std::string label_of(const std::string& method) {
  for (const MethodInfo& m : methods())
    if (method == m.key) return m.label;
  if (method == "generated_default") return "generated, default";
  return method;
}

std::string fmt_ns(double ns) {
  if (!std::isfinite(ns)) return "–";
  if (ns < 100) return format("%.1f ns", ns);
  if (ns < 1e5) return format("%.0f ns", ns);
  return format("%.2f ms", ns / 1e6);
}

std::string fmt_ratio(double r) { return std::isfinite(r) ? format("%.1fx", r) : "–"; }
std::string fmt_err(double e) { return std::isfinite(e) ? format("%.1e", e) : "–"; }
std::string fmt_count(double c) { return std::isfinite(c) ? format("%.0f", c) : "–"; }

// "a | b | c" as a Markdown table row
std::string row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out += " " + c + " |";
  return out + "\n";
}

std::string table_head(const std::vector<std::string>& cells) {
  std::string out = row(cells) + "|";
  for (std::size_t i = 0; i < cells.size(); ++i) out += i == 0 ? "---|" : "---:|";
  return out + "\n";
}

// ---------------------------------------------------------------------------------------------
// What the report is about.

struct ModelInfo {
  std::string contact;           // the benchmarked (first) contact
  std::string default_strategy;  // cofactor or qr (auto)
  double coordinates = kNaN, bilateral_rows = kNaN;
  std::vector<std::string> sets;
};

struct Report {
  Bench bench;
  std::vector<SweepRow> sweep;
  std::map<StatsKey, ErrorStats> stats;
  std::map<StatsKey, ErrorStats> family_stats;  // keyed by "model / family"
  std::map<std::string, ModelInfo> models;      // every model with one-contact timings
  std::string command;
  std::string revision;    // of the sources measured
  std::string models_dir;  // models/, to tell the hard-case models (models/hard/) apart
  std::map<std::string, SympyRecord> sympy;  // the peer's generation records, by model

  // the model's name, marked when it is a hard-case model (models/hard/<model>.toml)
  std::string model_cell(const std::string& model) const {
    if (models_dir.empty()) return model;
    const std::filesystem::path dir(models_dir);
    return std::filesystem::exists(dir / (model + ".toml")) ||
                   !std::filesystem::exists(dir / "hard" / (model + ".toml"))
               ? model
               : model + " (hard/)";
  }

  std::string impact_name(const std::string& model, const std::string& method,
                          const std::string& scalar) const {
    const ModelInfo& info = models.at(model);
    const std::string m =
        method == "generated_default" ? "generated_" + info.default_strategy : method;
    return "impact/" + model + "/" + info.contact + "/" + m + "/" + scalar;
  }
  double impact_ns(const std::string& model, const std::string& method,
                   const std::string& scalar) const {
    return bench.ns(impact_name(model, method, scalar));
  }
  // speed-up of method against generic_qr_dynamic in the same scalar
  double speedup(const std::string& model, const std::string& method,
                 const std::string& scalar) const {
    return impact_ns(model, "generic_qr_dynamic", scalar) / impact_ns(model, method, scalar);
  }
  // the sweep statistics of the model's default generated routine (generated_default rows, or
  // the strategy's own rows)
  const ErrorStats* default_stats(const std::string& model, const std::string& scalar) const {
    for (const std::string& method :
         {std::string("generated_default"), "generated_" + models.at(model).default_strategy}) {
      const auto it = stats.find({model, method, scalar});
      if (it != stats.end()) return &it->second;
    }
    return nullptr;
  }
  const ErrorStats* find_stats(const std::string& model, const std::string& method,
                               const std::string& scalar) const {
    const auto it = stats.find({model, method, scalar});
    return it == stats.end() ? nullptr : &it->second;
  }
  bool has_hard_cases(const std::string& model) const {
    return default_stats(model, "double") != nullptr;
  }
};

void collect_models(Report& r) {
  for (const auto& [name, timing] : r.bench.runs) {
    const std::vector<std::string> parts = split(name, '/');
    if (parts.size() == 5 && parts[0] == "impact") r.models[parts[1]].contact = parts[2];
  }
  for (const auto& [name, timing] : r.bench.runs) {
    const std::vector<std::string> parts = split(name, '/');
    if (parts.size() == 5 && parts[0] == "set" && r.models.count(parts[1])) {
      auto& sets = r.models[parts[1]].sets;
      if (std::find(sets.begin(), sets.end(), parts[2]) == sets.end()) sets.push_back(parts[2]);
    }
  }
  for (auto& [model, info] : r.models) {
    const std::string gen = "generate/" + model + "/cofactor";
    info.default_strategy = r.bench.counter(gen, "default_is_qr") == 1 ? "qr" : "cofactor";
    info.coordinates = r.bench.counter(gen, "coordinates");
    info.bilateral_rows = r.bench.counter(gen, "bilateral_rows");
  }
}

// ---------------------------------------------------------------------------------------------
// Sections.

std::string context_string(const nlohmann::json& c, const char* key) {
  if (!c.contains(key)) return "unknown";
  const auto& v = c.at(key);
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::string machine_section(const Report& r) {
  const nlohmann::json& c = r.bench.context;
  std::string load = "unknown";
  if (c.contains("load_avg") && c.at("load_avg").is_array()) {
    load.clear();
    for (const auto& x : c.at("load_avg"))
      load += (load.empty() ? "" : ", ") + format("%.2f", x.get<double>());
  }
  std::string out = "## Machine and method\n\n";
  out += table_head({"item", "value"});
  out += row({"CPU (/proc/cpuinfo)", context_string(c, "cpu_model")});
  out += row({"cores",
              context_string(c, "num_cpus") + " at " + context_string(c, "mhz_per_cpu") + " MHz"});
  out += row({"load average at start", load});
  out += row({"compiler", context_string(c, "compiler")});
  out += row({"build type", context_string(c, "build_type") + " (impactgen_bench)"});
  out += row({"Eigen", context_string(c, "eigen_version")});
  out += row({"Google Benchmark library", "Debian libbenchmark-dev, built as " +
                                              context_string(c, "library_build_type") +
                                              " (the library, not the timed code)"});
  out += row({"date", context_string(c, "date")});
  if (!r.revision.empty()) out += row({"sources", "git " + r.revision});
  out += row(
      {"statistic", format("median of %d repetitions, CPU time per impact", r.bench.repetitions)});
  out += row({"states", context_string(c, "states_per_benchmark") +
                            " admissible states per benchmark, cycled through"});
  out += "\n";
  out +=
      "Every benchmark cycles through the same admissible states of the model (positions on the "
      "constraint manifold with the contact closed, velocities with C v + c = 0, approaching), "
      "at the model's default parameters. The generated routines take (q, [t,] v0, parameters). "
      "The generic and dense paths take the same inputs: their times include evaluating C, b, "
      "the masses and dphi/dt with the generated routines and copying them into Eigen objects "
      "(the `C, b, m` column times that part alone). Errors come from the hard-case sweep "
      "(`impactgen_error_sweep`): rel_error = |v - v_ref|_M / |v0|_M against a reference at 50+ "
      "digits, over the cases whose status is ok; u is the unit roundoff of the scalar "
      "(1.1e-16 double, 6.0e-8 float).\n\n";
  const std::string open = context_string(c, "open_contact_models");
  if (open != "unknown" && !open.empty()) {
    out += "The contact of " + open +
           " cannot close at the default parameters (the hard cases move it): their states lie on "
           "the constraint manifold with the contact open, which the routines do not read.\n\n";
  }
  if (!r.command.empty()) out += "Regenerate with `" + r.command + "`.\n\n";
  return out;
}

// the headline table (README and benchmarks.md): the models with hard cases
// worst rel_error / (cond(J) u) over the cases with cond(J) <= kCondLimit, with the count of
// those not ok; "–" without statistics
std::string worst_cell(const ErrorStats* s) {
  if (s == nullptr || s->bound_cases == 0) return "–";
  std::string cell = std::isfinite(s->worst_ratio) ? format("%.2g", s->worst_ratio) : "–";
  if (s->bound_not_ok > 0) cell += format(" (%d not ok)", s->bound_not_ok);
  return cell;
}

// the time ratio default / sympy as a cell (below 1: the default is faster)
std::string fmt_time_ratio(double r) { return std::isfinite(r) ? format("%.2f", r) : "–"; }

std::string headline_table(const Report& r) {
  std::string out =
      table_head({"model", "default strategy", "time per impact", "speed-up vs dynamic generic",
                  "sympy closed form", "default / sympy", "worst error / (cond(J) u), hard cases",
                  "sympy: worst error / (cond(J) u)"});
  for (const auto& [model, info] : r.models) {
    if (!r.has_hard_cases(model) && model != kSpeedModel) continue;
    const double def = r.impact_ns(model, "generated_default", "double");
    const double sympy = r.impact_ns(model, "sympy", "double");
    out += row({r.model_cell(model), info.default_strategy, fmt_ns(def),
                fmt_ratio(r.speedup(model, "generated_default", "double")), fmt_ns(sympy),
                fmt_time_ratio(def / sympy), worst_cell(r.default_stats(model, "double")),
                worst_cell(r.find_stats(model, "sympy", "double"))});
  }
  out += "\n";
  out += format(
      "Double precision; the error columns cover the hard cases with cond(J) <= %s "
      "(target: <= %.0f); (hard/) marks the hard-case models of models/hard/. The sympy closed "
      "form is the paper's formula as a sympy user writes it (`bench/sympy_closed_form.py`): "
      "velocities only, no status, no conditioning; default / sympy below 1 means the "
      "default routine is faster.\n",
      kCondLimitText, kErrorTarget);
  return out;
}

// The issue-9 targets against the peers: the default no slower than the sympy closed form, and
// at least kEigenTarget times faster than Eigen with dynamic sizes, on every model.
struct PeerTargets {
  int sympy_models = 0, sympy_met = 0, eigen_models = 0, eigen_met = 0;
  std::string sympy_misses, eigen_misses;  // "model (ratio)" lists
};

// counts the models meeting each peer target and lists those that miss it
PeerTargets peer_targets(const Report& r) {
  PeerTargets t;
  for (const auto& [model, info] : r.models) {
    const double def = r.impact_ns(model, "generated_default", "double");
    const double sympy = r.impact_ns(model, "sympy", "double");
    const double speedup = r.speedup(model, "generated_default", "double");
    if (std::isfinite(def / sympy)) {
      ++t.sympy_models;
      if (def <= sympy)
        ++t.sympy_met;
      else
        t.sympy_misses +=
            format("%s%s (%.2f)", t.sympy_misses.empty() ? "" : ", ", model.c_str(), def / sympy);
    }
    if (std::isfinite(speedup)) {
      ++t.eigen_models;
      if (speedup >= kEigenTarget)
        ++t.eigen_met;
      else
        t.eigen_misses +=
            format("%s%s (%.1fx)", t.eigen_misses.empty() ? "" : ", ", model.c_str(), speedup);
    }
  }
  return t;
}

// "met" when every one of `total` is, else "not met"
const char* verdict(int met, int total) {
  return total == 0 ? "not measured" : (met == total ? "met" : "not met");
}

// The peer table: the generated routines against the sympy closed form and Eigen, per model.
std::string peer_section(const Report& r) {
  std::string out = "## Peers: the sympy closed form and Eigen\n\n";
  out +=
      "What a user would otherwise write: the paper's closed form in sympy "
      "(`bench/sympy_closed_form.py`: C = jacobian of the constraints and velocity-constraint "
      "rows, b = grad phi, a = C M^-1 C^T, `a.adjugate()` and `a.det()`, R = -M^-1 (b - C^T "
      "adj(a) C M^-1 b / det(a)), mu = (1 + e) gamma0 / sum m R^2, v = v0 + mu R, `sympy.cse`, "
      "sympy's C++ printer with constants in Scalar and integer powers as products; velocities "
      "only, no status, no conditioning), or Eigen with dynamic sizes (`generic_impact` on "
      "`Eigen::MatrixX`: Householder QR, with C, b and the masses from the generated routines). "
      "All timed in the same run on the same states (double). Before timing, every state's "
      "sympy velocities were checked against the default routine's: within the running-error "
      "bound of the sympy evaluation plus 16 n conditioning eps of the default "
      "(bench/bench_common.hpp); `check` is the worst difference over that tolerance. Ops are "
      "the `// Total ops` counts, counted alike (`+ - * /` and calls of the printed code, "
      "literals excluded). Generation: impactgen's is load + build + emit of the default "
      "strategy in process; sympy's is the CPU time of the script (scripts/report.sh runs it "
      "one model at a time after the benchmarks) from reading the model to printing the "
      "header, without starting Python and importing sympy";
  double import_seconds = kNaN;
  std::string version;
  for (const auto& [model, rec] : r.sympy) {
    if (std::isfinite(rec.import_seconds)) import_seconds = rec.import_seconds;
    if (!rec.version.empty()) version = rec.version;
  }
  if (std::isfinite(import_seconds)) out += format(" (%.1f s more)", import_seconds);
  if (!version.empty()) out += "; sympy " + version;
  out += format(
      ". The errors are the worst rel_error / (cond(J) u) over the hard cases with cond(J) <= "
      "%s (the accuracy tables below give median and worst errors).\n\n",
      kCondLimitText);
  out += table_head({"model (n, k)", "default", "cofactor", "qr", "sympy", "Eigen dynamic",
                     "default / sympy", "Eigen / default", "ops: default", "ops: sympy",
                     "generation: impactgen", "generation: sympy", "error: default", "error: sympy",
                     "check"});
  std::string unavailable;
  for (const auto& [model, info] : r.models) {
    const double def = r.impact_ns(model, "generated_default", "double");
    const double sympy = r.impact_ns(model, "sympy", "double");
    const std::string sympy_bench = r.impact_name(model, "sympy", "double");
    const auto rec = r.sympy.find(model);
    std::string sympy_generation = "–";
    if (rec != r.sympy.end()) {
      sympy_generation = format("%.2f s", rec->second.cpu_seconds);
      if (!rec->second.available) {
        sympy_generation += " (" + rec->second.reason + ")";
        unavailable += "- " + model + ": " + rec->second.reason + "\n";
      }
    }
    const std::string gen = "generate/" + model + "/" + info.default_strategy;
    out += row({r.model_cell(model) + " (" + fmt_count(info.coordinates) + ", " +
                    fmt_count(info.bilateral_rows) + ")",
                info.default_strategy + " " + fmt_ns(def),
                fmt_ns(r.impact_ns(model, "generated_cofactor", "double")),
                fmt_ns(r.impact_ns(model, "generated_qr", "double")), fmt_ns(sympy),
                fmt_ns(r.impact_ns(model, "generic_qr_dynamic", "double")),
                fmt_time_ratio(def / sympy),
                fmt_ratio(r.speedup(model, "generated_default", "double")),
                fmt_count(r.bench.counter(gen, "ops_impact")),
                fmt_count(r.bench.counter(sympy_bench, "ops")),
                std::isfinite(r.bench.ns(gen)) ? format("%.1f ms", r.bench.ns(gen) / 1e6) : "–",
                sympy_generation, worst_cell(r.default_stats(model, "double")),
                worst_cell(r.find_stats(model, "sympy", "double")),
                std::isfinite(r.bench.counter(sympy_bench, "check_ratio"))
                    ? format("%.2g", r.bench.counter(sympy_bench, "check_ratio"))
                    : "–"});
  }
  out += "\n";
  if (!unavailable.empty()) out += "No sympy peer for:\n\n" + unavailable + "\n";
  const PeerTargets t = peer_targets(r);
  out += format("- The default routine is no slower than the sympy closed form on %d of %d models",
                t.sympy_met, t.sympy_models);
  out += t.sympy_misses.empty() ? ".\n" : "; slower (default / sympy) on " + t.sympy_misses + ".\n";
  out += format("- It is at least %.0fx faster than Eigen with dynamic sizes on %d of %d models",
                kEigenTarget, t.eigen_met, t.eigen_models);
  out += t.eigen_misses.empty() ? ".\n" : "; below (Eigen / default) on " + t.eigen_misses + ".\n";
  out +=
      "- The peer computes the velocities only; the default routine also checks its inputs and "
      "returns a status, its conditioning, the multipliers, mu and the normal velocities "
      "before and after, and (qr) projects by MGS2 of J. The error columns show what the "
      "closed form costs in accuracy on the hard cases: adj(a) / det(a) grows like cond(J)^2, "
      "and sympy's expanded polynomials cancel far from the origin (offset_pendulum).\n\n";
  return out;
}

std::string targets_section(const Report& r) {
  std::string out = "## Targets\n\n";
  const double speed =
      r.models.count(kSpeedModel) ? r.speedup(kSpeedModel, "generated_default", "double") : kNaN;
  out += format(
      "- **Speed**: the default generated routine of %s is %s faster than the "
      "dynamic-size generic path (target %.0fx): **%s**.\n",
      kSpeedModel, fmt_ratio(speed).c_str(), kSpeedTarget,
      std::isfinite(speed) ? (speed >= kSpeedTarget ? "met" : "not met") : "not measured");
  for (const char* strategy : {"cofactor", "qr"}) {
    if (!r.models.count(kSpeedModel)) break;
    const std::string method = std::string("generated_") + strategy;
    out += format("  - generated %s: %s (%s per impact)\n", strategy,
                  fmt_ratio(r.speedup(kSpeedModel, method, "double")).c_str(),
                  fmt_ns(r.impact_ns(kSpeedModel, method, "double")).c_str());
  }
  int met = 0, total = 0;
  std::string misses;
  for (const auto& [model, info] : r.models) {
    const ErrorStats* s = r.default_stats(model, "double");
    if (s == nullptr || s->bound_cases == 0) continue;
    ++total;
    if (s->target_met()) {
      ++met;
    } else {
      misses += format(
          "  - %s (%s): %d of %d cases with cond(J) <= %s exceed %.0f cond(J) u "
          "(worst %.3g cond(J) u), %d not ok\n",
          model.c_str(), info.default_strategy.c_str(), s->bound_violations, s->bound_cases,
          kCondLimitText, kErrorTarget, s->worst_ratio, s->bound_not_ok);
    }
  }
  out += format(
      "- **Accuracy**: the default generated routine (double) is within %.0f cond(J) u "
      "of the reference on every hard case with cond(J) <= %s for %d of %d models: "
      "**%s**.\n",
      kErrorTarget, kCondLimitText, met, total,
      total > 0 && met == total ? "met" : (total == 0 ? "not measured" : "not met"));
  out += misses;
  const PeerTargets peers = peer_targets(r);
  out += format(
      "- **Peers** (issue 9): the default routine is no slower than the sympy closed form on "
      "every model: **%s** (%d of %d); at least %.0fx faster than Eigen with dynamic sizes on "
      "every model: **%s** (%d of %d). See the peer table.\n",
      verdict(peers.sympy_met, peers.sympy_models), peers.sympy_met, peers.sympy_models,
      kEigenTarget, verdict(peers.eigen_met, peers.eigen_models), peers.eigen_met,
      peers.eigen_models);
  out += format(
      "\nBy family (double): the default generated routine and, for comparison, the "
      "dynamic-size generic QR path (backward stable), over the cases with cond(J) <= %s. "
      "Where both exceed %.0f cond(J) u, the family's difficulty is not measured by cond(J) "
      "(e.g. a contact normal turning into the span of the constraint normals, where cond(J) "
      "stays 1 and the impact's own condition number grows like 1/angle).\n\n",
      kCondLimitText, kErrorTarget);
  out += table_head({"model / family", "default", "cases", "default: not ok",
                     "default: worst / (cond(J) u)", "generic QR: not ok",
                     "generic QR: worst / (cond(J) u)", "target"});
  std::set<std::string> families;
  for (const auto& [key, s] : r.family_stats) families.insert(std::get<0>(key));
  auto ratio = [](const ErrorStats* s) {
    return s == nullptr || !std::isfinite(s->worst_ratio) ? std::string("–")
                                                          : format("%.3g", s->worst_ratio);
  };
  for (const std::string& family : families) {
    const std::string model = family.substr(0, family.find(" / "));
    if (!r.models.count(model)) continue;
    const std::string strategy = r.models.at(model).default_strategy;
    const auto find = [&](const std::string& method) -> const ErrorStats* {
      const auto it = r.family_stats.find({family, method, "double"});
      return it == r.family_stats.end() ? nullptr : &it->second;
    };
    const ErrorStats* d = find("generated_" + strategy);
    const ErrorStats* g = find("generic_qr_dynamic");
    if (d == nullptr || d->bound_cases == 0) continue;
    out += row({family, strategy, format("%d", d->bound_cases), format("%d", d->bound_not_ok),
                ratio(d), g ? format("%d", g->bound_not_ok) : "–", ratio(g),
                d->target_met() ? "met" : "**not met**"});
  }
  return out + "\n";
}

std::string timing_section(const Report& r, const std::string& scalar) {
  std::string out = "## Time per impact (" + scalar + ")\n\n";
  out +=
      "Median time per impact; in parentheses the speed-up against the dynamic-size generic "
      "path (`generic_impact` on `Eigen::MatrixX`) measured in the same run.\n\n";
  std::vector<std::string> head = {"model", "contact", "n", "k", "default"};
  for (const MethodInfo& m : methods()) head.push_back(m.label);
  if (scalar == "double") head.push_back("C, b, m");
  out += table_head(head);
  for (const auto& [model, info] : r.models) {
    std::vector<std::string> cells = {r.model_cell(model), info.contact,
                                      fmt_count(info.coordinates), fmt_count(info.bilateral_rows),
                                      info.default_strategy};
    for (const MethodInfo& m : methods()) {
      const double ns = r.impact_ns(model, m.key, scalar);
      std::string cell = fmt_ns(ns);
      if (std::string(m.key) != "generic_qr_dynamic" && std::isfinite(ns))
        cell += " (" + fmt_ratio(r.speedup(model, m.key, scalar)) + ")";
      cells.push_back(cell);
    }
    if (scalar == "double") cells.push_back(fmt_ns(r.impact_ns(model, "model_data", scalar)));
    out += row(cells);
  }
  return out + "\n";
}

// the methods of the sweep in table order (known ones first)
std::vector<std::string> sweep_methods(const Report& r) {
  std::vector<std::string> out;
  for (const MethodInfo& m : methods()) out.push_back(m.key);
  out.insert(out.begin() + 2, "generated_default");
  std::vector<std::string> present;
  for (const std::string& m : out)
    for (const auto& [key, s] : r.stats)
      if (std::get<1>(key) == m) {
        present.push_back(m);
        break;
      }
  for (const auto& [key, s] : r.stats)
    if (std::find(present.begin(), present.end(), std::get<1>(key)) == present.end())
      present.push_back(std::get<1>(key));
  return present;
}

std::string accuracy_section(const Report& r, const std::string& scalar) {
  std::string out = "## Accuracy over the hard cases (" + scalar + ")\n\n";
  out += format(
      "Over every case of every family of the model: the cases whose status is not ok "
      "(degenerate: no answer), the median and worst rel_error of the others, and the "
      "worst rel_error / (cond(J) u) over the ok cases with cond(J) <= %s.\n\n",
      kCondLimitText);
  out += table_head({"model", "method", "cases", "not ok", "median error", "worst error",
                     format("worst / (cond(J) u), cond(J) <= %s", kCondLimitText)});
  std::set<std::string> models;
  for (const auto& [key, s] : r.stats) models.insert(std::get<0>(key));
  for (const std::string& model : models)
    for (const std::string& method : sweep_methods(r)) {
      const ErrorStats* s = r.find_stats(model, method, scalar);
      if (s == nullptr) continue;
      out += row({r.model_cell(model), label_of(method), format("%d", s->cases),
                  format("%d", s->not_ok), fmt_err(s->median()), fmt_err(s->worst()),
                  std::isfinite(s->worst_ratio) ? format("%.3g", s->worst_ratio) : "–"});
    }
  return out + "\n";
}

// worst rel_error / (cond(J) u) by decade of cond(J), per method (double)
std::string conditioning_section(const Report& r) {
  std::string out = "## Error against cond(J) u (double)\n\n";
  out +=
      "The worst rel_error / (cond(J) u) over all hard cases of all models, by decade of "
      "cond(J) (ok cases; in parentheses how many were not ok). A backward-stable method "
      "keeps this bounded; a method whose error grows like cond(J)^2 u shows it growing with "
      "cond(J).\n\n";
  const std::vector<std::string> ms = sweep_methods(r);
  std::vector<std::string> head = {"cond(J)"};
  for (const std::string& m : ms) head.push_back(label_of(m));
  out += table_head(head);
  struct Bin {
    double worst = kNaN;  // max rel_error / (cond(J) u) over the ok cases
    int not_ok = 0;
  };
  std::map<int, std::map<std::string, Bin>> bins;  // decade of cond(J) -> method
  for (const SweepRow& c : r.sweep) {
    if (c.scalar != "double") continue;
    const int decade = std::isfinite(c.cond_j) && c.cond_j >= 1
                           ? std::min(17, static_cast<int>(std::floor(std::log10(c.cond_j))))
                           : 17;
    Bin& bin = bins[decade][c.method];
    if (c.status == "ok" && std::isfinite(c.rel_error)) {
      const double ratio = c.rel_error / (c.cond_j * unit_roundoff("double"));
      if (!(ratio <= bin.worst)) bin.worst = ratio;
    } else {
      ++bin.not_ok;
    }
  }
  for (const auto& [decade, by_method] : bins) {
    std::vector<std::string> cells = {decade >= 17 ? "1e17 and up (or inf)"
                                                   : format("1e%d .. 1e%d", decade, decade + 1)};
    for (const std::string& m : ms) {
      const auto it = by_method.find(m);
      if (it == by_method.end()) {
        cells.push_back("");
        continue;
      }
      std::string cell = std::isfinite(it->second.worst) ? format("%.2g", it->second.worst) : "–";
      if (it->second.not_ok > 0) cell += format(" (%d)", it->second.not_ok);
      cells.push_back(cell);
    }
    out += row(cells);
  }
  return out + "\n";
}

std::string generation_section(const Report& r) {
  std::string out = "## Op counts and generation time\n\n";
  out +=
      "Ops are the `// Total ops` comments of the generated header (`+ - * /` and calls "
      "after CSE): the benchmarked contact's impact routine, the first impact set's routine "
      "before its LCPs, and the whole header. Generation is load_model + "
      "build_symbolic_model + emit_header in process (what `impactgen generate` does short "
      "of writing the file). `ps / op` is the double time per impact over the impact "
      "routine's ops: how far the routine is from one op per cycle.\n\n";
  out += table_head({"model", "strategy", "ops impact", "ops set", "ops header", "header",
                     "generation", "time per impact", "ps / op"});
  for (const auto& [model, info] : r.models)
    for (const char* strategy : {"cofactor", "qr"}) {
      const std::string gen = "generate/" + model + "/" + strategy;
      const double ops = r.bench.counter(gen, "ops_impact");
      const double ns = r.impact_ns(model, std::string("generated_") + strategy, "double");
      out += row({r.model_cell(model),
                  strategy == info.default_strategy ? std::string(strategy) + " (default)"
                                                    : std::string(strategy),
                  fmt_count(ops), fmt_count(r.bench.counter(gen, "ops_set")),
                  fmt_count(r.bench.counter(gen, "ops_header")),
                  format("%.1f kB", r.bench.counter(gen, "header_bytes") / 1000),
                  format("%.1f ms", r.bench.ns(gen) / 1e6), fmt_ns(ns),
                  ops > 0 ? format("%.0f", 1000 * ns / ops) : "–"});
    }
  return out + "\n";
}

std::string sets_section(const Report& r) {
  std::string out = "## Impact sets: enumeration against Lemke\n\n";
  out +=
      "The two-phase law of an impact set (theory.md section 3) by the generated set routine "
      "(active-set enumeration, `impactgen::two_phase_law`), and on the very same data (D, "
      "q1, R, u_free formed once per state in double) by `two_phase_law` alone and by the "
      "same law with Lemke's method (`impactgen::solve_lcp` for both LCPs). "
      "`multi_contact_impact` is the generic runtime path end to end (Lemke). Every state "
      "used is one where enumeration and Lemke agree on the velocities to 1e-9.\n\n";
  out += table_head({"model / set", "contacts", "generated (default)", "generated (default, float)",
                     "law: enumeration", "law: Lemke", "Lemke pivots", "enumeration speed-up",
                     "multi_contact_impact"});
  for (const auto& [model, info] : r.models)
    for (const std::string& set : info.sets) {
      const std::string p = "set/" + model + "/" + set + "/";
      const double enumeration = r.bench.ns(p + "law_enumeration/double");
      const double lemke = r.bench.ns(p + "law_lemke/double");
      out += row({model + " / " + set,
                  fmt_count(r.bench.counter(p + "law_enumeration/double", "contacts")),
                  fmt_ns(r.bench.ns(p + "generated_" + info.default_strategy + "/double")),
                  fmt_ns(r.bench.ns(p + "generated_" + info.default_strategy + "/float")),
                  fmt_ns(enumeration), fmt_ns(lemke),
                  format("%.1f", r.bench.counter(p + "law_lemke/double", "lemke_pivots")),
                  fmt_ratio(lemke / enumeration), fmt_ns(r.bench.ns(p + "generic_lemke/double"))});
    }
  return out + "\n";
}

// ---------------------------------------------------------------------------------------------
// SVG: time per impact against error, log-log.

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '&')
      out += "&amp;";
    else if (ch == '<')
      out += "&lt;";
    else if (ch == '>')
      out += "&gt;";
    else
      out += ch;
  }
  return out;
}

struct PlotPoint {
  std::string label;
  std::string color;
  bool square = false;  // float (circle: double)
  double ns = kNaN, median = kNaN, worst = kNaN;
};

std::string svg_plot(const Report& r, const std::string& model) {
  static const std::map<std::string, std::string> colors = {{"generated_cofactor", "#1b9e77"},
                                                            {"generated_qr", "#d95f02"},
                                                            {"generic_qr_fixed", "#7570b3"},
                                                            {"generic_qr_dynamic", "#e7298a"},
                                                            {"dense_kkt_lu", "#66a61e"},
                                                            {"dense_kkt_partial_lu", "#a6761d"},
                                                            {"sympy", "#e6ab02"}};
  std::vector<PlotPoint> points;
  for (const char* scalar : {"double", "float"})
    for (const MethodInfo& m : methods()) {
      const ErrorStats* s = r.find_stats(model, m.key, scalar);
      const double ns = r.impact_ns(model, m.key, scalar);
      if (s == nullptr || s->errors.empty() || !std::isfinite(ns)) continue;
      std::string label = std::string(m.label) + " (" + scalar + ")";
      if (s->not_ok > 0) label += format(", %d of %d not ok", s->not_ok, s->cases);
      points.push_back(
          {label, colors.at(m.key), std::string(scalar) == "float", ns, s->median(), s->worst()});
    }
  if (points.empty()) return "";
  // axis ranges in decades; errors of exactly 0 are drawn on the bottom axis
  double x_lo = 1e300, x_hi = 0, y_lo = 1e300, y_hi = 0;
  for (const PlotPoint& p : points) {
    x_lo = std::min(x_lo, p.ns);
    x_hi = std::max(x_hi, p.ns);
    for (double e : {p.median, p.worst})
      if (e > 0) {
        y_lo = std::min(y_lo, e);
        y_hi = std::max(y_hi, e);
      }
  }
  y_lo = std::min(y_lo, unit_roundoff("double"));
  if (!(y_hi > 0)) y_hi = 1;
  const int dx0 = static_cast<int>(std::floor(std::log10(x_lo))),
            dx1 = std::max(dx0 + 1, static_cast<int>(std::ceil(std::log10(x_hi))));
  const int dy0 = static_cast<int>(std::floor(std::log10(y_lo))),
            dy1 = std::max(dy0 + 1, static_cast<int>(std::ceil(std::log10(y_hi))));
  const double width = 940, height = 500, left = 80, right = 560, top = 50, bottom = 440;
  auto X = [&](double ns) { return left + (std::log10(ns) - dx0) / (dx1 - dx0) * (right - left); };
  auto Y = [&](double e) {
    const double l = e > 0 ? std::log10(e) : dy0;
    return bottom - (l - dy0) / (dy1 - dy0) * (bottom - top);
  };
  std::string s;
  s += format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
      "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"12\">\n",
      width, height, width, height);
  s += format("<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", width,
              height);
  s += format(
      "<text x=\"%.1f\" y=\"24\" font-size=\"15\" text-anchor=\"middle\">%s: time per "
      "impact against error over the hard cases</text>\n",
      (left + right) / 2, xml_escape(model).c_str());
  // grid, ticks and labels
  for (int d = dx0; d <= dx1; ++d) {
    const double x = X(std::pow(10.0, d));
    s += format("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#dddddd\"/>\n", x,
                top, x, bottom);
    s += format("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n", x,
                bottom, x, bottom + 6);
    s += format(
        "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">10<tspan dy=\"-6\" "
        "font-size=\"9\">%d</tspan></text>\n",
        x, bottom + 20, d);
    for (int m = 2; m < 10 && d < dx1; ++m) {
      const double xm = X(m * std::pow(10.0, d));
      s += format("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n", xm,
                  bottom, xm, bottom + 3);
    }
  }
  const int y_step = (dy1 - dy0) > 12 ? 2 : 1;
  for (int d = dy0; d <= dy1; ++d) {
    const double y = Y(std::pow(10.0, d));
    s += format("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#dddddd\"/>\n",
                left, y, right, y);
    s += format("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n",
                left - 6, y, left, y);
    if ((d - dy0) % y_step == 0)
      s += format(
          "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">10<tspan dy=\"-6\" "
          "font-size=\"9\">%d</tspan></text>\n",
          left - 9, y + 4, d);
  }
  s += format(
      "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
      "stroke=\"black\"/>\n",
      left, top, right - left, bottom - top);
  s += format(
      "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">time per impact (ns, median "
      "of %d repetitions, default parameters)</text>\n",
      (left + right) / 2, bottom + 42, r.bench.repetitions);
  s += format(
      "<text x=\"20\" y=\"%.1f\" text-anchor=\"middle\" transform=\"rotate(-90 20 "
      "%.1f)\">relative error |v - v_ref|_M / |v0|_M</text>\n",
      (top + bottom) / 2, (top + bottom) / 2);
  // unit roundoffs
  for (const char* scalar : {"double", "float"}) {
    const double u = unit_roundoff(scalar);
    if (std::log10(u) < dy0 || std::log10(u) > dy1) continue;
    s += format(
        "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#888888\" "
        "stroke-dasharray=\"5,4\"/>\n",
        left, Y(u), right, Y(u));
    s += format(
        "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\" fill=\"#555555\" "
        "font-size=\"10\">u (%s)</text>\n",
        right - 4, Y(u) - 4, scalar);
  }
  // points: filled = median, hollow = worst, joined by a line
  auto marker = [&](const PlotPoint& p, double x, double y, bool filled) {
    const std::string fill = filled ? p.color : "white";
    if (p.square)
      return format(
          "<rect x=\"%.1f\" y=\"%.1f\" width=\"9\" height=\"9\" fill=\"%s\" "
          "stroke=\"%s\" stroke-width=\"1.5\"/>\n",
          x - 4.5, y - 4.5, fill.c_str(), p.color.c_str());
    return format(
        "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"%s\" stroke=\"%s\" "
        "stroke-width=\"1.5\"/>\n",
        x, y, fill.c_str(), p.color.c_str());
  };
  for (const PlotPoint& p : points) {
    const double x = X(p.ns);
    s += format("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\"/>\n", x,
                Y(p.median), x, Y(p.worst), p.color.c_str());
    s += marker(p, x, Y(p.worst), false);
    s += marker(p, x, Y(p.median), true);
  }
  // legend
  double ly = top + 6;
  const double lx = right + 24;
  for (const PlotPoint& p : points) {
    s += marker(p, lx, ly, true);
    s += format("<text x=\"%.1f\" y=\"%.1f\">%s</text>\n", lx + 12, ly + 4,
                xml_escape(p.label).c_str());
    ly += 20;
  }
  ly += 10;
  const PlotPoint legend_key{"", "#444444", false};
  s += marker(legend_key, lx, ly, true);
  s += format("<text x=\"%.1f\" y=\"%.1f\">median over the hard cases</text>\n", lx + 12, ly + 4);
  ly += 20;
  s += marker(legend_key, lx, ly, false);
  s += format("<text x=\"%.1f\" y=\"%.1f\">worst over the hard cases</text>\n", lx + 12, ly + 4);
  ly += 20;
  s += format(
      "<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\">circle: double, square: float; "
      "ok cases only</text>\n",
      lx - 6, ly + 4);
  s += "</svg>\n";
  return s;
}

// ---------------------------------------------------------------------------------------------

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

void update_readme(const std::string& path, const std::string& table) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::size_t begin = text.find(kBeginMarker), end = text.find(kEndMarker);
  if (begin == std::string::npos || end == std::string::npos || end < begin)
    throw std::runtime_error(path + ": no " + kBeginMarker + " ... " + kEndMarker + " markers");
  const std::size_t after_begin = begin + std::string(kBeginMarker).size();
  write_file(path, text.substr(0, after_begin) + "\n" + table + text.substr(end));
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> args;
  for (int i = 1; i + 1 < argc; i += 2) args[argv[i]] = argv[i + 1];
  if (argc % 2 == 0 || !args.count("--bench") || !args.count("--sweep") ||
      !args.count("--markdown") || !args.count("--svg-dir")) {
    std::cerr << "usage: impactgen_report --bench BENCH.json --sweep SWEEP.csv --markdown "
                 "OUT.md --svg-dir DIR [--readme README.md] [--command TEXT] [--revision REV] "
                 "[--models-dir DIR] [--sympy-dir DIR]\n";
    return 2;
  }
  try {
    Report r;
    r.bench = read_bench(args["--bench"]);
    r.sweep = read_sweep(args["--sweep"]);
    r.stats = error_stats(r.sweep, false);
    r.family_stats = error_stats(r.sweep, true);
    r.command = args.count("--command") ? args["--command"] : "";
    r.revision = args.count("--revision") ? args["--revision"] : "";
    r.models_dir = args.count("--models-dir") ? args["--models-dir"] : "";
    if (args.count("--sympy-dir")) r.sympy = read_sympy_records(args["--sympy-dir"]);
    collect_models(r);

    const std::filesystem::path md_path(args["--markdown"]);
    const std::filesystem::path svg_dir(args["--svg-dir"]);
    std::filesystem::create_directories(svg_dir);
    std::string plots;
    for (const auto& [model, info] : r.models) {
      const std::string svg = svg_plot(r, model);
      if (svg.empty()) continue;
      const std::filesystem::path file = svg_dir / (model + ".svg");
      write_file(file.string(), svg);
      const std::string rel = std::filesystem::relative(
                                  file, md_path.parent_path().empty() ? "." : md_path.parent_path())
                                  .generic_string();
      plots +=
          "### " + model + "\n\n![" + model + ": time per impact against error](" + rel + ")\n\n";
    }

    const std::string headline = headline_table(r);
    std::string md = "# Benchmarks\n\n";
    md +=
        "<!-- Written by impactgen_report (bench/report.cpp); do not edit: regenerate with "
        "scripts/report.sh. -->\n\n";
    md +=
        "Speed and accuracy of every way impactgen computes an impact: the generated routines "
        "(both strategies), the generic Eigen path with dynamic and fixed sizes, and a dense "
        "KKT solve, next to the peer a user would otherwise write (the paper's closed form "
        "from sympy); the two-phase law of impact sets by enumeration and by Lemke's method; "
        "generation time and op counts.\n\n";
    md += "## Headline\n\n" + headline + "\n";
    md += targets_section(r);
    md += peer_section(r);
    md += machine_section(r);
    md += timing_section(r, "double");
    md += timing_section(r, "float");
    md += accuracy_section(r, "double");
    md += accuracy_section(r, "float");
    md += conditioning_section(r);
    md +=
        "## Time per impact against error\n\n"
        "One plot per model with hard cases: each method's time per impact (x) against its "
        "median (filled) and worst (hollow) error over the hard cases (y), double and float. "
        "Down and to the left is better.\n\n" +
        plots;
    md += generation_section(r);
    md += sets_section(r);
    write_file(md_path.string(), md);
    if (args.count("--readme")) update_readme(args["--readme"], headline);
  } catch (const std::exception& e) {
    std::cerr << "impactgen_report: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
