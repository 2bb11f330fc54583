// @file scaling.cpp: the scaling section of docs/benchmarks.md: the families written from their
// size (bench/scaling_models.py), timed by impactgen_bench_scaling: time per impact of every
// strategy, Eigen with dynamic sizes and the sympy closed form, ops, header size and generation
// time against N, and the cradles' impact sets.
#include "report.hpp"

namespace impactgen_report {

namespace {

// "n, k" of one size
std::string dimensions(const ModelInfo& info) {
  return fmt_count(info.coordinates) + ", " + fmt_count(info.bilateral_rows);
}

// the sympy peer's generation time of a scaling model, or why there is none
std::string sympy_generation(const Report& r, const std::string& model) {
  const auto rec = r.scaling_sympy.find(model);
  if (rec == r.scaling_sympy.end()) return "–";
  if (!rec->second.available) return rec->second.reason;
  return format("%.2f s", rec->second.cpu_seconds);
}

// time per impact of the first contact: every strategy, Eigen dynamic, sympy, and the ratios
std::string time_table(const Report& r, const std::vector<ScalingSize>& sizes) {
  const Timings& t = r.scaling;
  std::vector<std::string> head = {"N", "n, k", "default"};
  for (const std::string& s : t.strategies) head.push_back(s);
  head.insert(head.end(), {"Eigen dynamic", "C, b, m", "sympy", "Eigen / default",
                           "default / cofactor", "default / sympy"});
  std::string out = table_head(head);
  for (const ScalingSize& size : sizes) {
    const ModelInfo& info = t.models.at(size.model);
    const double def = t.impact_ns(size.model, "generated_default", "double");
    const double sympy = t.impact_ns(size.model, "sympy", "double");
    std::vector<std::string> cells = {format("%d", size.size), dimensions(info),
                                      info.default_strategy};
    for (const std::string& s : t.strategies)
      cells.push_back(fmt_ns(t.impact_ns(size.model, "generated_" + s, "double")));
    cells.insert(cells.end(),
                 {fmt_ns(t.impact_ns(size.model, "generic_qr_dynamic", "double")),
                  fmt_ns(t.impact_ns(size.model, "model_data", "double")), fmt_ns(sympy),
                  fmt_ratio(t.speedup(size.model, "generated_default", "double")),
                  fmt_time_ratio(def / t.impact_ns(size.model, "generated_cofactor", "double")),
                  fmt_time_ratio(def / sympy)});
    out += row(cells);
  }
  return out + "\n";
}

// ops of the first contact's routine, header size and generation time of every strategy, and
// the sympy peer's ops and generation time
std::string cost_table(const Report& r, const std::vector<ScalingSize>& sizes) {
  const Timings& t = r.scaling;
  std::vector<std::string> head = {"N"};
  for (const std::string& s : t.strategies) head.push_back("ops: " + s);
  head.push_back("ops: sympy");
  for (const std::string& s : t.strategies) head.push_back("header: " + s);
  for (const std::string& s : t.strategies) head.push_back("generation: " + s);
  head.push_back("generation: sympy");
  std::string out = table_head(head);
  for (const ScalingSize& size : sizes) {
    std::vector<std::string> cells = {format("%d", size.size)};
    for (const std::string& s : t.strategies)
      cells.push_back(fmt_count(t.generation(size.model, s, "ops_impact")));
    cells.push_back(
        fmt_count(t.bench.counter(t.impact_name(size.model, "sympy", "double"), "ops")));
    for (const std::string& s : t.strategies)
      cells.push_back(format("%.1f kB", t.generation(size.model, s, "header_bytes") / 1000));
    for (const std::string& s : t.strategies)
      cells.push_back(format("%.1f ms", t.bench.ns("generate/" + size.model + "/" + s) / 1e6));
    cells.push_back(sympy_generation(r, size.model));
    out += row(cells);
  }
  return out + "\n";
}

// the impact sets of a family: every strategy's set routine against multi_contact_impact
std::string set_table(const Report& r, const std::vector<ScalingSize>& sizes) {
  const Timings& t = r.scaling;
  std::vector<std::string> head = {"N", "contacts"};
  for (const std::string& s : t.strategies) head.push_back("set: " + s);
  for (const std::string& s : t.strategies) head.push_back("ops set: " + s);
  head.insert(head.end(), {"law: enumeration", "law: Lemke", "multi_contact_impact", "Lemke pivots",
                           "Lemke / default"});
  std::string out = table_head(head);
  for (const ScalingSize& size : sizes) {
    const ModelInfo& info = t.models.at(size.model);
    if (info.sets.empty()) continue;
    const std::string p = "set/" + size.model + "/" + info.sets[0] + "/";
    std::vector<std::string> cells = {
        format("%d", size.size),
        fmt_count(t.bench.counter(p + "law_enumeration/double", "contacts"))};
    for (const std::string& s : t.strategies)
      cells.push_back(fmt_ns(t.bench.ns(p + "generated_" + s + "/double")));
    for (const std::string& s : t.strategies)
      cells.push_back(fmt_count(t.generation(size.model, s, "ops_set")));
    const double lemke = t.bench.ns(p + "generic_lemke/double");
    cells.insert(
        cells.end(),
        {fmt_ns(t.bench.ns(p + "law_enumeration/double")),
         fmt_ns(t.bench.ns(p + "law_lemke/double")), fmt_ns(lemke),
         format("%.1f", t.bench.counter(p + "generic_lemke/double", "lemke_pivots")),
         fmt_ratio(lemke / t.bench.ns(p + "generated_" + info.default_strategy + "/double"))});
    out += row(cells);
  }
  return out + "\n";
}

// what the families are and how they are measured
std::string scaling_intro(const Report& r) {
  const Timings& t = r.scaling;
  std::string out = format(
      "Two families written from their size N by `bench/scaling_models.py` when the benchmarks "
      "are built (into the build directory, not models/): **chain** N, a planar pendulum of N "
      "point masses on rigid links from a fixed pivot (n = 2N coordinates, k = N bilateral "
      "constraints), whose last bob strikes the wall x = d; **cradle** N, Newton's cradle of N "
      "equal balls on a line (n = N, k = 0) with its N - 1 contacts and the impact set `cradle` "
      "that closes them all at once. `impactgen_bench_scaling` times them like the models "
      "above, in double: the first contact's routine of every strategy, Eigen with dynamic "
      "sizes (`generic_impact`, its time includes `C, b, m`, the evaluation of the model data) "
      "and the sympy closed form, which runs in increasing N up to the first size it cannot "
      "build within 60 s CPU; the cradles' impact sets by every strategy and by "
      "`multi_contact_impact` (Lemke). Median of %d repetitions, in the same run; generation "
      "is load + build + emit in process (the sympy column: the script's CPU time).",
      t.bench.repetitions);
  const std::string open = t.bench.context_text("open_contact_models");
  if (open != "unknown" && !open.empty())
    out += " The one-contact states of " + open +
           " leave the other contacts open (random positions rarely order every ball); the "
           "routines of a contact between two balls do not read the positions.";
  return out + "\n\n";
}

}  // namespace

// the tables of every scaling family, then the plots
std::string scaling_section(const Report& r, const std::string& plots) {
  const auto families = scaling_families(r.scaling);
  if (families.empty()) return "";
  std::string out = "## Scaling: chains and Newton's cradle\n\n" + scaling_intro(r);
  for (const auto& [family, sizes] : families) {
    out += "### " + family + ": time per impact\n\n" + time_table(r, sizes);
    out += "### " + family + ": ops, header size and generation time\n\n" + cost_table(r, sizes);
    bool has_sets = false;
    for (const ScalingSize& s : sizes) has_sets |= !r.scaling.models.at(s.model).sets.empty();
    if (has_sets) out += "### " + family + ": impact sets\n\n" + set_table(r, sizes);
  }
  return out + plots;
}

}  // namespace impactgen_report
