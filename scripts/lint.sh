#!/usr/bin/env bash
# The lint checks (scripts/test.sh's part "lint"; docs/architecture.md): fails on any
#   format  clang-format difference (the repo's .clang-format) in a C++ source of the project:
#           generator/, runtime/, tests/, bench/, fuzz/, examples/ (not generated/, whose headers
#           are the generator's golden output, and not build directories)
#   tidy    clang-tidy finding (the repo's .clang-tidy) in a translation unit of the project's
#           compile_commands.json, and in the project's headers they include:
#           - every unit of generator/ and runtime/, always (405 s of CPU for 40 units: under
#             3.5 minutes on 2 cores, measured for issue 11);
#           - the units of tests/, fuzz/, examples/ (and bench/ in a benchmarks build) that
#             changed since IMPACTGEN_LINT_BASE (a git revision, default HEAD~1: on a clean
#             clone of main, what the last commit or merge brought; uncommitted changes count),
#             all of a folder's units when one of its headers changed. Checking all 38 costs
#             about 850 s more (GoogleTest, GiNaC or Eigen in each; tests/runtime/
#             test_generic_impact.cpp alone over 190 s): the whole run, about 1,260 s of CPU, would
#             take 10.5 minutes;
#             IMPACTGEN_LINT_ALL=1 does, and so does a checkout without that base (a shallow
#             clone, no git).
# Usage: scripts/lint.sh [format] [tidy]   (default: both)
# The tidy check needs a configured and built build directory (the generated model headers the
# tests include are build outputs): IMPACTGEN_BUILD_DIR (default build/), configured with
# -DCMAKE_EXPORT_COMPILE_COMMANDS=ON, as scripts/test.sh's release part does. IMPACTGEN_LINT_JOBS
# (default nproc) parallel clang-tidy processes. Every finding is printed, then a count per check.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${IMPACTGEN_BUILD_DIR:-"$root/build"}
jobs=${IMPACTGEN_LINT_JOBS:-$(nproc)}
checks=${*:-format tidy}
clang_format=$(command -v clang-format-14 || command -v clang-format || true)
clang_tidy=$(command -v clang-tidy-14 || command -v clang-tidy || true)
status=0

# the project's C++ sources and headers, one per line, sorted (the same list on every machine)
project_sources() {
  (cd "$root" && find generator runtime tests bench fuzz examples -type f \
    \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.cc' \) | LC_ALL=C sort)
}

# clang-format --dry-run over every source: cheap (a second), so all of them, always
check_format() {
  [ -n "$clang_format" ] || { echo "lint: clang-format not found" >&2; return 1; }
  local files
  mapfile -t files < <(project_sources)
  echo "lint: clang-format ($("$clang_format" --version | grep -o 'version [0-9.]*')) over" \
       "${#files[@]} files"
  local report
  if ! report=$(cd "$root" && "$clang_format" --dry-run -Werror "${files[@]}" 2>&1); then
    # one line per file that differs, with how many places (the full diff: clang-format <file>)
    echo "$report" | grep -o '^[^ :]*:[0-9]*:[0-9]*: error' | cut -d: -f1 | uniq -c
    echo "lint: format FAILED: $(echo "$report" | grep -o '^[^ :]*:[0-9]*:[0-9]*: error' |
         cut -d: -f1 | uniq | wc -l) files differ from .clang-format (clang-format -i <file>" \
         "fixes one)"
    return 1
  fi
}

# the translation units of compile_commands.json that belong to the project (not the build
# directory's own generated sources) and are checked (the header says which), one per line:
# generator/ and runtime/ first, then the rest, each group sorted
project_units() {
  local changed=ALL
  if [ "${IMPACTGEN_LINT_ALL:-0}" != 1 ]; then
    local base=${IMPACTGEN_LINT_BASE:-HEAD~1}
    if changed=$(cd "$root" && git rev-parse -q --verify "$base^{commit}" >/dev/null &&
                 git diff --name-only "$base" -- && git ls-files --others --exclude-standard); then
      echo "lint: tests/, fuzz/, examples/, bench/: the units changed since $base" >&2
    else
      echo "lint: no git revision $base here: every unit" >&2
      changed=ALL
    fi
  fi
  python3 - "$build/compile_commands.json" "$root" "$changed" <<'EOF'
import json, os, sys
root = os.path.realpath(sys.argv[2])
changed = None if sys.argv[3] == "ALL" else set(sys.argv[3].split())
# folders whose every unit is checked; of the others, a unit that changed, or every unit of a
# folder one of whose headers changed
always = ("generator", "runtime")
touched = {c.split("/")[0] for c in changed or () if c.endswith((".hpp", ".h"))}


def checked(rel):
    top = rel.split(os.sep)[0]
    return changed is None or top in always or top in touched or rel in changed


units = set()
for entry in json.load(open(sys.argv[1])):
    path = os.path.realpath(os.path.join(entry["directory"], entry["file"]))
    rel = os.path.relpath(path, root)
    if not rel.startswith("..") and not rel.split(os.sep)[0].startswith("build"):
        if checked(rel):
            units.add(rel)
for rel in sorted(units, key=lambda r: (r.split(os.sep)[0] not in always, r)):
    print(os.path.join(root, rel))
EOF
}

# clang-tidy over every translation unit, jobs at a time, each unit's output apart; then the
# findings, once each, and their count per check (`clang-tidy -p <build> <file>` shows one in
# its context). The CPU seconds are summed too: on a shared machine they, not the wall time,
# say what the check costs
check_tidy() {
  [ -n "$clang_tidy" ] || { echo "lint: clang-tidy not found" >&2; return 1; }
  if [ ! -f "$build/compile_commands.json" ]; then
    echo "lint: $build/compile_commands.json missing: configure and build $build with" \
         "-DCMAKE_EXPORT_COMPILE_COMMANDS=ON first (scripts/test.sh's release part does)" >&2
    return 1
  fi
  local out
  out=$(mktemp -d)
  local units
  mapfile -t units < <(project_units)
  echo "lint: clang-tidy ($("$clang_tidy" --version | grep -o 'version [0-9.]*')) over" \
       "${#units[@]} translation units, $jobs at a time"
  # .clang-tidy's header folders, anchored at this checkout (a build directory inside it is out)
  local header_filter
  header_filter="^$(printf '%s' "$root" | sed 's/[][\\.*^$+?(){}|]/\\&/g')$(sed -n \
    "s/^HeaderFilterRegex: '\(.*\)'$/\1/p" "$root/.clang-tidy")"
  local start=$SECONDS
  local failed=0
  printf '%s\n' "${units[@]}" | xargs -P"$jobs" -I{} bash -c \
    'log="$5/$(echo "$4" | tr / _)"; TIMEFORMAT="%U %S"
     { time "$1" -p "$2" --quiet --warnings-as-errors="*" --header-filter="$3" "$4" \
         >"$log.log" 2>&1; } 2>"$log.cpu"' \
    bash "$clang_tidy" "$build" "$header_filter" {} "$out" || failed=1
  # the findings, once each (a header's finding is reported by every unit that includes it)
  cat "$out"/*.log | grep -E '^/.*:[0-9]+:[0-9]+: (warning|error):' |
    sed -e "s|^$root/||" -e 's/,-warnings-as-errors\]$/]/' | LC_ALL=C sort -u >"$out/findings" ||
    true
  echo "lint: clang-tidy took $((SECONDS - start)) s ($(cat "$out"/*.cpu |
    awk '{ cpu += $1 + $2 } END { printf "%.0f", cpu }') s of CPU)"
  if [ "$failed" -ne 0 ] || [ -s "$out/findings" ]; then
    # a unit that failed without a finding (a compile error, a crash): its whole output
    [ -s "$out/findings" ] && cat "$out/findings" || cat "$out"/*.log
    echo "lint: tidy FAILED: $(wc -l <"$out/findings") findings; per check:"
    grep -o '\[[a-z0-9,.-]*\]$' "$out/findings" | LC_ALL=C sort | uniq -c | LC_ALL=C sort -rn
    rm -rf "$out"
    return 1
  fi
  rm -rf "$out"
}

for c in $checks; do
  case "$c" in
    format) check_format || status=1 ;;
    tidy) check_tidy || status=1 ;;
    *) echo "lint.sh: unknown check '$c' (format, tidy)" >&2; exit 2 ;;
  esac
done
[ "$status" -eq 0 ] && echo "lint: passed ($checks)"
exit "$status"
