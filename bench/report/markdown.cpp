// @file markdown.cpp: the sections of docs/benchmarks.md about the models of models/ and
// models/hard/: the headline, the peers, the machine, the timings, the accuracy against the
// documented bound, op counts and generation, impact sets; and the document that joins them.
#include <set>

#include "report.hpp"

namespace impactgen_report {

namespace {

// the machine, compiler and method of the measurements
std::string machine_section(const Report& r) {
  const nlohmann::json& c = r.models.bench.context;  // load_avg is an array
  std::string load = "unknown";
  if (c.contains("load_avg") && c.at("load_avg").is_array()) {
    load.clear();
    for (const auto& x : c.at("load_avg"))
      load += (load.empty() ? "" : ", ") + format("%.2f", x.get<double>());
  }
  std::string out = "## Machine and method\n\n";
  out += table_head({"item", "value"});
  out += row({"CPU (/proc/cpuinfo)", r.models.bench.context_text("cpu_model")});
  out += row({"cores", r.models.bench.context_text("num_cpus") + " at " +
                           r.models.bench.context_text("mhz_per_cpu") + " MHz"});
  out += row({"load average at start", load});
  out += row({"compiler", r.models.bench.context_text("compiler")});
  out += row({"build type", r.models.bench.context_text("build_type") + " (impactgen_bench)"});
  out += row({"Eigen", r.models.bench.context_text("eigen_version")});
  out += row({"Google Benchmark library", "Debian libbenchmark-dev, built as " +
                                              r.models.bench.context_text("library_build_type") +
                                              " (the library, not the timed code)"});
  out += row({"date", r.models.bench.context_text("date")});
  if (!r.revision.empty()) out += row({"sources", "git " + r.revision});
  out += row({"statistic",
              format("median of %d repetitions, CPU time per impact", r.models.bench.repetitions)});
  out += row({"states", r.models.bench.context_text("states_per_benchmark") +
                            " admissible states per benchmark, cycled through"});
  out += "\n";
  out +=
      "Every benchmark cycles through the same admissible states of the model (positions on the "
      "constraint manifold with the contact closed, velocities with C v + c = 0, approaching), "
      "at the model's default parameters. The generated routines take (q, [t,] v0, parameters). "
      "The generic and dense paths take the same inputs: their times include evaluating C, b, "
      "the masses (format v2: M(q)) and dphi/dt with the generated routines and copying them into "
      "Eigen objects "
      "(the `C, b, m` column times that part alone). Errors come from the hard-case sweep "
      "(`impactgen_error_sweep`): rel_error = |v - v_ref|_M / |v0|_M against a reference at 50+ "
      "digits, over the cases whose status is ok; u is the unit roundoff of the scalar "
      "(1.1e-16 double, 6.0e-8 float).\n\n";
  const std::string open = r.models.bench.context_text("open_contact_models");
  if (open != "unknown" && !open.empty()) {
    out += "The contact of " + open +
           " cannot close at the default parameters (the hard cases move it): their states lie on "
           "the constraint manifold with the contact open, which the routines do not read.\n\n";
  }
  if (!r.command.empty()) out += "Regenerate with `" + r.command + "`.\n\n";
  return out;
}

// the text above the peer table: what the peers are and how they are measured
std::string peer_intro(const Report& r) {
  std::string out =
      "What a user would otherwise write: the paper's closed form in sympy "
      "(`bench/sympy_closed_form.py`: C = jacobian of the constraints and velocity-constraint "
      "rows, b = grad phi, a = C M^-1 C^T, `a.adjugate()` and `a.det()`, R = -M^-1 (b - C^T "
      "adj(a) C M^-1 b / det(a)), mu = (1 + e) gamma0 / sum m R^2, v = v0 + mu R; for a format "
      "v2 model M(q) = sum m J^T J + Jw^T I Jw from the jacobians of the positions and angles "
      "(a spatial body's Jw: vee(R^T dR/dq_i), `trigsimp`ed), M^-1 x by `M.LUsolve(x)` (as "
      "sympy.physics.mechanics solves M(q); `M.inv()` exceeds the time limit on a 3x3 "
      "rotational block) and mu = (1 + e) gamma0 / R^T M R; `sympy.cse`, "
      "sympy's C++ printer with constants in Scalar and integer powers as products; velocities "
      "only, no status, no conditioning), or Eigen with dynamic sizes (`generic_impact` on "
      "`Eigen::MatrixX`: Householder QR, with C, b and the masses from the generated routines; "
      "for a format v2 model the mass-matrix overload with M(q): Cholesky (LLT) of the "
      "diagonally scaled M, the same QR in w = L^T v). "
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
      ". The errors are the worst rel_error / (kappa u), kappa = %s, over the hard cases with "
      "kappa <= %s (the accuracy tables below give median and worst errors).\n\n",
      kKappa, kBoundLimitText);
  return out;
}

// the sympy peer's generation time, with the reason where it has no header
std::string sympy_generation_cell(const SympyRecord* rec) {
  if (rec == nullptr) return "–";
  std::string cell =
      std::isfinite(rec->cpu_seconds) ? format("%.2f s", rec->cpu_seconds) : std::string("–");
  if (!rec->available) cell += " (" + rec->reason + ")";
  return cell;
}

// one model's row of the peer table
std::vector<std::string> peer_row(const Report& r, const std::string& model,
                                  const ModelInfo& info) {
  const Timings& t = r.models;
  const double def = t.impact_ns(model, "generated_default", "double");
  const double sympy = t.impact_ns(model, "sympy", "double");
  const std::string sympy_bench = t.impact_name(model, "sympy", "double");
  const auto rec = r.sympy.find(model);
  const double generation = t.bench.ns("generate/" + model + "/" + info.default_strategy);
  std::vector<std::string> cells = {r.model_cell(model) + " (" + fmt_count(info.coordinates) +
                                        ", " + fmt_count(info.bilateral_rows) + ")",
                                    info.default_strategy + " " + fmt_ns(def)};
  for (const std::string& strategy : t.strategies)
    cells.push_back(fmt_ns(t.impact_ns(model, "generated_" + strategy, "double")));
  const double check = t.bench.counter(sympy_bench, "check_ratio");
  cells.insert(
      cells.end(),
      {fmt_ns(sympy), fmt_ns(t.impact_ns(model, "generic_qr_dynamic", "double")),
       fmt_time_ratio(def / sympy), fmt_ratio(t.speedup(model, "generated_default", "double")),
       fmt_count(t.generation(model, info.default_strategy, "ops_impact")),
       fmt_count(t.bench.counter(sympy_bench, "ops")),
       std::isfinite(generation) ? format("%.1f ms", generation / 1e6) : "–",
       sympy_generation_cell(rec == r.sympy.end() ? nullptr : &rec->second),
       worst_cell(r.default_stats(model, "double")),
       worst_cell(r.find_stats(model, "sympy", "double")),
       std::isfinite(check) ? format("%.2g", check) : "–"});
  return cells;
}

// The peer table: the generated routines against the sympy closed form and Eigen, per model.
std::string peer_section(const Report& r) {
  std::string out = "## Peers: the sympy closed form and Eigen\n\n" + peer_intro(r);
  std::vector<std::string> head = {"model (n, k)", "default"};
  for (const std::string& strategy : r.models.strategies) head.push_back(strategy);
  head.insert(head.end(), {"sympy", "Eigen dynamic", "default / sympy", "Eigen / default",
                           "ops: default", "ops: sympy", "generation: impactgen",
                           "generation: sympy", "error: default", "error: sympy", "check"});
  out += table_head(head);
  std::string unavailable;
  for (const auto& [model, info] : r.models.models) {
    out += row(peer_row(r, model, info));
    const auto rec = r.sympy.find(model);
    if (rec != r.sympy.end() && !rec->second.available)
      unavailable += "- " + model + ": " + rec->second.reason + "\n";
  }
  out += "\n";
  if (!unavailable.empty()) out += "No sympy peer for:\n\n" + unavailable + "\n";
  out +=
      "The peer computes the velocities only; the default routine also checks its inputs and "
      "returns a status, its conditioning, the multipliers, mu and the normal velocities "
      "before and after, and (qr) projects by MGS2 of J. The error columns show what the "
      "closed form costs in accuracy on the hard cases: adj(a) / det(a) grows like cond(J)^2, "
      "and sympy's expanded polynomials cancel far from the origin (offset_pendulum). The "
      "Targets section above says which model misses which target and why.\n\n";
  return out;
}

// time per impact of every method and model in one scalar
std::string timing_section(const Report& r, const std::string& scalar) {
  std::string out = "## Time per impact (" + scalar + ")\n\n";
  out +=
      "Median time per impact; in parentheses the speed-up against the dynamic-size generic "
      "path (`generic_impact` on `Eigen::MatrixX`) measured in the same run.\n\n";
  std::vector<std::string> head = {"model", "contact", "n", "k", "default"};
  for (const MethodInfo& m : methods(r.models)) head.push_back(m.label);
  if (scalar == "double") head.push_back("C, b, m");
  out += table_head(head);
  for (const auto& [model, info] : r.models.models) {
    std::vector<std::string> cells = {r.model_cell(model), info.contact,
                                      fmt_count(info.coordinates), fmt_count(info.bilateral_rows),
                                      info.default_strategy};
    for (const MethodInfo& m : methods(r.models)) {
      const double ns = r.models.impact_ns(model, m.key, scalar);
      std::string cell = fmt_ns(ns);
      if (m.key != "generic_qr_dynamic" && std::isfinite(ns))
        cell += " (" + fmt_ratio(r.models.speedup(model, m.key, scalar)) + ")";
      cells.push_back(cell);
    }
    if (scalar == "double")
      cells.push_back(fmt_ns(r.models.impact_ns(model, "model_data", scalar)));
    out += row(cells);
  }
  return out + "\n";
}

// median and worst errors of every method and model in one scalar
std::string accuracy_section(const Report& r, const std::string& scalar) {
  std::string out = "## Accuracy over the hard cases (" + scalar + ")\n\n";
  out += format(
      "Over every case of every family of the model: the cases whose status is not ok "
      "(degenerate: no answer), the median and worst rel_error of the others, and the "
      "worst rel_error / (kappa u), kappa = %s, over the ok cases with kappa <= %s.\n\n",
      kKappa, kBoundLimitText);
  out += table_head({"model", "method", "cases", "not ok", "median error", "worst error",
                     format("worst / (kappa u), kappa <= %s", kBoundLimitText)});
  std::set<std::string> models;
  for (const auto& [key, s] : r.stats) models.insert(std::get<0>(key));
  for (const std::string& model : models)
    for (const std::string& method : sweep_methods(r)) {
      const ErrorStats* s = r.find_stats(model, method, scalar);
      if (s == nullptr) continue;
      out += row({r.model_cell(model), label_of(r.models, method), format("%d", s->cases),
                  format("%d", s->not_ok), fmt_err(s->median()), fmt_err(s->worst()),
                  std::isfinite(s->worst_ratio) ? format("%.3g", s->worst_ratio) : "–"});
    }
  return out + "\n";
}

// The worst rel_error / (kappa u) of one decade of kappa and one method.
struct Bin {
  double worst = kNaN;  // over the ok cases
  int not_ok = 0;
};

// the double rows of the sweep by decade of kappa (17: 1e17 and up, or not finite) and method
std::map<int, std::map<std::string, Bin>> kappa_bins(const std::vector<SweepRow>& sweep) {
  std::map<int, std::map<std::string, Bin>> bins;
  for (const SweepRow& c : sweep) {
    if (c.scalar != "double") continue;
    const double kappa = c.kappa();
    const int decade = std::isfinite(kappa) && kappa >= 1
                           ? std::min(17, static_cast<int>(std::floor(std::log10(kappa))))
                           : 17;
    Bin& bin = bins[decade][c.method];
    if (c.status == "ok" && std::isfinite(c.rel_error)) {
      const double ratio = c.rel_error / (kappa * unit_roundoff("double"));
      if (!(ratio <= bin.worst)) bin.worst = ratio;
    } else {
      ++bin.not_ok;
    }
  }
  return bins;
}

// worst rel_error / (kappa u) by decade of kappa, per method (double)
std::string conditioning_section(const Report& r) {
  std::string out = "## Error against the documented bound (double)\n\n";
  out += format(
      "The worst rel_error / (kappa u), kappa = %s, over all hard cases of all models, by "
      "decade of kappa (ok cases; in parentheses how many were not ok). A method within the "
      "documented bound keeps this bounded; a method whose error grows like cond(J)^2 u shows "
      "it growing with kappa.\n\n",
      kKappa);
  const std::vector<std::string> ms = sweep_methods(r);
  std::vector<std::string> head = {"kappa"};
  for (const std::string& m : ms) head.push_back(label_of(r.models, m));
  out += table_head(head);
  for (const auto& [decade, by_method] : kappa_bins(r.sweep)) {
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

// a section's heading and its first paragraph
std::string section_start(const std::string& title, const std::string& intro) {
  return "## " + title + "\n\n" + intro + "\n\n";
}

// op counts, header sizes and generation times of every strategy
std::string generation_section(const Report& r) {
  std::string out = section_start(
      "Op counts and generation time",
      "Ops are the `// Total ops` comments of the generated header (`+ - * /` and calls "
      "after CSE): the benchmarked contact's impact routine, the first impact set's routine "
      "before its LCPs, and the whole header. Generation is load_model + "
      "build_symbolic_model + emit_header in process (what `impactgen generate` does short "
      "of writing the file). `ps / op` is the double time per impact over the impact "
      "routine's ops: how far the routine is from one op per cycle.");
  out += table_head({"model", "strategy", "ops impact", "ops set", "ops header", "header",
                     "generation", "time per impact", "ps / op"});
  for (const auto& [model, info] : r.models.models)
    for (const std::string& strategy : r.models.strategies) {
      const std::string gen = "generate/" + model + "/" + strategy;
      const double ops = r.models.bench.counter(gen, "ops_impact");
      const double ns = r.models.impact_ns(model, "generated_" + strategy, "double");
      out += row({r.model_cell(model),
                  strategy == info.default_strategy ? strategy + " (default)" : strategy,
                  fmt_count(ops), fmt_count(r.models.bench.counter(gen, "ops_set")),
                  fmt_count(r.models.bench.counter(gen, "ops_header")),
                  format("%.1f kB", r.models.bench.counter(gen, "header_bytes") / 1000),
                  format("%.1f ms", r.models.bench.ns(gen) / 1e6), fmt_ns(ns),
                  ops > 0 ? format("%.0f", 1000 * ns / ops) : "–"});
    }
  return out + "\n";
}

// the impact sets: generated enumeration against Lemke
std::string sets_section(const Report& r) {
  std::string out = section_start(
      "Impact sets: enumeration against Lemke",
      "The two-phase law of an impact set (theory.md section 3) by the generated set routine "
      "(active-set enumeration, `impactgen::two_phase_law`), and on the very same data (D, "
      "q1, R, u_free formed once per state in double) by `two_phase_law` alone and by the "
      "same law with Lemke's method (`impactgen::solve_lcp` for both LCPs). "
      "`multi_contact_impact` is the generic runtime path end to end (Lemke). Every state "
      "used is one where enumeration and Lemke agree on the velocities to 1e-9.");
  out += table_head({"model / set", "contacts", "generated (default)", "generated (default, float)",
                     "law: enumeration", "law: Lemke", "Lemke pivots", "enumeration speed-up",
                     "multi_contact_impact"});
  for (const auto& [model, info] : r.models.models)
    for (const std::string& set : info.sets) {
      const std::string p = "set/" + model + "/" + set + "/";
      const double enumeration = r.models.bench.ns(p + "law_enumeration/double");
      const double lemke = r.models.bench.ns(p + "law_lemke/double");
      out += row({model + " / " + set,
                  fmt_count(r.models.bench.counter(p + "law_enumeration/double", "contacts")),
                  fmt_ns(r.models.bench.ns(p + "generated_" + info.default_strategy + "/double")),
                  fmt_ns(r.models.bench.ns(p + "generated_" + info.default_strategy + "/float")),
                  fmt_ns(enumeration), fmt_ns(lemke),
                  format("%.1f", r.models.bench.counter(p + "law_lemke/double", "lemke_pivots")),
                  fmt_ratio(lemke / enumeration),
                  fmt_ns(r.models.bench.ns(p + "generic_lemke/double"))});
    }
  return out + "\n";
}

}  // namespace

// the models with hard cases, kSpeedModel and the format v2 models: default time, peers, errors
std::string headline_table(const Report& r) {
  std::string out =
      table_head({"model", "default strategy", "time per impact", "speed-up vs dynamic generic",
                  "sympy closed form", "default / sympy", "worst error / (kappa u), hard cases",
                  "sympy: worst error / (kappa u)"});
  for (const auto& [model, info] : r.models.models) {
    if (!r.has_hard_cases(model) && model != kSpeedModel && !info.generalized) continue;
    const double def = r.models.impact_ns(model, "generated_default", "double");
    const double sympy = r.models.impact_ns(model, "sympy", "double");
    out += row({r.model_cell(model), info.default_strategy, fmt_ns(def),
                fmt_ratio(r.models.speedup(model, "generated_default", "double")), fmt_ns(sympy),
                fmt_time_ratio(def / sympy), worst_cell(r.default_stats(model, "double")),
                worst_cell(r.find_stats(model, "sympy", "double"))});
  }
  out += "\n";
  out += format(
      "Double precision; the error columns cover the hard cases with kappa = %s <= %s "
      "(target: <= %.0f), the amplification of the documented error bound n kappa eps of the "
      "generated routines (nr: the normal ratio; H: M(q) in its diagonal scaling, cond(H) = 1 for "
      "format v1; docs/theory.md); (hard/) marks the hard-case models of models/hard/, (v2) the "
      "models of format v2 (generalized coordinates and rigid bodies, M(q)). The sympy closed "
      "form is the paper's formula as a sympy user writes it (`bench/sympy_closed_form.py`): "
      "velocities only, no status, no conditioning; default / sympy below 1 means the "
      "default routine is faster.\n",
      kKappa, kBoundLimitText, kErrorTarget);
  return out;
}

std::string markdown_document(const Report& r, const std::string& plots,
                              const std::string& scaling_plots) {
  std::string md = "# Benchmarks\n\n";
  md +=
      "<!-- Written by impactgen_report (bench/report/); do not edit: regenerate with "
      "scripts/report.sh. -->\n\n";
  md +=
      "Speed and accuracy of every way impactgen computes an impact: the generated routines "
      "(every strategy), the generic Eigen path with dynamic and fixed sizes, and a dense "
      "KKT solve, next to the peer a user would otherwise write (the paper's closed form "
      "from sympy); how they scale with the size of a chain and of Newton's cradle; the "
      "two-phase law of impact sets by enumeration and by Lemke's method; generation time and "
      "op counts.\n\n";
  md += "## Headline\n\n" + headline_table(r) + "\n";
  md += targets_section(r);
  md += peer_section(r);
  md += scaling_section(r, scaling_plots);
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
  return md;
}

}  // namespace impactgen_report
