#!/usr/bin/env bash
# Quick start, step 2: install what is missing (the Cortex-M toolchain and QEMU included, for
# the embedded test; clang and its libFuzzer runtime, for the fuzzer; clang-format and
# clang-tidy, for the lint checks), then build and run the test suite three times
# (docs/reliability.md), with the lint checks after the first:
#   build/       Release: the whole suite, the fuzz corpora replayed
#   (lint)       scripts/lint.sh: clang-format over every source, clang-tidy over the
#                translation units of build/compile_commands.json (docs/architecture.md)
#   build-asan/  AddressSanitizer + UndefinedBehaviorSanitizer: the suite but the package and
#                embedded tests (they rebuild the project outside the sanitizers)
#   build-fuzz/  clang + libFuzzer: the fuzz regressions and a bounded fuzzing session that
#                writes build-fuzz/fuzz_stats.json
# Every part runs even when an earlier one fails; a summary at the end names the failed parts.
# ccache, when present, makes the rebuilds (and the package tests' FetchContent build) cheap.
# Environment: IMPACTGEN_BUILD_DIR, IMPACTGEN_ASAN_BUILD_DIR, IMPACTGEN_FUZZ_BUILD_DIR (build
# directories); IMPACTGEN_TEST_PARTS (default "release lint asan fuzz"); IMPACTGEN_FUZZ_SECONDS
# (the bounded session's length, default 90).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${IMPACTGEN_BUILD_DIR:-"$root/build"}
asan_build=${IMPACTGEN_ASAN_BUILD_DIR:-"$root/build-asan"}
fuzz_build=${IMPACTGEN_FUZZ_BUILD_DIR:-"$root/build-fuzz"}
parts=${IMPACTGEN_TEST_PARTS:-"release lint asan fuzz"}
"$root/scripts/install_dependencies.sh" --embedded --fuzz --lint
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$root"
  # the -g builds (asan, fuzz) otherwise hash the working directory: a new clone would miss
  export CCACHE_NOHASHDIR=1
fi
jobs=$(nproc)
failed=()
part_times=()
# The sanitizers' run-time options: any report fails the program that made it; leaks inside the
# system libraries (CLN) are suppressed by fuzz/lsan.supp, silently (the CLI tests compare
# stderr).
sanitizer_env=(ASAN_OPTIONS=detect_leaks=1
               LSAN_OPTIONS=suppressions=$root/fuzz/lsan.supp:print_suppressions=0
               UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1)

# runs one part (a function below, which returns non-zero at its first failing step), recording
# a failure instead of stopping
part() {
  local name=$1
  shift
  echo "=== test.sh: $name"
  local start=$SECONDS
  if "$@"; then
    echo "=== test.sh: $name passed in $((SECONDS - start)) s"
  else
    echo "=== test.sh: $name FAILED after $((SECONDS - start)) s"
    failed+=("$name")
  fi
  part_times+=("\"$name\": $((SECONDS - start))")
}

# the seconds of each part, for docs/reliability.md (scripts/reliability_report.py)
record_part_times() {
  mkdir -p "$build"
  local IFS=,
  echo "{${part_times[*]}}" >"$build/test_parts.json"
}

# the Release build, configured with the compile_commands.json the lint part reads
configure_release() {
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DIMPACTGEN_BUILD_TESTS=ON \
    -DCMAKE_EXPORT_COMPILE_COMMANDS=ON "${launcher[@]}"
}

# the Release build and the whole suite
release() {
  configure_release || return 1
  cmake --build "$build" -j"$jobs" || return 1
  ctest --test-dir "$build" --output-on-failure -j"$jobs"
}

# the format check, then clang-tidy on the Release build (built here when the release part did
# not run: the tests' translation units include the headers the build generates); the format
# check runs even when the build fails
lint() {
  local status=0
  "$root/scripts/lint.sh" format || status=1
  if configure_release && cmake --build "$build" -j"$jobs"; then
    IMPACTGEN_BUILD_DIR="$build" IMPACTGEN_LINT_JOBS="$jobs" "$root/scripts/lint.sh" tidy ||
      status=1
  else
    status=1
  fi
  return "$status"
}

# the suite under ASan + UBSan, g++ (the project's compiler), -O1 with line tables; 4 random
# models instead of the Release build's 12 (their checks are built and run in this build too: the
# Release run checks the values, this one the memory)
asan() {
  local flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  cmake -S "$root" -B "$asan_build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_CXX_FLAGS="$flags" \
    -DIMPACTGEN_BUILD_TESTS=ON -DIMPACTGEN_RANDOM_MODEL_COUNT=4 "${launcher[@]}" || return 1
  env "${sanitizer_env[@]}" cmake --build "$asan_build" -j"$jobs" || return 1
  env "${sanitizer_env[@]}" ctest --test-dir "$asan_build" --output-on-failure -j"$jobs" \
    -E '^(package_|embedded_)'
}

# the libFuzzer build: the regressions, then the bounded session (fuzz/run_fuzz.sh)
fuzz() {
  cmake -S "$root" -B "$fuzz_build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DIMPACTGEN_FUZZ=ON \
    -DIMPACTGEN_BUILD_TESTS=OFF -DIMPACTGEN_BUILD_EXAMPLES=OFF -DIMPACTGEN_INSTALL=OFF \
    "${launcher[@]}" || return 1
  cmake --build "$fuzz_build" -j"$jobs" --target impactgen_fuzz || return 1
  env "${sanitizer_env[@]}" ctest --test-dir "$fuzz_build" --output-on-failure -j"$jobs"
}

for p in $parts; do
  case "$p" in
    release | lint | asan | fuzz) part "$p" "$p" ;;
    *) echo "test.sh: unknown part '$p' in IMPACTGEN_TEST_PARTS (release, lint, asan, fuzz)" >&2
       exit 2 ;;
  esac
done
record_part_times
# what this run measured, as docs/reliability.md quotes it (scripts/reliability_report.py)
python3 "$root/scripts/reliability_report.py" --print --build "$build" --asan-build "$asan_build" \
  --fuzz-build "$fuzz_build" || true
if [ ${#failed[@]} -ne 0 ]; then
  echo "=== test.sh: FAILED: ${failed[*]} (the output above each 'FAILED' line says what)"
  exit 1
fi
echo "=== test.sh: all passed ($parts) in $SECONDS s"
