#!/usr/bin/env bash
# Regenerates docs/benchmarks.md, docs/benchmarks/*.svg and the README's headline table in one
# go: a Release build with the benchmarks (which generates the sympy peer of every model,
# bench/sympy_closed_form.py, and writes the scaling families, bench/scaling_models.py), the
# Google Benchmark runs (median of repetitions) of the models and of the scaling families, the
# error sweep over the hard cases, and the report program that reads them and the peer's
# generation times. Each step prints how long it took.
# Environment: IMPACTGEN_BENCH_BUILD_DIR (default build-bench), IMPACTGEN_JOBS (default 2),
# IMPACTGEN_BENCH_REPETITIONS (default 5), IMPACTGEN_SCALING_REPETITIONS (default 3: the scaling
# run has more benchmarks and reads trends), IMPACTGEN_PYTHON (default /usr/bin/python3, the
# interpreter of Debian's python3-sympy, when it exists; else CMake's find_package(Python3)).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${IMPACTGEN_BENCH_BUILD_DIR:-"$root/build-bench"}
jobs=${IMPACTGEN_JOBS:-2}
repetitions=${IMPACTGEN_BENCH_REPETITIONS:-5}
scaling_repetitions=${IMPACTGEN_SCALING_REPETITIONS:-3}
step_started=$SECONDS
# ends a step: prints its time
step_done() {
  echo "   ($1: $((SECONDS - step_started)) s)"
  step_started=$SECONDS
}
"$root/scripts/install_dependencies.sh" --benchmarks
python=${IMPACTGEN_PYTHON:-/usr/bin/python3}
python_flag=()
[ -x "$python" ] && python_flag=(-DPython3_EXECUTABLE="$python")
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DIMPACTGEN_BUILD_BENCHMARKS=ON \
  "${python_flag[@]}"
cmake --build "$build" -j"$jobs" --target impactgen_bench impactgen_bench_scaling \
  impactgen_error_sweep impactgen_report
step_done build

out="$build/bench/report"
mkdir -p "$out"
echo "== benchmark ($repetitions repetitions)"
"$build/bench/impactgen_bench" --benchmark_repetitions="$repetitions" \
  --benchmark_min_time=0.05 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/benchmarks.json" --benchmark_out_format=json
step_done benchmark
echo "== scaling benchmark ($scaling_repetitions repetitions)"
"$build/bench/impactgen_bench_scaling" --benchmark_repetitions="$scaling_repetitions" \
  --benchmark_min_time=0.05 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/scaling.json" --benchmark_out_format=json
step_done "scaling benchmark"
echo "== error sweep"
"$build/bench/impactgen_error_sweep" --out "$out/error_sweep.json"
step_done "error sweep"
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
# the scaling families likewise, each in increasing size up to the first one sympy cannot build
scaling_models="$build/bench/scaling/models"
rm -rf "$out/scaling_sympy"
for family in $(ls "$scaling_models" | sed -n 's/_[0-9]*\.toml$//p' | sort -u); do
  sizes=$(ls "$scaling_models" | sed -n "s/^${family}_0*\([0-9]*\)\.toml$/\1/p" | sort -n |
          paste -sd, -)
  "$python_used" "$root/bench/scaling_models.py" sympy --family "$family" --sizes "$sizes" \
    --models "$scaling_models" --out "$out/scaling_sympy" --python "$python_used" --time-limit 60
done
step_done "sympy generation times"
echo "== report"
revision=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
if [ -n "$(git -C "$root" status --porcelain --untracked-files=no -- generator runtime bench \
           models cmake CMakeLists.txt 2>/dev/null)" ]; then
  revision="$revision with uncommitted changes"
fi
"$build/bench/impactgen_report" --bench "$out/benchmarks.json" --sweep "$out/error_sweep.json" \
  --markdown "$root/docs/benchmarks.md" --svg-dir "$root/docs/benchmarks" \
  --readme "$root/README.md" --command "scripts/report.sh" --revision "$revision" \
  --models-dir "$root/models" --sympy-dir "$out/sympy" --scaling "$out/scaling.json" \
  --scaling-sympy-dir "$out/scaling_sympy"
step_done report
echo "wrote docs/benchmarks.md, docs/benchmarks/*.svg and the README's headline table"
