// @file load.cpp: the inputs of impactgen_report, all read with nlohmann_json: the Google
// Benchmark JSON, the error sweep's JSON and the sympy peer's generation records.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "report.hpp"

namespace impactgen_report {

namespace {

// the whole of a file
std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// a time in the benchmark's unit as nanoseconds
double to_ns(double value, const std::string& unit) {
  if (unit == "us") return value * 1e3;
  if (unit == "ms") return value * 1e6;
  if (unit == "s") return value * 1e9;
  return value;
}

// the fields of a Google Benchmark run that are not user counters
const std::set<std::string>& run_fields() {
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
  return fields;
}

// one run of the benchmarks array: its CPU time and its counters
Timing timing_of(const nlohmann::json& run) {
  Timing t;
  t.ns = to_ns(run.at("cpu_time").get<double>(), run.value("time_unit", "ns"));
  for (const auto& [key, value] : run.items())
    if (!run_fields().count(key) && value.is_number()) t.counters[key] = value.get<double>();
  return t;
}

// a number of the sweep, where "nan", "inf" and "-inf" stand for what JSON has no literal for
double sweep_number(const nlohmann::json& value) {
  if (value.is_number()) return value.get<double>();
  if (value.is_string()) return std::stod(value.get<std::string>());  // nan, inf, -inf
  return kNaN;
}

}  // namespace

// the run of that name with a finite time, or nullptr
const Timing* Bench::find(const std::string& name) const {
  const auto it = runs.find(name);
  return it == runs.end() || !std::isfinite(it->second.ns) ? nullptr : &it->second;
}

// the median time of a run in ns (NaN when not measured)
double Bench::ns(const std::string& name) const {
  const Timing* t = find(name);
  return t ? t->ns : kNaN;
}

// a counter of a run (NaN when not measured)
double Bench::counter(const std::string& name, const std::string& key) const {
  const Timing* t = find(name);
  if (t == nullptr) return kNaN;
  const auto it = t->counters.find(key);
  return it == t->counters.end() ? kNaN : it->second;
}

// a context entry as text
std::string Bench::context_text(const char* key) const {
  if (!context.contains(key)) return "unknown";
  const auto& v = context.at(key);
  return v.is_string() ? v.get<std::string>() : v.dump();
}

// the median aggregate of every run, else its single iteration run
Bench read_bench(const std::string& path) {
  // Google Benchmark writes NaN for statistics of constant counters (a cv of 0 / 0), which JSON
  // has no literal for: make them null before nlohmann_json parses the file
  std::string text = read_text(path);
  for (const std::string bad : {": NaN", ": -NaN", ": nan", ": -nan", ": inf", ": -inf"})
    for (std::size_t pos = text.find(bad); pos != std::string::npos; pos = text.find(bad, pos))
      text.replace(pos, bad.size(), ": null");
  const nlohmann::json json = nlohmann::json::parse(text);
  Bench bench;
  bench.context = json.at("context");
  // the median aggregate where there are repetitions, else the single iteration run
  std::map<std::string, Timing> single;
  for (const auto& run : json.at("benchmarks")) {
    if (run.value("error_occurred", false)) continue;
    const std::string name = run.at("run_name");
    const std::string type = run.value("run_type", "iteration");
    const bool median = type == "aggregate" && run.value("aggregate_name", "") == "median";
    if (type == "aggregate" && !median) continue;
    bench.repetitions = std::max(bench.repetitions, run.value("repetitions", 1));
    if (median)
      bench.runs[name] = timing_of(run);
    else if (!single.count(name))
      single[name] = timing_of(run);
  }
  for (const auto& [name, t] : single)
    if (!bench.runs.count(name)) bench.runs[name] = t;
  return bench;
}

// every row of the sweep's {"rows": [...]}
std::vector<SweepRow> read_sweep(const std::string& path) {
  const nlohmann::json json = nlohmann::json::parse(read_text(path));
  std::vector<SweepRow> rows;
  for (const auto& r : json.at("rows")) {
    SweepRow row;
    row.model = r.at("model");
    row.family = r.at("family");
    row.method = r.at("method");
    row.scalar = r.at("scalar");
    row.status = r.at("status");
    row.parameter = sweep_number(r.at("parameter"));
    row.cond_j = sweep_number(r.at("cond_j"));
    row.cond_a = sweep_number(r.at("cond_a"));
    row.normal_ratio = sweep_number(r.at("normal_ratio"));
    row.det_ratio = sweep_number(r.at("det_ratio"));
    if (r.contains("cond_h")) row.cond_h = sweep_number(r.at("cond_h"));  // absent before v2
    row.rel_error = sweep_number(r.at("rel_error"));
    rows.push_back(row);
  }
  return rows;
}

// the <stem>_sympy.json records of a directory
std::map<std::string, SympyRecord> read_sympy_records(const std::string& dir) {
  std::map<std::string, SympyRecord> records;
  const std::string suffix = "_sympy.json";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= suffix.size() ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const nlohmann::json json = nlohmann::json::parse(read_text(entry.path().string()));
    SympyRecord r;
    r.available = json.at("available").get<bool>();
    r.reason = json.value("reason", "");
    r.ops = sweep_number(json.at("ops"));
    r.cpu_seconds = sweep_number(json.at("generation_cpu_seconds"));
    r.import_seconds =
        json.contains("import_cpu_seconds") ? sweep_number(json.at("import_cpu_seconds")) : kNaN;
    r.version = json.value("sympy_version", "");
    records[name.substr(0, name.size() - suffix.size())] = r;
  }
  return records;
}

// 2^-24 for float, 2^-53 for double
double unit_roundoff(const std::string& scalar) {
  return scalar == "float" ? std::ldexp(1.0, -24) : std::ldexp(1.0, -53);
}

// the parts of text between separators (a trailing one gives an empty part)
std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

}  // namespace impactgen_report
