#!/usr/bin/env bash
# Quick start, step 1: install what is missing, build impactgen, compile the example models at
# build time and run the demo (one impact per model: generated, generic and reference).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${IMPACTGEN_BUILD_DIR:-"$root/build"}
"$root/scripts/install_dependencies.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)" --target impactgen impactgen_example_headers demo quickstart
echo
echo "== impactgen $("$build/generator/impactgen" --version | cut -d' ' -f2): headers for models/*.toml are in $build/generated_models"
"$build/examples/demo"
