#!/usr/bin/env bash
# A bounded fuzzing session (the test fuzz_bounded, docs/reliability.md "Fuzzing"): runs the
# libFuzzer binary for SECONDS over a working corpus in the build directory, seeded from
# fuzz/corpus/, with the per-input limits, and writes its numbers to BUILD/fuzz_stats.json.
# Exits 0 when nothing was found; otherwise prints what was found (crash, timeout or memory),
# the input's path and how to keep it as a regression, and exits 1.
# Usage: run_fuzz.sh FUZZER FUZZ_SOURCE_DIR BUILD_DIR SECONDS TIMEOUT RSS_LIMIT_MB MAX_LEN
# Environment: IMPACTGEN_FUZZ_SECONDS overrides SECONDS; IMPACTGEN_FUZZ_FLAGS adds libFuzzer
# flags (e.g. "-fork=2 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1" for long runs);
# IMPACTGEN_FUZZ_SEED sets libFuzzer's seed (default 1, so that the test command's session
# mutates the same way on every run; 0 lets libFuzzer pick one, as long runs should).
# After the session, the IMPACTGEN_FUZZ_COMPILE_SAMPLE (default 12) headers the session generated
# last are compiled with IMPACTGEN_FUZZ_CXX (default g++) by compile_headers.sh; one that does not
# compile is a finding (result header_does_not_compile), its model named.
set -uo pipefail
compile_sample=${IMPACTGEN_FUZZ_COMPILE_SAMPLE:-12}
fuzzer=$1 source_dir=$2 build=$3 seconds=${IMPACTGEN_FUZZ_SECONDS:-$4} timeout=$5 rss=$6 max_len=$7
work="$build/fuzz_corpus"          # grows from run to run: each session starts where the last ended
artifacts="$build/fuzz_artifacts"  # crash-*, timeout-*, oom-*, leak-* inputs
log="$build/fuzz_log.txt"
stats="$build/fuzz_stats.json"
headers="$build/fuzz_headers"      # the last distinct headers the session generated, to compile
mkdir -p "$work" "$artifacts"
rm -f "$stats"
rm -rf "$headers"
export IMPACTGEN_FUZZ_HEADERS="$headers" IMPACTGEN_FUZZ_HEADERS_RING=64
before=$(find "$artifacts" -type f | sort)
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=1"
export LSAN_OPTIONS="${LSAN_OPTIONS:-}:suppressions=$source_dir/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-}:print_stacktrace=1:halt_on_error=1"
start=$(date +%s.%N)
# shellcheck disable=SC2086  # IMPACTGEN_FUZZ_FLAGS is a list of flags
"$fuzzer" -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb="$rss" \
  -seed="${IMPACTGEN_FUZZ_SEED:-1}" -max_len="$max_len" -dict="$source_dir/impactgen.dict" \
  -artifact_prefix="$artifacts/" \
  -print_final_stats=1 ${IMPACTGEN_FUZZ_FLAGS:-} "$work" "$source_dir/corpus" >"$log" 2>&1
status=$?
end=$(date +%s.%N)
elapsed=$(awk "BEGIN { printf \"%.1f\", $end - $start }")
found=$(comm -13 <(echo "$before") <(find "$artifacts" -type f | sort) | grep -v '^$')

# the last value of a final statistic (stat::NAME: value), 0 when libFuzzer printed none
stat() { grep -o "^stat::$1: *[0-9]*" "$log" | tail -1 | grep -o '[0-9]*$' || echo 0; }
executions=$(stat number_of_executed_units)
[ "$executions" = 0 ] && executions=$(grep -o '^#[0-9]*' "$log" | tail -1 | tr -d '#')
executions=${executions:-0}
result=ok
if [ -n "$found" ] || [ $status -ne 0 ]; then
  case "$found" in
    *timeout-*) result=timeout ;;
    *oom-*) result=out_of_memory ;;
    *leak-*) result=leak ;;
    *) result=crash ;;
  esac
fi
# a sample of the headers the session generated, compiled as a user would (g++ by default)
compiled=0
if [ "$result" = ok ]; then
  compiled=$(find "$headers" -name '*.hpp' 2>/dev/null | wc -l)
  [ "$compiled" -gt "$compile_sample" ] && compiled=$compile_sample
  if ! bash "$source_dir/compile_headers.sh" "${IMPACTGEN_FUZZ_CXX:-g++}" \
    "$source_dir/../runtime/include" "$headers" "$compile_sample" >"$build/fuzz_compile_log.txt" 2>&1; then
    result=header_does_not_compile
    found=""
    while read -r header; do  # kept with the artifacts: the next session empties $headers
      kept="$artifacts/header-$(basename "${header%.hpp}").toml"
      cp "${header%.hpp}.toml" "$kept" && found+="$kept"$'\n'
    done <"$headers/failed.txt"
  fi
fi
artifact_json=$(printf '%s\n' "$found" | awk 'NF { printf "%s\"%s\"", (n++ ? ", " : ""), $0 }')
cat >"$stats" <<EOF
{
  "target": "impactgen_fuzz (read_model, check_model, symbolic stage, emit_header, read_state, state_residuals)",
  "sanitizers": "address,undefined",
  "result": "$result",
  "seconds_requested": $seconds,
  "seconds": $elapsed,
  "executions": $executions,
  "executions_per_second": $(stat average_exec_per_sec),
  "seed_corpus_files": $(find "$source_dir/corpus" -type f | wc -l),
  "corpus_files": $(find "$work" -type f | wc -l),
  "new_units_added": $(stat new_units_added),
  "peak_rss_mb": $(stat peak_rss_mb),
  "limits": {"timeout_s": $timeout, "rss_limit_mb": $rss, "max_len": $max_len},
  "headers_compiled": $compiled,
  "artifacts": [$artifact_json]
}
EOF
echo "fuzz_bounded: $result, $executions executions in $elapsed s; numbers in $stats"
if [ "$result" = ok ]; then exit 0; fi
if [ "$result" = header_does_not_compile ]; then
  echo "fuzz_bounded: FOUND A BUG: a generated header does not compile:"
  head -60 "$build/fuzz_compile_log.txt"
  # shellcheck disable=SC2086  # one line per kept model
  printf 'fuzz_bounded: its model kept as %s\n' $found
  exit 1
fi
echo "fuzz_bounded: FOUND A BUG ($result, libFuzzer exit $status). The report (from $log):"
# from the first line of the report (an uncaught exception, a sanitizer, a broken contract, the
# time or memory limit) on, without libFuzzer's dumps of the input
awk '/terminate called|==[0-9]+== ?ERROR|runtime error|contract broken|ALARM|out-of-memory/ { on = 1 }
     on && !/^0x|^Base64|^MS:|^artifact_prefix/ { print; if (++n == 60) exit }' "$log"
for f in $found; do
  echo "fuzz_bounded: input kept as $f"
  echo "  keep it as a regression: cp $f $source_dir/regressions/<what-it-is>"
  echo "  replay it: $fuzzer -runs=0 $f   (or impactgen_fuzz_replay $f in any build)"
done
exit 1
