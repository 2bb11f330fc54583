// @file error_sweep.cpp: impactgen_error_sweep, the error sweep over the hard-case families
// (tests/support/hard_cases.hpp). Every case of every family, in double and in float, is run
// through each method and measured against the CLN reference (50 digits, fed with the exact
// value of each input actually used: the float-rounded ones for float).
//
//   impactgen_error_sweep --out FILE.json [--family NAME]... [--quiet]
//
// writes JSON, {"rows": [...]} with one object per case, method and scalar:
//   {"model", "family", "parameter", "method", "scalar", "cond_j", "cond_a", "normal_ratio",
//    "det_ratio", "cond_h", "mass_det_ratio", "rel_error", "status"}
// (a number that is not finite is the string "nan", "inf" or "-inf": JSON has no literal for
// it) with cond_j = cond2(C M^-1/2), cond_a = cond2(C M^-1 C^T), normal_ratio = |P b|_M^2 /
// (b^T M^-1 b) and det_ratio = det(a) / prod a_aa from the reference's exact data, cond_h =
// cond2(H) and mass_det_ratio = det(H) of H = D^-1/2 M D^-1/2, D = diag(M) (1 for format v1,
// M(q) from the reference for v2), rel_error = |v - v_ref|_M / |v0|_M (v = v0 for a
// not_approaching result; nan when the method or the reference returned degenerate) and status
// the method's ImpactStatus. The methods are generated_cofactor,
// generated_qr, generic_qr_dynamic, generic_qr_fixed and dense_kkt_lu (the default generated
// routine is one of the first two: cofactor for at most one bilateral row, else qr; its rows are
// written as generated_default only when its strategy has no method of its own), and sympy, the
// sympy peer (bench/sympy_closed_form.py) where the family's model has one for the family's
// contact: it has no status, so its status is ok when its velocities are finite and non_finite
// otherwise, measured against the same reference (recomputed here: the evaluation of hard_cases.hpp
// does not return it). A summary, max rel_error / (kappa u) per family, method and scalar over the
// ok results with kappa <= 1e6, goes to stdout, where kappa = cond_h cond_j / sqrt(normal_ratio) is
// the amplification of the generated routines' documented error bound (the relative error of v is
// about n conditioning eps; cond_h, the conditioning of M's factorization, is 1 for format v1).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "hard_cases.hpp"
#include "impactgen/analysis/front_end.hpp"
#include "impactgen/model/diagnostics.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/reference/reference_impact.hpp"
#include "impactgen/reference/state_file.hpp"
#include "sympy_runner.hpp"

// the peers of every model (sympy_runner_<stem>.cpp)
#define IMPACTGEN_SYMPY_RUNNER(stem) impactgen_bench::SympyRunner impactgen_sympy_runner_##stem();
#include "sympy_runners.inc"
#undef IMPACTGEN_SYMPY_RUNNER

namespace {

using GiNaC::numeric;
using impactgen_hard::Method;

// the peers by model stem
const std::map<std::string, impactgen_bench::SympyRunner>& sympy_runners() {
  static const std::map<std::string, impactgen_bench::SympyRunner> runners = [] {
    std::map<std::string, impactgen_bench::SympyRunner> map;
#define IMPACTGEN_SYMPY_RUNNER(stem) map.emplace(#stem, impactgen_sympy_runner_##stem());
#include "sympy_runners.inc"
#undef IMPACTGEN_SYMPY_RUNNER
    return map;
  }();
  return runners;
}

// the model IR of a stem, loaded once (for the reference)
const impactgen::Model& model_ir(const std::string& stem) {
  static std::map<std::string, std::unique_ptr<impactgen::Model>> cache;
  auto it = cache.find(stem);
  if (it == cache.end()) {
    impactgen::Diagnostics diags;
    auto model = impactgen::load_model(impactgen_hard::model_path(stem), diags);
    if (!model) throw std::runtime_error("error sweep: cannot load model " + stem);
    it = cache.emplace(stem, std::make_unique<impactgen::Model>(std::move(*model))).first;
  }
  return *it->second;
}

// The peer on one evaluated case: status "ok" (finite velocities) or "non_finite", and
// rel_error = |v - v_ref|_M / |v0|_M as evaluate() measures it (NaN when not comparable).
struct PeerRun {
  std::string status;
  double rel_error;
};

// runs the peer on the case's inputs as evaluate() used them (q, v0 and every parameter rounded
// to the case's precision) and measures it against the exact reference
PeerRun run_peer(const impactgen_bench::SympyRunner& peer,
                 const impactgen_hard::CaseEvaluation& e) {
  const std::size_t n = peer.n;
  const bool single = e.input.precision == impactgen_hard::Precision::float_;
  // a value as the case used it: rounded to float in the float cases
  auto used = [&](double x) { return single ? static_cast<double>(static_cast<float>(x)) : x; };
  std::vector<double> values = peer.defaults;
  for (const auto& [name, value] : e.input.parameters) {
    const auto at = std::find(peer.parameter_names.begin(), peer.parameter_names.end(), name);
    if (at == peer.parameter_names.end())
      throw std::runtime_error("error sweep: the sympy peer of " + peer.model +
                               " has no parameter " + name);
    values[static_cast<std::size_t>(at - peer.parameter_names.begin())] = value;
  }
  for (double& x : values) x = used(x);
  values.push_back(0);  // never a zero-size array
  std::vector<double> v(n);
  if (single) {
    std::vector<float> q(n), v0(n), p(values.size()), out(n);
    for (std::size_t i = 0; i < n; ++i) {
      q[i] = static_cast<float>(e.input.q[i]);
      v0[i] = static_cast<float>(e.input.v0[i]);
    }
    for (std::size_t j = 0; j < values.size(); ++j) p[j] = static_cast<float>(values[j]);
    peer.run_float(q.data(), 0.0f, v0.data(), p.data(), out.data());  // no family moves
    for (std::size_t i = 0; i < n; ++i) v[i] = out[i];
  } else {
    peer.run_double(e.input.q.data(), 0.0, e.input.v0.data(), values.data(), v.data());
  }
  values.pop_back();
  PeerRun run{"ok", std::nan("")};
  for (double x : v)
    if (!std::isfinite(x)) run.status = "non_finite";
  const impactgen::Model& ir = model_ir(peer.model);
  std::size_t contact = 0;
  while (contact < ir.contacts.size() && ir.contacts[contact].name != e.input.contact) ++contact;
  impactgen::ExactState exact;
  for (std::size_t i = 0; i < n; ++i) {
    exact.positions.push_back(impactgen::exact_value_of(e.input.q[i]));
    exact.velocities.push_back(impactgen::exact_value_of(e.input.v0[i]));
  }
  for (double x : values) exact.parameters.push_back(impactgen::exact_value_of(x));
  const impactgen::ReferenceImpact ref = impactgen::reference_impact(ir, contact, exact, 50);
  if (run.status != "ok" || (ref.status != impactgen::ImpactStatus::ok &&
                             ref.status != impactgen::ImpactStatus::not_approaching))
    return run;
  // the M-norms |v - v_ref|_M^2 and |v0|_M^2 (exact zeros of M skipped: v1's diagonal M gives
  // the per-coordinate sums m_i d_i^2)
  const std::vector<std::vector<numeric>>& M = ref.mass_matrix;
  std::vector<numeric> d;
  for (std::size_t i = 0; i < n; ++i)
    d.push_back(impactgen::exact_value_of(v[i]) - ref.velocities_after[i]);
  numeric diff2 = 0, v0_2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (M[i][j].is_zero()) continue;
      diff2 += M[i][j] * d[i] * d[j];
      v0_2 += M[i][j] * exact.velocities[i] * exact.velocities[j];
    }
  }
  run.rel_error = diff2.is_zero() ? 0.0 : std::sqrt((diff2 / v0_2).to_double());
  return run;
}

// a number for the JSON output: itself, or "nan", "inf", "-inf" (JSON has no literal for them)
nlohmann::json number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

// true when the case's default strategy has a method of its own among the runs (then the
// generated_default rows repeat that method's and are not written)
bool default_has_own_method(const impactgen_hard::CaseEvaluation& e) {
  const std::string own = "generated_" + e.default_strategy;
  for (const impactgen_hard::MethodRun& run : e.runs)
    if (run.method != Method::generated_default && own == impactgen_hard::to_string(run.method))
      return true;
  return false;
}

int usage(const char* program) {
  std::fprintf(stderr, "usage: %s --out FILE.json [--family NAME]... [--quiet]\n", program);
  return 2;
}

// What the sweep has found so far: the rows of the output and the summary.
struct Sweep {
  nlohmann::json rows = nlohmann::json::array();
  // (model/family, method, scalar) -> max rel_error / (kappa u) over ok results, kappa <= 1e6
  std::map<std::tuple<std::string, std::string, std::string>, double> worst;
  std::set<std::string> no_peer;  // "model/family: why" for the families without a sympy row

  // one row (and the summary) for one method run on case e
  void record(const impactgen_hard::HardFamily& family, double parameter,
              const impactgen_hard::CaseEvaluation& e, const char* method,
              const std::string& status, double rel_error) {
    const impactgen_hard::Precision precision = e.input.precision;
    rows.push_back({{"model", family.model},
                    {"family", family.family},
                    {"parameter", number(parameter)},
                    {"method", method},
                    {"scalar", impactgen_hard::to_string(precision)},
                    {"cond_j", number(e.cond_j)},
                    {"cond_a", number(e.cond_a)},
                    {"normal_ratio", number(e.normal_ratio)},
                    {"det_ratio", number(e.det_ratio)},
                    {"cond_h", number(e.cond_h)},
                    {"mass_det_ratio", number(e.mass_det_ratio)},
                    {"rel_error", number(rel_error)},
                    {"status", status}});
    const double kappa = e.cond_h * e.cond_j / std::sqrt(e.normal_ratio);
    if (status == "ok" && kappa <= 1e6) {
      double& w =
          worst[{family.model + "/" + family.family, method, impactgen_hard::to_string(precision)}];
      w = std::max(w, rel_error / (kappa * impactgen_hard::unit_roundoff(precision)));
    }
  }

  // every method and the sympy peer on one case of the family
  void run_case(const impactgen_hard::HardFamily& family, double parameter,
                impactgen_hard::Precision precision) {
    const impactgen_hard::CaseEvaluation e =
        impactgen_hard::evaluate(family.make(parameter, precision));
    const bool skip_default = default_has_own_method(e);
    for (const impactgen_hard::MethodRun& run : e.runs) {
      if (run.method == Method::generated_default && skip_default) continue;
      record(family, parameter, e, impactgen_hard::to_string(run.method),
             impactgen::to_string(run.status), run.rel_error);
    }
    const auto peer = sympy_runners().find(family.model);
    const std::string where = family.model + "/" + family.family + ": ";
    if (peer == sympy_runners().end()) {
      no_peer.insert(where + "no sympy header");
    } else if (!peer->second.unavailable.empty()) {
      no_peer.insert(where + peer->second.unavailable);
    } else if (peer->second.contact != e.input.contact) {
      no_peer.insert(where + "the sympy header is for contact " + peer->second.contact);
    } else {
      const PeerRun run = run_peer(peer->second, e);
      record(family, parameter, e, "sympy", run.status, run.rel_error);
    }
  }

  // the summary on stdout (without the table when quiet)
  void print_summary(bool quiet) const {
    if (!quiet) {
      std::printf(
          "%-44s %-20s %-7s %s\n", "model/family", "method", "scalar",
          "max rel_error/(kappa u), ok and kappa = cond_h cond_j/sqrt(normal_ratio) <= 1e6");
      for (const auto& [key, value] : worst)
        std::printf("%-44s %-20s %-7s %.3g\n", std::get<0>(key).c_str(), std::get<1>(key).c_str(),
                    std::get<2>(key).c_str(), value);
    }
    for (const std::string& line : no_peer) std::printf("no sympy rows for %s\n", line.c_str());
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string out_path;
  std::set<std::string> only;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
      out_path = argv[++i];
    } else if (std::strcmp(argv[i], "--family") == 0 && i + 1 < argc) {
      only.insert(argv[++i]);
    } else if (std::strcmp(argv[i], "--quiet") == 0) {
      quiet = true;
    } else {
      return usage(argv[0]);
    }
  }
  if (out_path.empty()) return usage(argv[0]);
  std::ofstream out(out_path, std::ios::binary);
  if (!out) {
    std::perror(out_path.c_str());
    return 1;
  }
  const auto started = std::chrono::steady_clock::now();
  Sweep sweep;
  for (const impactgen_hard::HardFamily& family : impactgen_hard::hard_families()) {
    if (!only.empty() && only.count(family.family) == 0 &&
        only.count(family.model + "/" + family.family) == 0)
      continue;
    for (const impactgen_hard::Precision precision :
         {impactgen_hard::Precision::double_, impactgen_hard::Precision::float_})
      for (const double parameter : family.sweep) sweep.run_case(family, parameter, precision);
  }
  out << nlohmann::json{{"rows", sweep.rows}}.dump(1) << "\n";
  if (!out) {
    std::perror(out_path.c_str());
    return 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  sweep.print_summary(quiet);
  std::printf("%zu rows written to %s in %.1f s\n", sweep.rows.size(), out_path.c_str(), seconds);
  return 0;
}
