// @file targets.cpp: the Targets section of the report: the speed target of the generic path,
// the accuracy target against the documented bound, and the issue-9 targets against the peers
// (sympy, Eigen with dynamic sizes, the cofactor strategy) over the models and the scaling
// families, each with the cases that miss it and why.
#include <set>

#include "report.hpp"

namespace impactgen_report {

namespace {

// One target over a set of cases: how many meet it, and a line per case that misses it.
struct Verdict {
  int cases = 0, met = 0;
  std::vector<std::string> misses;  // "case: ratio; why"

  void add(bool ok, const std::string& miss) {
    ++cases;
    if (ok)
      ++met;
    else
      misses.push_back(miss);
  }
  std::string word() const {
    return cases == 0 ? "not measured" : (met == cases ? "met" : "not met");
  }
  // the bullet of the target, then one sub-bullet per miss
  std::string bullet(const std::string& text) const {
    std::string out =
        format("- %s: **%s** (%d of %d).\n", text.c_str(), word().c_str(), met, cases);
    for (const std::string& m : misses) out += "  - " + m + "\n";
    return out;
  }
};

// why a routine is slower than another: the time ratio as the op-count ratio times the ratio of
// the times per op
std::string op_why(const std::string& a, double a_ns, double a_ops, const std::string& b,
                   double b_ns, double b_ops) {
  std::string out =
      format("%s takes %s for %s ops, %s %s for %s ops", a.c_str(), fmt_ns(a_ns).c_str(),
             fmt_count(a_ops).c_str(), b.c_str(), fmt_ns(b_ns).c_str(), fmt_count(b_ops).c_str());
  if (!(a_ops > 0 && b_ops > 0)) return out;
  const double op_ratio = a_ops / b_ops, time_ratio = a_ns / b_ns;
  return out + format(": time ratio %.2f = ops ratio %.2f x time-per-op ratio %.2f", time_ratio,
                      op_ratio, time_ratio / op_ratio);
}

// the model's default routine against the sympy closed form, one verdict line per model
Verdict sympy_verdict(const Report& r) {
  Verdict v;
  const Timings& t = r.models;
  for (const auto& [model, info] : t.models) {
    const double def = t.impact_ns(model, "generated_default", "double");
    const double sympy = t.impact_ns(model, "sympy", "double");
    if (!std::isfinite(def / sympy)) continue;
    const double sympy_ops = t.bench.counter(t.impact_name(model, "sympy", "double"), "ops");
    v.add(def <= sympy,
          format("%s: default / sympy %.2f; ", r.model_cell(model).c_str(), def / sympy) +
              op_why(info.default_strategy, def,
                     t.generation(model, info.default_strategy, "ops_impact"), "sympy", sympy,
                     sympy_ops));
  }
  return v;
}

// one case of the Eigen target: the default at least kEigenTarget times faster
void eigen_case(Verdict& v, const Timings& t, const std::string& model, const std::string& name) {
  const ModelInfo& info = t.models.at(model);
  const double def = t.impact_ns(model, "generated_default", "double");
  const double eigen = t.impact_ns(model, "generic_qr_dynamic", "double");
  if (!std::isfinite(eigen / def)) return;
  const double data = t.impact_ns(model, "model_data", "double");
  const double ops = t.generation(model, info.default_strategy, "ops_impact");
  v.add(eigen / def >= kEigenTarget,
        format("%s: Eigen / default %.1fx; Eigen takes %s, of which %s evaluate C, b and the "
               "masses (or M(q)); the default (%s, %s ops) takes %s where %.0fx asks for %s (%.0f "
               "ps per op)",
               name.c_str(), eigen / def, fmt_ns(eigen).c_str(), fmt_ns(data).c_str(),
               info.default_strategy.c_str(), fmt_count(ops).c_str(), fmt_ns(def).c_str(),
               kEigenTarget, fmt_ns(eigen / kEigenTarget).c_str(),
               1000 * eigen / kEigenTarget / ops));
}

// the Eigen target over the models and the chains up to kEigenTargetMaxSize
Verdict eigen_verdict(const Report& r) {
  Verdict v;
  for (const auto& [model, info] : r.models.models)
    eigen_case(v, r.models, model, r.model_cell(model));
  const auto families = scaling_families(r.scaling);
  const auto chains = families.find(kChainFamily);
  if (chains != families.end())
    for (const ScalingSize& s : chains->second)
      if (s.size <= kEigenTargetMaxSize) eigen_case(v, r.scaling, s.model, s.model);
  return v;
}

// the exponent p of ops ~ N^p over a family (least squares in log-log), NaN with < 2 sizes
double growth_exponent(const Timings& t, const std::vector<ScalingSize>& sizes,
                       const std::string& strategy) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const ScalingSize& s : sizes) {
    const double ops = t.generation(s.model, strategy, "ops_impact");
    if (!(ops > 0)) continue;
    const double x = std::log(s.size), y = std::log(ops);
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return n < 2 ? kNaN : (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// the default against cofactor at every size of every scaling family (one-contact routines and
// the cradles' set routines)
Verdict cofactor_verdict(const Report& r) {
  Verdict v;
  const Timings& t = r.scaling;
  for (const auto& [family, sizes] : scaling_families(t))
    for (const ScalingSize& s : sizes) {
      const std::string strategy = t.models.at(s.model).default_strategy;
      const double def = t.impact_ns(s.model, "generated_default", "double");
      const double cof = t.impact_ns(s.model, "generated_cofactor", "double");
      if (!std::isfinite(def / cof)) continue;
      std::string why = op_why(strategy, def, t.generation(s.model, strategy, "ops_impact"),
                               "cofactor", cof, t.generation(s.model, "cofactor", "ops_impact"));
      why += format("; over the %s family the ops grow like N^%.1f (%s) and N^%.1f (cofactor)",
                    family.c_str(), growth_exponent(t, sizes, strategy), strategy.c_str(),
                    growth_exponent(t, sizes, "cofactor"));
      v.add(def <= kCofactorTarget * cof,
            format("%s: default / cofactor %.2f; ", s.model.c_str(), def / cof) + why);
      for (const std::string& set : t.models.at(s.model).sets) {
        const std::string p = "set/" + s.model + "/" + set + "/generated_";
        const double set_def = t.bench.ns(p + strategy + "/double");
        const double set_cof = t.bench.ns(p + "cofactor/double");
        if (std::isfinite(set_def / set_cof))
          v.add(set_def <= kCofactorTarget * set_cof,
                format("%s / %s (impact set): default / cofactor %.2f (%s against %s)",
                       s.model.c_str(), set.c_str(), set_def / set_cof, fmt_ns(set_def).c_str(),
                       fmt_ns(set_cof).c_str()));
      }
    }
  return v;
}

// the speed target of the generic path on kSpeedModel, with every strategy's speed-up
std::string speed_bullet(const Report& r) {
  const Timings& t = r.models;
  const double speed = t.speedup(kSpeedModel, "generated_default", "double");
  std::string out = format(
      "- **Speed**: the default generated routine of %s is %s faster than the dynamic-size "
      "generic path (target %.0fx): **%s**.\n",
      kSpeedModel, fmt_ratio(speed).c_str(), kSpeedTarget,
      std::isfinite(speed) ? (speed >= kSpeedTarget ? "met" : "not met") : "not measured");
  if (!t.models.count(kSpeedModel)) return out;
  for (const std::string& strategy : t.strategies) {
    const std::string method = "generated_" + strategy;
    out += format("  - generated %s: %s (%s per impact)\n", strategy.c_str(),
                  fmt_ratio(t.speedup(kSpeedModel, method, "double")).c_str(),
                  fmt_ns(t.impact_ns(kSpeedModel, method, "double")).c_str());
  }
  return out;
}

// the accuracy target: the default routine within kErrorTarget kappa u on every hard case
std::string accuracy_bullet(const Report& r) {
  Verdict v;
  for (const auto& [model, info] : r.models.models) {
    const ErrorStats* s = r.default_stats(model, "double");
    if (s == nullptr || s->bound_cases == 0) continue;
    v.add(s->target_met(),
          format("%s (%s): %d of %d cases with kappa <= %s exceed %.0f kappa u (worst %.3g kappa "
                 "u), %d not ok",
                 model.c_str(), info.default_strategy.c_str(), s->bound_violations, s->bound_cases,
                 kBoundLimitText, kErrorTarget, s->worst_ratio, s->bound_not_ok));
  }
  return v.bullet(
      format("**Accuracy**: the default generated routine (double) is within %.0f "
             "kappa u of the reference, kappa = %s, on every hard case with kappa <= "
             "%s, by model",
             kErrorTarget, kKappa, kBoundLimitText));
}

// the per-family accuracy table: the default routine and the generic QR path
std::string family_table(const Report& r) {
  std::string out = table_head({"model / family", "default", "cases", "default: not ok",
                                "default: worst / (kappa u)", "generic QR: not ok",
                                "generic QR: worst / (kappa u)", "target"});
  std::set<std::string> families;
  for (const auto& [key, s] : r.family_stats) families.insert(std::get<0>(key));
  auto ratio = [](const ErrorStats* s) {
    return s == nullptr || !std::isfinite(s->worst_ratio) ? std::string("–")
                                                          : format("%.3g", s->worst_ratio);
  };
  for (const std::string& family : families) {
    const std::string model = family.substr(0, family.find(" / "));
    if (!r.models.models.count(model)) continue;
    const std::string strategy = r.models.models.at(model).default_strategy;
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

}  // namespace

// every target, met or not, with the cases that miss it and why
std::string targets_section(const Report& r) {
  std::string out = "## Targets\n\n";
  out += speed_bullet(r);
  out += accuracy_bullet(r);
  out += "\nThe targets of issue 9, measured side by side in one run (double):\n\n";
  out += sympy_verdict(r).bullet(
      "**Peers, sympy**: the default routine is no slower than the sympy closed form on every "
      "model of models/ and models/hard/, while it also checks its inputs and returns a status, "
      "its conditioning, the multipliers, mu and the normal velocities (the peer returns the "
      "velocities only)");
  out += eigen_verdict(r).bullet(
      format("**Peers, Eigen**: the default routine is at least %.0fx faster than Eigen with "
             "dynamic sizes (`generic_impact` on `Eigen::MatrixX`) on every model and on every "
             "chain up to N = %d",
             kEigenTarget, kEigenTargetMaxSize));
  out += cofactor_verdict(r).bullet(
      format("**Strategies**: the default routine is within %.1fx of `cofactor` at every size of "
             "the scaling families (one-contact routines; impact sets of the cradles)",
             kCofactorTarget));
  out += format(
      "\nBy family (double): the default generated routine and, for comparison, the dynamic-size "
      "generic QR path (backward stable), over the cases with kappa = %s <= %s, where nr = sum m "
      "R^2 / (b^T M^-1 b) is sin^2 of the angle between the contact normal and the span of the "
      "constraint normals (metric M^-1): the relative error the generated routines document is "
      "about n conditioning eps, conditioning = 1 / (d sqrt(nr)) (cofactor) or 1 / sqrt(d nr) "
      "(qr), d the Hadamard ratio of the Gram matrix, times kappa_M = |H|_F tr(H^-1) >= cond(H) "
      "for a dense M (docs/theory.md).\n\n",
      kKappa, kBoundLimitText);
  return out + family_table(r);
}

}  // namespace impactgen_report
