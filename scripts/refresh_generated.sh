#!/usr/bin/env bash
# Regenerates the checked-in headers in generated/ from models/ with the current generator.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${IMPACTGEN_BUILD_DIR:-"$root/build"}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target impactgen -j"$(nproc)" >/dev/null
rm -f "$root"/generated/*.hpp
"$build/generator/impactgen" generate "$root"/models/*.toml -o "$root/generated"
echo "generated/ refreshed from models/ ($(ls "$root"/generated/*.hpp | wc -l) headers)"
