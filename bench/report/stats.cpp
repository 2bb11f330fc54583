// @file stats.cpp: the statistics of impactgen_report: error statistics of the sweep against the
// documented bound, the models and strategies of a benchmark run and the queries on its
// timings, and the cell formats every table shares.
#include <algorithm>
#include <filesystem>
#include <set>

#include "report.hpp"

namespace impactgen_report {

// the median of the sorted errors
double ErrorStats::median() const {
  if (errors.empty()) return kNaN;
  const std::size_t m = errors.size() / 2;
  return errors.size() % 2 ? errors[m] : 0.5 * (errors[m - 1] + errors[m]);
}

// counts, errors and worst rel_error / (kappa u) per key
std::map<StatsKey, ErrorStats> error_stats(const std::vector<SweepRow>& rows, bool by_family) {
  std::map<StatsKey, ErrorStats> stats;
  for (const SweepRow& r : rows) {
    ErrorStats& s = stats[{by_family ? r.model + " / " + r.family : r.model, r.method, r.scalar}];
    ++s.cases;
    const bool ok = r.status == "ok" && std::isfinite(r.rel_error);
    if (!ok) ++s.not_ok;
    if (ok) s.errors.push_back(r.rel_error);
    if (!(r.kappa() <= kBoundLimit)) continue;
    ++s.bound_cases;
    if (!ok) {
      ++s.bound_not_ok;
      continue;
    }
    const double ratio = r.rel_error / (r.kappa() * unit_roundoff(r.scalar));
    if (ratio > kErrorTarget) ++s.bound_violations;
    if (!(ratio <= s.worst_ratio)) s.worst_ratio = ratio;
  }
  for (auto& [key, s] : stats) std::sort(s.errors.begin(), s.errors.end());
  return stats;
}

std::string Timings::impact_name(const std::string& model, const std::string& method,
                                 const std::string& scalar) const {
  const ModelInfo& info = models.at(model);
  const std::string m =
      method == "generated_default" ? "generated_" + info.default_strategy : method;
  return "impact/" + model + "/" + info.contact + "/" + m + "/" + scalar;
}

double Timings::impact_ns(const std::string& model, const std::string& method,
                          const std::string& scalar) const {
  return models.count(model) ? bench.ns(impact_name(model, method, scalar)) : kNaN;
}

double Timings::speedup(const std::string& model, const std::string& method,
                        const std::string& scalar) const {
  return impact_ns(model, "generic_qr_dynamic", scalar) / impact_ns(model, method, scalar);
}

double Timings::generation(const std::string& model, const std::string& strategy,
                           const std::string& counter) const {
  return bench.counter("generate/" + model + "/" + strategy, counter);
}

// the strategies of the run: the context's list (bench_strategies), else those timed
std::vector<std::string> strategies_of(const Bench& bench) {
  std::vector<std::string> names;
  for (const std::string& name : split(bench.context_text("strategies"), ' '))
    if (!name.empty() && name != "unknown") names.push_back(name);
  if (!names.empty()) return names;
  for (const auto& [name, timing] : bench.runs) {
    const std::vector<std::string> parts = split(name, '/');
    if (parts.size() == 3 && parts[0] == "generate" &&
        std::find(names.begin(), names.end(), parts[2]) == names.end())
      names.push_back(parts[2]);
  }
  return names;
}

// the models (from the impact/ runs), their sets and default strategies
Timings collect_timings(Bench bench) {
  Timings t;
  t.bench = std::move(bench);
  t.strategies = strategies_of(t.bench);
  for (const auto& [name, timing] : t.bench.runs) {
    const std::vector<std::string> parts = split(name, '/');
    if (parts.size() == 5 && parts[0] == "impact") t.models[parts[1]].contact = parts[2];
  }
  for (const auto& [name, timing] : t.bench.runs) {
    const std::vector<std::string> parts = split(name, '/');
    if (parts.size() == 5 && parts[0] == "set" && t.models.count(parts[1])) {
      auto& sets = t.models[parts[1]].sets;
      if (std::find(sets.begin(), sets.end(), parts[2]) == sets.end()) sets.push_back(parts[2]);
    }
  }
  for (auto& [model, info] : t.models)
    for (const std::string& strategy : t.strategies) {
      if (t.generation(model, strategy, "is_default") == 1) info.default_strategy = strategy;
      info.coordinates = t.generation(model, strategy, "coordinates");
      info.bilateral_rows = t.generation(model, strategy, "bilateral_rows");
      info.generalized = t.generation(model, strategy, "generalized") == 1;
    }
  return t;
}

// the model name, with " (v2)" for a model of format v2 and " (hard/)" for one of models/hard/
std::string Report::model_cell(const std::string& model) const {
  const auto info = models.models.find(model);
  const std::string name =
      info != models.models.end() && info->second.generalized ? model + " (v2)" : model;
  if (models_dir.empty()) return name;
  const std::filesystem::path dir(models_dir);
  return std::filesystem::exists(dir / (model + ".toml")) ||
                 !std::filesystem::exists(dir / "hard" / (model + ".toml"))
             ? name
             : name + " (hard/)";
}

// the sweep statistics of the default routine of the model
const ErrorStats* Report::default_stats(const std::string& model, const std::string& scalar) const {
  if (!models.models.count(model)) return nullptr;
  // the generated_default rows where the sweep wrote them, else the strategy's own rows
  for (const std::string& method : {std::string("generated_default"),
                                    "generated_" + models.models.at(model).default_strategy}) {
    const auto it = stats.find({model, method, scalar});
    if (it != stats.end()) return &it->second;
  }
  return nullptr;
}

const ErrorStats* Report::find_stats(const std::string& model, const std::string& method,
                                     const std::string& scalar) const {
  const auto it = stats.find({model, method, scalar});
  return it == stats.end() ? nullptr : &it->second;
}

// true when the sweep has rows of the model
bool Report::has_hard_cases(const std::string& model) const {
  return default_stats(model, "double") != nullptr;
}

// every strategy in bench_strategies order, then the generic paths and sympy
std::vector<MethodInfo> methods(const Timings& t) {
  std::vector<MethodInfo> list;
  for (const std::string& s : t.strategies) list.push_back({"generated_" + s, "generated, " + s});
  list.insert(list.end(), {{"generic_qr_fixed", "generic QR, fixed sizes"},
                           {"generic_qr_dynamic", "generic QR, dynamic sizes"},
                           {"dense_kkt_lu", "dense KKT, FullPivLU"},
                           {"dense_kkt_partial_lu", "dense KKT, PartialPivLU"},
                           {"sympy", "sympy closed form"}});
  return list;
}

// the table label of a method key
std::string label_of(const Timings& t, const std::string& method) {
  for (const MethodInfo& m : methods(t))
    if (method == m.key) return m.label;
  if (method == "generated_default") return "generated, default";
  return method;
}

// the methods of the sweep: known ones in table order, then the others
std::vector<std::string> sweep_methods(const Report& r) {
  std::vector<std::string> order;
  for (const MethodInfo& m : methods(r.models)) order.push_back(m.key);
  order.insert(order.begin() + static_cast<long>(r.models.strategies.size()), "generated_default");
  std::set<std::string> in_sweep;
  for (const auto& [key, s] : r.stats) in_sweep.insert(std::get<1>(key));
  std::vector<std::string> present;
  for (const std::string& m : order)
    if (in_sweep.count(m)) present.push_back(m);
  for (const std::string& m : in_sweep)
    if (std::find(present.begin(), present.end(), m) == present.end()) present.push_back(m);
  return present;
}

// the models <family>_<NN> grouped by family
std::map<std::string, std::vector<ScalingSize>> scaling_families(const Timings& t) {
  std::map<std::string, std::vector<ScalingSize>> families;
  for (const auto& [model, info] : t.models) {
    const std::size_t underscore = model.rfind('_');
    if (underscore == std::string::npos) continue;
    families[model.substr(0, underscore)].push_back(
        {model, std::stoi(model.substr(underscore + 1))});
  }
  for (auto& [family, sizes] : families)
    std::sort(sizes.begin(), sizes.end(),
              [](const ScalingSize& a, const ScalingSize& b) { return a.size < b.size; });
  return families;
}

// a time with a unit and 3 significant digits
std::string fmt_ns(double ns) {
  if (!std::isfinite(ns)) return "–";
  if (ns < 100) return format("%.1f ns", ns);
  if (ns < 1e5) return format("%.0f ns", ns);
  return format("%.2f ms", ns / 1e6);
}

// a speed-up (12.3x)
std::string fmt_ratio(double r) { return std::isfinite(r) ? format("%.1fx", r) : "–"; }
// a time ratio (0.77)
std::string fmt_time_ratio(double r) { return std::isfinite(r) ? format("%.2f", r) : "–"; }
// an error (1.2e-16)
std::string fmt_err(double e) { return std::isfinite(e) ? format("%.1e", e) : "–"; }
// a count (42)
std::string fmt_count(double c) { return std::isfinite(c) ? format("%.0f", c) : "–"; }

// a Markdown table row
std::string row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out += " " + c + " |";
  return out + "\n";
}

// the head and alignment rows of a Markdown table
std::string table_head(const std::vector<std::string>& cells) {
  std::string out = row(cells) + "|";
  for (std::size_t i = 0; i < cells.size(); ++i) out += i == 0 ? "---|" : "---:|";
  return out + "\n";
}

// worst rel_error / (kappa u) with the not-ok count, or a dash
std::string worst_cell(const ErrorStats* s) {
  if (s == nullptr || s->bound_cases == 0) return "–";
  std::string cell = std::isfinite(s->worst_ratio) ? format("%.2g", s->worst_ratio) : "–";
  if (s->bound_not_ok > 0) cell += format(" (%d not ok)", s->bound_not_ok);
  return cell;
}

}  // namespace impactgen_report
