// @file main.cpp: impactgen_report's command line: reads the inputs (load.cpp), writes
// docs/benchmarks.md (markdown.cpp, scaling.cpp), the SVG plots (svg.cpp) and the README's
// headline table between its markers. scripts/report.sh runs the whole chain.
//
//   impactgen_report --bench BENCH.json --sweep SWEEP.json --markdown docs/benchmarks.md
//                    --svg-dir docs/benchmarks [--readme README.md] [--command "..."]
//                    [--revision REV] [--models-dir models] [--sympy-dir DIR]
//                    [--scaling SCALING.json] [--scaling-sympy-dir DIR]
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "report.hpp"

namespace {

using namespace impactgen_report;

constexpr const char* kBeginMarker = "<!-- benchmarks:headline:begin -->";
constexpr const char* kEndMarker = "<!-- benchmarks:headline:end -->";

// writes text to path, or throws
void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

// replaces the README's text between the headline markers by table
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

// writes one SVG and returns the Markdown image of it (relative to the document)
std::string write_plot(const std::filesystem::path& svg_dir, const std::filesystem::path& md_path,
                       const std::string& file, const std::string& title, const std::string& svg) {
  const std::filesystem::path path = svg_dir / file;
  write_file(path, svg);
  const std::filesystem::path base = md_path.parent_path().empty() ? "." : md_path.parent_path();
  return "![" + title + "](" + std::filesystem::relative(path, base).generic_string() + ")\n\n";
}

// the whole report from the arguments
void run(std::map<std::string, std::string>& args) {
  Report r;
  r.models = collect_timings(read_bench(args["--bench"]));
  if (args.count("--scaling")) r.scaling = collect_timings(read_bench(args["--scaling"]));
  r.sweep = read_sweep(args["--sweep"]);
  r.stats = error_stats(r.sweep, false);
  r.family_stats = error_stats(r.sweep, true);
  r.command = args["--command"];
  r.revision = args["--revision"];
  r.models_dir = args["--models-dir"];
  if (args.count("--sympy-dir")) r.sympy = read_sympy_records(args["--sympy-dir"]);
  if (args.count("--scaling-sympy-dir"))
    r.scaling_sympy = read_sympy_records(args["--scaling-sympy-dir"]);

  const std::filesystem::path md_path(args["--markdown"]);
  const std::filesystem::path svg_dir(args["--svg-dir"]);
  std::filesystem::create_directories(svg_dir);
  std::string plots;
  for (const auto& [model, info] : r.models.models) {
    const std::string svg = svg_model_plot(r, model);
    if (!svg.empty())
      plots += "### " + model + "\n\n" +
               write_plot(svg_dir, md_path, model + ".svg",
                          model + ": time per impact against error", svg);
  }
  std::string scaling_plots;
  for (const NamedSvg& plot : svg_scaling_plots(r))
    if (!plot.svg.empty())
      scaling_plots += write_plot(svg_dir, md_path, plot.file, plot.title, plot.svg);
  write_file(md_path, markdown_document(r, plots, scaling_plots));
  if (args.count("--readme")) update_readme(args["--readme"], headline_table(r));
}

}  // namespace

// parses --key value pairs and runs the report
int main(int argc, char** argv) {
  std::map<std::string, std::string> args;
  for (int i = 1; i + 1 < argc; i += 2) args[argv[i]] = argv[i + 1];
  if (argc % 2 == 0 || !args.count("--bench") || !args.count("--sweep") ||
      !args.count("--markdown") || !args.count("--svg-dir")) {
    std::cerr << "usage: impactgen_report --bench BENCH.json --sweep SWEEP.json --markdown "
                 "OUT.md --svg-dir DIR [--readme README.md] [--command TEXT] [--revision REV] "
                 "[--models-dir DIR] [--sympy-dir DIR] [--scaling SCALING.json] "
                 "[--scaling-sympy-dir DIR]\n";
    return 2;
  }
  try {
    run(args);
  } catch (const std::exception& e) {
    std::cerr << "impactgen_report: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
