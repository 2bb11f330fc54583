#!/usr/bin/env bash
# Regenerates docs/benchmarks.md, docs/benchmarks/<model>.svg and the README's headline table in
# one go: a Release build with the benchmarks (which generates the sympy peer of every model,
# bench/sympy_closed_form.py), the Google Benchmark run (median of repetitions), the error sweep
# over the hard cases, and the report program that reads them and the peer's generation times.
# Environment: IMPACTGEN_BENCH_BUILD_DIR (default build-bench), IMPACTGEN_JOBS (default 2),
# IMPACTGEN_BENCH_REPETITIONS (default 5), IMPACTGEN_PYTHON (default /usr/bin/python3, the
# interpreter of Debian's python3-sympy, when it exists; else CMake's find_package(Python3)).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${IMPACTGEN_BENCH_BUILD_DIR:-"$root/build-bench"}
jobs=${IMPACTGEN_JOBS:-2}
repetitions=${IMPACTGEN_BENCH_REPETITIONS:-5}
"$root/scripts/install_dependencies.sh" --benchmarks
python=${IMPACTGEN_PYTHON:-/usr/bin/python3}
python_flag=()
[ -x "$python" ] && python_flag=(-DPython3_EXECUTABLE="$python")
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DIMPACTGEN_BUILD_BENCHMARKS=ON \
  "${python_flag[@]}"
cmake --build "$build" -j"$jobs" --target impactgen_bench impactgen_error_sweep impactgen_report

out="$build/bench/report"
mkdir -p "$out"
echo "== benchmark ($repetitions repetitions)"
"$build/bench/impactgen_bench" --benchmark_repetitions="$repetitions" \
  --benchmark_min_time=0.05 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/benchmarks.json" --benchmark_out_format=json
echo "== error sweep"
"$build/bench/impactgen_error_sweep" --out "$out/error_sweep.csv"
echo "== sympy generation times (one model at a time, on the machine the benchmarks left idle)"
# The build generated the peer's headers already, but in parallel with compiling: time them
# again one by one, and check that the script wrote the same bytes (it is deterministic).
python_used=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt")
mkdir -p "$out/sympy"
for model in "$root"/models/*.toml "$root"/models/hard/*.toml; do
  stem=$(basename "$model" .toml)
  "$python_used" "$root/bench/sympy_closed_form.py" "$model" -o "$out/sympy/${stem}_sympy.hpp" \
    --json "$out/sympy/${stem}_sympy.json" --time-limit 60
  cmp -s "$out/sympy/${stem}_sympy.hpp" "$build/bench/sympy/${stem}_sympy.hpp" ||
    echo "warning: $stem: the sympy header differs from the build's (a time limit reached?)" >&2
done
echo "== report"
revision=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
if [ -n "$(git -C "$root" status --porcelain --untracked-files=no -- generator runtime bench \
           models cmake CMakeLists.txt 2>/dev/null)" ]; then
  revision="$revision with uncommitted changes"
fi
"$build/bench/impactgen_report" --bench "$out/benchmarks.json" --sweep "$out/error_sweep.csv" \
  --markdown "$root/docs/benchmarks.md" --svg-dir "$root/docs/benchmarks" \
  --readme "$root/README.md" --command "scripts/report.sh" --revision "$revision" \
  --models-dir "$root/models" --sympy-dir "$out/sympy"
echo "wrote docs/benchmarks.md, docs/benchmarks/*.svg and the README's headline table"
