// @file report.hpp: the parts of impactgen_report (bench/report/), the benchmark report. It reads
// the Google Benchmark JSON of impactgen_bench and impactgen_bench_scaling, the JSON of
// impactgen_error_sweep and the generation records of the sympy peer (<stem>_sympy.json of
// bench/sympy_closed_form.py), and writes docs/benchmarks.md, its SVG plots and the README's
// headline table.
//
//   load.cpp       reading the inputs (nlohmann_json)
//   stats.cpp      error statistics, the models and the queries on the timings
//   targets.cpp    the targets: which case misses and why
//   markdown.cpp   the sections of docs/benchmarks.md about the models
//   scaling.cpp    the scaling section (chains and cradles by size)
//   svg.cpp        the plots
//   main.cpp       the command line
//
// Timings are the median over the repetitions of the CPU time per iteration (one impact). Errors
// are rel_error = |v - v_ref|_M / |v0|_M from the sweep, over the rows whose status is ok,
// measured against the documented error bound of the generated routines: kappa u with
// kappa = cond(J) / sqrt(nr) (nr the normal ratio) and u the unit roundoff of the row's scalar.
#pragma once

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

namespace impactgen_report {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kBoundLimit = 1e6;  // the accuracy target covers hard cases with kappa <= this
constexpr const char* kBoundLimitText = "1e6";
constexpr double kErrorTarget = 10;  // ... and asks for rel_error <= 10 kappa u
// the documented bound's amplification (cond(H) = 1 for format v1)
constexpr const char* kKappa = "cond(H) cond(J) / sqrt(nr)";
constexpr double kSpeedTarget = 10;  // default generated >= 10x the dynamic generic path
constexpr const char* kSpeedModel = "double_pendulum_wall";
constexpr double kEigenTarget = 20;      // issue 9: default >= 20x Eigen with dynamic sizes
constexpr int kEigenTargetMaxSize = 10;  // ... on every chain up to this size
constexpr double kCofactorTarget = 1.5;  // issue 9: default within 1.5x of cofactor
constexpr const char* kChainFamily = "chain";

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

// ---------------------------------------------------------------------------------------------
// Inputs (load.cpp).

// One benchmark: its median time and its counters.
struct Timing {
  double ns = kNaN;  // median CPU time per iteration
  std::map<std::string, double> counters;
};

// One Google Benchmark run: the context and the runs by name.
struct Bench {
  nlohmann::json context;
  std::map<std::string, Timing> runs;  // by run name
  int repetitions = 1;

  const Timing* find(const std::string& name) const;
  double ns(const std::string& name) const;
  double counter(const std::string& name, const std::string& key) const;
  std::string context_text(const char* key) const;  // "unknown" when absent
};

// One case, method and scalar of the error sweep.
struct SweepRow {
  std::string model, family, method, scalar, status;
  double parameter = kNaN, cond_j = kNaN, cond_a = kNaN, normal_ratio = kNaN, det_ratio = kNaN,
         rel_error = kNaN;
  double cond_h = 1;  // cond2(D^-1/2 M D^-1/2), D = diag(M): 1 for format v1 (and older sweeps)

  // the bound's amplification
  double kappa() const { return cond_h * cond_j / std::sqrt(normal_ratio); }
};

// The generation record of one model's sympy peer (<stem>_sympy.json).
struct SympyRecord {
  bool available = false;
  std::string reason;         // why not, when unavailable
  double ops = kNaN;          // `// Total ops` of impact_sympy
  double cpu_seconds = kNaN;  // parsing to printing, without starting Python and importing sympy
  double import_seconds = kNaN;
  std::string version;
};

// reads a Google Benchmark JSON file: the median aggregates, else the single runs
Bench read_bench(const std::string& path);
// reads the error sweep's JSON file (impactgen_error_sweep --out)
std::vector<SweepRow> read_sweep(const std::string& path);
// reads every <stem>_sympy.json of dir, by stem
std::map<std::string, SympyRecord> read_sympy_records(const std::string& dir);
// the unit roundoff of "float" or "double"
double unit_roundoff(const std::string& scalar);
// the text between separators
std::vector<std::string> split(const std::string& text, char separator);

// ---------------------------------------------------------------------------------------------
// Statistics and queries (stats.cpp).

// Error statistics over the hard cases of one (model, method, scalar).
struct ErrorStats {
  int cases = 0;
  int not_ok = 0;              // status other than ok (no error to compare)
  std::vector<double> errors;  // rel_error of the ok cases, sorted
  int bound_cases = 0;         // cases with kappa <= kBoundLimit
  int bound_not_ok = 0;        // ... whose status is not ok
  int bound_violations = 0;    // ... ok with rel_error > kErrorTarget kappa u
  double worst_ratio = kNaN;   // max rel_error / (kappa u) over the ok ones

  double median() const;
  double worst() const { return errors.empty() ? kNaN : errors.back(); }
  bool target_met() const { return bound_cases > 0 && bound_not_ok == 0 && bound_violations == 0; }
};

using StatsKey = std::tuple<std::string, std::string, std::string>;  // model, method, scalar

// by (model, method, scalar), or with by_family by ("model / family", method, scalar)
std::map<StatsKey, ErrorStats> error_stats(const std::vector<SweepRow>& rows, bool by_family);

// A method of the one-contact tables: its benchmark key and its label.
struct MethodInfo {
  std::string key;
  std::string label;
};

// What the report knows of one model (or one size of a scaling family).
struct ModelInfo {
  std::string contact;           // the benchmarked (first) contact
  std::string default_strategy;  // what auto chooses
  double coordinates = kNaN, bilateral_rows = kNaN;
  bool generalized = false;  // format v2: generalized coordinates, M(q)
  std::vector<std::string> sets;
};

// The models of one benchmark run, with the queries on its timings.
struct Timings {
  Bench bench;
  std::vector<std::string> strategies;      // the generator's, in bench_strategies order
  std::map<std::string, ModelInfo> models;  // every model with one-contact timings

  // the benchmark name of the model's first contact by method and scalar
  std::string impact_name(const std::string& model, const std::string& method,
                          const std::string& scalar) const;
  // its median time (NaN when not measured)
  double impact_ns(const std::string& model, const std::string& method,
                   const std::string& scalar) const;
  // the time of generic_qr_dynamic over the method's, same scalar
  double speedup(const std::string& model, const std::string& method,
                 const std::string& scalar) const;
  // a counter of the generation benchmark of the model and strategy
  double generation(const std::string& model, const std::string& strategy,
                    const std::string& counter) const;
};

// the models, their default strategies and the strategies of a benchmark run
Timings collect_timings(Bench bench);

// Everything the report reads.
struct Report {
  Timings models;   // impactgen_bench over models/ and models/hard/
  Timings scaling;  // impactgen_bench_scaling (may be empty)
  std::vector<SweepRow> sweep;
  std::map<StatsKey, ErrorStats> stats;
  std::map<StatsKey, ErrorStats> family_stats;  // keyed by "model / family"
  std::string command;
  std::string revision;    // of the sources measured
  std::string models_dir;  // models/, to tell the hard-case models (models/hard/) apart
  std::map<std::string, SympyRecord> sympy;          // the peer's records, by model
  std::map<std::string, SympyRecord> scaling_sympy;  // ... of the scaling families

  // the model's name, marked when it is of format v2 (generalized coordinates) and when it is a
  // hard-case model (models/hard/<model>.toml)
  std::string model_cell(const std::string& model) const;
  // the sweep statistics of the model's default generated routine
  const ErrorStats* default_stats(const std::string& model, const std::string& scalar) const;
  const ErrorStats* find_stats(const std::string& model, const std::string& method,
                               const std::string& scalar) const;
  bool has_hard_cases(const std::string& model) const;
};

// the one-contact methods in table order: every strategy, the generic paths, sympy
std::vector<MethodInfo> methods(const Timings& t);
// the label of a method key (the key itself when unknown)
std::string label_of(const Timings& t, const std::string& method);
// the methods of the sweep in table order (known ones first)
std::vector<std::string> sweep_methods(const Report& r);

// One size of a scaling family (chain_05: family "chain", size 5).
struct ScalingSize {
  std::string model;
  int size = 0;
};
// the sizes of every family of the scaling run, by family, in increasing size
std::map<std::string, std::vector<ScalingSize>> scaling_families(const Timings& t);

// ---------------------------------------------------------------------------------------------
// Formatting (stats.cpp) and the document (targets.cpp, markdown.cpp, scaling.cpp, svg.cpp).

std::string fmt_ns(double ns);
std::string fmt_ratio(double r);       // 12.3x
std::string fmt_time_ratio(double r);  // 0.77
std::string fmt_err(double e);
std::string fmt_count(double c);
// "| a | b |" as a Markdown table row
std::string row(const std::vector<std::string>& cells);
// a table's head row and its alignment row (the first column left, the others right)
std::string table_head(const std::vector<std::string>& cells);
// worst rel_error / (kappa u) over the cases with kappa <= kBoundLimit, with the not-ok count
std::string worst_cell(const ErrorStats* s);

// the Targets section: every target of the report, met or not, and why not
std::string targets_section(const Report& r);
// the headline table (README and benchmarks.md)
std::string headline_table(const Report& r);
// the whole of docs/benchmarks.md; plots are the Markdown of the per-model plots
std::string markdown_document(const Report& r, const std::string& plots,
                              const std::string& scaling_plots);
// the scaling section (empty without a scaling run)
std::string scaling_section(const Report& r, const std::string& plots);

// time per impact against error for one model (empty without hard cases)
std::string svg_model_plot(const Report& r, const std::string& model);
// The scaling plots: file name (without directory) and SVG text.
struct NamedSvg {
  std::string file, title, svg;
};
std::vector<NamedSvg> svg_scaling_plots(const Report& r);

}  // namespace impactgen_report
