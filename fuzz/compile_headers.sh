#!/usr/bin/env bash
# Compiles the headers the fuzz entry point saved (fuzz_generate.cpp, IMPACTGEN_FUZZ_HEADERS), as
# a user would: each included alone by a C++17 translation unit, with -Wall -Wextra -Werror,
# -fsyntax-only (compiling in the fuzzer's process is impossible). docs/reliability.md,
# "Fuzzing". Exits 0 when every header compiles (or there is none); otherwise prints the
# compiler's first errors, the model that gave the header and how to keep it, and exits 1.
# Usage: compile_headers.sh CXX RUNTIME_INCLUDE_DIR HEADERS_DIR [MAX]
# MAX (default 0: all) compiles only the MAX most recently written headers, 2 at a time.
set -uo pipefail
cxx=$1 include=$2 dir=$3 max=${4:-0}
[ -d "$dir" ] || { echo "compile_headers: no headers in $dir"; exit 0; }
mapfile -t headers < <(ls -t "$dir"/*.hpp 2>/dev/null)
[ "$max" -gt 0 ] && headers=("${headers[@]:0:$max}")
failed="$dir/failed.txt"
rm -f "$failed"
# compiles one header; on failure records it and prints the compiler's output (called through
# xargs, which shellcheck cannot follow)
# shellcheck disable=SC2317
compile_one() {
  local header=$1
  if ! out=$(printf '#include "%s"\n' "$header" |
    "$cxx" -std=c++17 -Wall -Wextra -Werror -fsyntax-only -I"$include" -x c++ - 2>&1); then
    printf '%s\n' "$header" >>"$failed"
    printf 'compile_headers: %s does not compile:\n%s\n' "$header" "$(head -30 <<<"$out")"
  fi
}
export -f compile_one
export cxx include failed
# shellcheck disable=SC2016  # $1 is the inner shell's argument
printf '%s\n' "${headers[@]}" | grep -v '^$' | xargs -P 2 -I{} bash -c 'compile_one "$1"' _ {}
echo "compile_headers: ${#headers[@]} headers compiled with $cxx -std=c++17 -Wall -Wextra -Werror"
[ -f "$failed" ] || exit 0
while read -r header; do
  echo "compile_headers: the model of ${header##*/} is ${header%.hpp}.toml"
  echo "  keep it as a regression: cp ${header%.hpp}.toml tests/data/bad_models/ (if it must be"
  echo "  refused) or fuzz/regressions/, with the fix"
done <"$failed"
exit 1
