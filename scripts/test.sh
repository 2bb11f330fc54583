#!/usr/bin/env bash
# Quick start, step 2: install what is missing (the Cortex-M toolchain and QEMU included, for
# the embedded test), build everything and run the whole test suite. ccache, when present,
# makes the package tests' second build of the generator (FetchContent) nearly free.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${IMPACTGEN_BUILD_DIR:-"$root/build"}
"$root/scripts/install_dependencies.sh" --embedded
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$root"
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DIMPACTGEN_BUILD_TESTS=ON "${launcher[@]}"
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
