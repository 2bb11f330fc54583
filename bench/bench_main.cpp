// @file bench_main.cpp: main of impactgen_bench and impactgen_bench_scaling (see
// bench_common.hpp for what is timed): the per-model benchmarks of bench_model_<stem>.cpp, the
// generation timings of every strategy of IMPACTGEN_BENCH_STRATEGIES, and the context the report
// prints (CPU model, compiler, build type, Eigen version, the strategies).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cstdio>
#include <exception>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "impactgen/analysis/front_end.hpp"
#include "impactgen/codegen/header_emitter.hpp"
#include "impactgen/codegen/strategy_choice.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/symbolic/bilateral_projection.hpp"
#include "impactgen/symbolic/symbolic_impact.hpp"

// the registration functions of bench_model_<stem>.cpp
#define IMPACTGEN_BENCH_MODEL(stem, path) \
  void impactgen_bench_register_##stem(const std::string& default_strategy);
#include "bench_models.inc"
#undef IMPACTGEN_BENCH_MODEL

namespace {

// the number in the `// Total ops...: N` comment closest before `signature` in header; -1 if
// there is none
double ops_before(const std::string& header, const std::string& signature) {
  const std::size_t at_signature = header.find(signature);
  if (at_signature == std::string::npos) return -1;
  const std::size_t comment = header.rfind("// Total ops", at_signature);
  if (comment == std::string::npos) return -1;
  const std::size_t colon = header.find(':', comment);
  return std::stod(header.substr(colon + 1, header.find('\n', colon) - colon - 1));
}

// the sum of every `// Total ops` count in header
double total_ops(const std::string& header) {
  double sum = 0;
  for (std::size_t pos = header.find("// Total ops"); pos != std::string::npos;
       pos = header.find("// Total ops", pos + 1)) {
    const std::size_t colon = header.find(':', pos);
    sum += std::stod(header.substr(colon + 1, header.find('\n', colon) - colon - 1));
  }
  return sum;
}

void bench_generate(benchmark::State& st, std::string path, impactgen::StrategyChoice choice,
                    bool is_default) {
  std::string header;
  std::optional<impactgen::Model> model;
  for (auto _ : st) {
    impactgen::Diagnostics diags(path);
    model = impactgen::load_model(path, diags);
    if (!model) {
      st.SkipWithError(diags.to_string().c_str());
      return;
    }
    const impactgen::SymbolicModel symbolic = impactgen::choose_symbolic_model(*model, choice);
    impactgen::EmitOptions options;
    options.strategy_requested = true;  // as `impactgen generate --strategy NAME` writes it
    header = impactgen::emit_header(*model, symbolic, options);
    benchmark::DoNotOptimize(header);
  }
  st.counters["ops_impact"] =
      ops_before(header, "impact_" + model->contacts[0].name + "(const Scalar q[");
  if (!model->impacts.empty()) {
    st.counters["ops_set"] =
        ops_before(header, "impact_" + model->impacts[0].name + "(const Scalar q[");
  }
  st.counters["ops_header"] = total_ops(header);
  st.counters["header_bytes"] = static_cast<double>(header.size());
  const std::size_t rows = model->constraints.size() + model->velocity_constraints.size();
  st.counters["coordinates"] = static_cast<double>(model->coordinates.size());
  st.counters["bilateral_rows"] = static_cast<double>(rows);
  st.counters["generalized"] = model->generalized;  // format v2: M(q) in place of masses
  st.counters["is_default"] = is_default;
}

// the strategy `impactgen generate` picks for the model file: auto decides per model (by the
// estimated cost of the compiled routines), so ask build_symbolic_model
std::string automatic_strategy(const std::string& path) {
  impactgen::Diagnostics diags(path);
  const std::optional<impactgen::Model> model = impactgen::load_model(path, diags);
  if (!model) throw std::runtime_error(diags.to_string());
  return impactgen::to_string(
      impactgen::choose_symbolic_model(*model, impactgen::StrategyChoice::automatic).strategy);
}

// The generator's choice of a strategy name, as `generate --strategy NAME` reads it (an
// explicit one: the benchmarks time each strategy by name).
impactgen::StrategyChoice strategy_choice(const std::string& name) {
  const auto choice = impactgen::parse_strategy_choice(name);
  if (choice && *choice != impactgen::StrategyChoice::automatic) return *choice;
  throw std::runtime_error("no generator strategy named " + name +
                           " (bench_strategies of bench/CMakeLists.txt)");
}

// the strategies of bench_strategies (bench/CMakeLists.txt), in its order
std::vector<std::string> strategies() {
  std::vector<std::string> names;
  std::istringstream in(IMPACTGEN_BENCH_STRATEGIES);
  for (std::string name; in >> name;) names.push_back(name);
  return names;
}

// registers the generation benchmarks of the model file `path`, one per strategy, marking the
// default one (counter is_default)
void register_generation(const std::string& stem, const std::string& path,
                         const std::string& default_strategy) {
  for (const std::string& name : strategies()) {
    benchmark::RegisterBenchmark(("generate/" + stem + "/" + name).c_str(), bench_generate, path,
                                 strategy_choice(name), name == default_strategy)
        ->Unit(benchmark::kMillisecond);
  }
}

// the CPU model named by /proc/cpuinfo
std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("cpu_model", cpu_model());
  benchmark::AddCustomContext("compiler", IMPACTGEN_COMPILER);
  benchmark::AddCustomContext("build_type", IMPACTGEN_BUILD_TYPE);
  benchmark::AddCustomContext("eigen_version", std::to_string(EIGEN_WORLD_VERSION) + "." +
                                                   std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                                   std::to_string(EIGEN_MINOR_VERSION));
  benchmark::AddCustomContext("states_per_benchmark", std::to_string(impactgen_bench::kStates));
  benchmark::AddCustomContext("strategies", IMPACTGEN_BENCH_STRATEGIES);
  // a model without admissible states or with a wrong sympy peer stops the run: say which
  try {
#define IMPACTGEN_BENCH_MODEL(stem, path)                          \
  {                                                                \
    const std::string default_strategy = automatic_strategy(path); \
    impactgen_bench_register_##stem(default_strategy);             \
    register_generation(#stem, path, default_strategy);            \
  }
#include "bench_models.inc"
#undef IMPACTGEN_BENCH_MODEL
  } catch (const std::exception& e) {
    std::fprintf(stderr, "impactgen_bench: %s\n", e.what());
    return 1;
  }
  std::string open, unavailable;
  for (const std::string& model : impactgen_bench::open_contact_models())
    open += (open.empty() ? "" : " ") + model;
  for (const std::string& model : impactgen_bench::sympy_unavailable_models())
    unavailable += (unavailable.empty() ? "" : "; ") + model;
  benchmark::AddCustomContext("open_contact_models", open);
  benchmark::AddCustomContext("sympy_unavailable_models", unavailable);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
