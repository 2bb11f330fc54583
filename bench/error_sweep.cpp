// @file error_sweep.cpp: impactgen_error_sweep, the error sweep over the hard-case families
// (tests/support/hard_cases.hpp). Every case of every family, in double and in float, is run
// through each method and measured against the CLN reference (50 digits, fed with the exact
// value of each input actually used: the float-rounded ones for float).
//
//   impactgen_error_sweep --out FILE.csv [--family NAME]... [--quiet]
//
// writes one CSV row per case, method and scalar:
//   model,family,parameter,method,scalar,cond_j,cond_a,rel_error,status
// with cond_j = cond2(C M^-1/2) and cond_a = cond2(C M^-1 C^T) from the reference's exact data,
// rel_error = |v - v_ref|_M / |v0|_M (v = v0 for a not_approaching result; nan when the method
// or the reference returned degenerate) and status the method's ImpactStatus. The methods are
// generated_cofactor, generated_qr, generic_qr_dynamic, generic_qr_fixed and dense_kkt_lu (the
// default generated routine is one of the first two: cofactor for at most one bilateral row,
// else qr). A summary, max rel_error / (cond_j u) per family, method and scalar over the ok
// results with cond_j <= 1e6, goes to stdout.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "hard_cases.hpp"

namespace {

using impactgen_hard::Method;

// %.6e, or inf / nan
std::string number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.6e", x);
  return text;
}

int usage(const char* program) {
  std::fprintf(stderr, "usage: %s --out FILE.csv [--family NAME]... [--quiet]\n", program);
  return 2;
}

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
  std::FILE* out = std::fopen(out_path.c_str(), "w");
  if (out == nullptr) {
    std::perror(out_path.c_str());
    return 1;
  }
  std::fprintf(out, "model,family,parameter,method,scalar,cond_j,cond_a,rel_error,status\n");
  const auto started = std::chrono::steady_clock::now();
  // (model/family, method, scalar) -> max rel_error / (cond_j u) over ok results, cond_j <= 1e6
  std::map<std::tuple<std::string, std::string, std::string>, double> worst;
  std::size_t rows = 0;
  for (const impactgen_hard::HardFamily& family : impactgen_hard::hard_families()) {
    if (!only.empty() && only.count(family.family) == 0 &&
        only.count(family.model + "/" + family.family) == 0)
      continue;
    for (const impactgen_hard::Precision precision :
         {impactgen_hard::Precision::double_, impactgen_hard::Precision::float_}) {
      const double u = impactgen_hard::unit_roundoff(precision);
      for (const double parameter : family.sweep) {
        const impactgen_hard::CaseEvaluation e =
            impactgen_hard::evaluate(family.make(parameter, precision));
        for (const impactgen_hard::MethodRun& run : e.runs) {
          if (run.method == Method::generated_default) continue;  // = cofactor or qr
          std::fprintf(out, "%s,%s,%s,%s,%s,%s,%s,%s,%s\n", family.model.c_str(),
                       family.family.c_str(), number(parameter).c_str(),
                       impactgen_hard::to_string(run.method), impactgen_hard::to_string(precision),
                       number(e.cond_j).c_str(), number(e.cond_a).c_str(),
                       number(run.rel_error).c_str(), impactgen::to_string(run.status));
          ++rows;
          if (run.status == impactgen::ImpactStatus::ok && e.cond_j <= 1e6) {
            double& w =
                worst[{family.model + "/" + family.family, impactgen_hard::to_string(run.method),
                       impactgen_hard::to_string(precision)}];
            w = std::max(w, run.rel_error / (e.cond_j * u));
          }
        }
      }
    }
  }
  std::fclose(out);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (!quiet) {
    std::printf("%-44s %-20s %-7s %s\n", "model/family", "method", "scalar",
                "max rel_error/(cond_j u), ok and cond_j <= 1e6");
    for (const auto& [key, value] : worst)
      std::printf("%-44s %-20s %-7s %.3g\n", std::get<0>(key).c_str(), std::get<1>(key).c_str(),
                  std::get<2>(key).c_str(), value);
  }
  std::printf("%zu rows written to %s in %.1f s\n", rows, out_path.c_str(), seconds);
  return 0;
}
