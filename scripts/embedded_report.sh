#!/usr/bin/env bash
# Regenerates docs/embedded.md: the Cortex-M4F (arm-none-eabi-gcc, float, -Os) code size and
# stack use of every generated routine of every model in models/, and the measurements behind
# its advice: -fno-math-errno, float or double (size, and instructions counted under QEMU),
# cofactor or qr, parameter-only terms (tan(alpha)) and -ffp-contract=off.
#
# How routines are measured: each routine's float instantiation is called from an extern "C"
# noinline wrapper, all of a model's wrappers in one translation unit (one per model), compiled
# with -ffunction-sections -fstack-usage -fcallgraph-info=su. A routine's .text is the size
# (arm-none-eabi-nm -S) of every function reachable from its wrapper in GCC's call graph, each
# counted once; the wrapper itself is left out when it only forwards the call (one callee, at
# most 12 bytes), and counted when GCC inlined the routine into it. Its stack is the deepest
# chain of frames (.su sizes) from there. Library calls (sqrtf, memset, ...) are named, not
# counted: they are shared and precompiled.
#
# Environment: IMPACTGEN (a host impactgen; default: build it in IMPACTGEN_EMBEDDED_BUILD_DIR,
# default build-embedded), IMPACTGEN_JOBS (default 2).
#
# Long on purpose (~700 lines): one report whose sections share the build of the measured
# routines (the toolchain flags, the wrappers, the call-graph reading); each section is a
# function.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${IMPACTGEN_EMBEDDED_BUILD_DIR:-"$root/build-embedded"}
jobs=${IMPACTGEN_JOBS:-2}
work="$build/embedded_report"
out="$root/docs/embedded.md"
started=$(date +%s)

for tool in arm-none-eabi-g++ arm-none-eabi-nm arm-none-eabi-size qemu-system-arm; do
  if ! command -v "$tool" >/dev/null; then
    echo "embedded_report.sh: $tool is missing; run scripts/install_dependencies.sh --embedded" >&2
    exit 1
  fi
done
if [ -z "${IMPACTGEN:-}" ]; then
  if [ ! -f "$build/CMakeCache.txt" ]; then
    launcher=()
    if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DIMPACTGEN_BUILD_TESTS=OFF \
      "${launcher[@]}"
  fi
  cmake --build "$build" --target impactgen -j"$jobs" >/dev/null
  IMPACTGEN="$build/generator/impactgen"
fi
rm -rf "$work"
mkdir -p "$work/gen"

arm=(-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16)
cxxflags=("${arm[@]}" -std=c++17 -Os -fno-exceptions -fno-rtti -ffunction-sections
          -fdata-sections -Wall -Wextra -Werror -I"$work/gen" -I"$root/runtime/include")

# compile SOURCE OBJECT [FLAGS...]: one TU with its stack usage (.su) and call graph (.ci)
compile() {
  local source=$1 object=$2
  shift 2
  arm-none-eabi-g++ "${cxxflags[@]}" "$@" -fstack-usage -fcallgraph-info=su -c "$source" \
    -o "$object"
}


# wrappers HEADER SCALAR PATTERN DIR: for each routine of the header whose name matches PATTERN,
# an extern "C" noinline wrapper report_<i> calling its SCALAR instantiation, and the line
# "<i> <routine> <total ops> <tu>" in DIR/map. Impact routines (impact*), which call shared
# helpers (parameters_are_finite, the two-phase law, each other through `impact`), get a TU of
# their own, DIR/r<i>.cpp, so that GCC inlines as it would for a program calling only that
# routine; the others, which call nothing, share DIR/rest.cpp.
wrappers() {
  mkdir -p "$4"
  awk -v scalar="$2" -v pattern="$3" -v dir="$4" -v header="$(basename "$1")" '
    BEGIN { ops = "-" }
    # starts TU `tu` (once): the header and the namespace
    function open_tu(tu, file) {
      file = dir "/" tu ".cpp"
      if (!(tu in opened)) {
        opened[tu] = 1
        printf "// routines of %s behind extern \"C\" noinline wrappers (%s)\n", header, scalar > file
        printf "#include \"%s\"\nnamespace %s {\n", header, ns > file
      }
      return file
    }
    /^namespace [A-Za-z_0-9]* \{$/ && ns == "" { ns = $2 }
    /^\/\/ Total ops/ { ops = $NF }
    /^inline / {
      line = $0
      # the generator wraps long signatures: join them up to the body
      while (line !~ / noexcept \{$/ && (getline more) > 0) {
        sub(/^ +/, "", more)
        line = line " " more
      }
      sub(/^inline /, "", line)
      sub(/ noexcept \{$/, "", line)
      open = index(line, "(")
      head = substr(line, 1, open - 1)
      params = substr(line, open + 1, length(line) - open - 1)
      name = head
      sub(/.* /, "", name)
      ret = substr(head, 1, length(head) - length(name) - 1)
      this_ops = ops
      ops = "-"
      if (name !~ pattern) next
      gsub(/Scalar/, scalar, ret)
      typed = params
      gsub(/Scalar/, scalar, typed)
      count = split(params, part, ", ")
      args = ""
      for (i = 1; i <= count; ++i) {
        a = part[i]
        sub(/^\[\[maybe_unused\]\] /, "", a)
        sub(/\[.*\]$/, "", a)
        sub(/.*[ *&]/, "", a)
        args = args (i > 1 ? ", " : "") a
      }
      ++n
      tu = name ~ /^impact/ ? "r" n : "rest"
      file = open_tu(tu)
      printf "extern \"C\" __attribute__((noinline, used)) %s report_%d(%s) noexcept {\n", ret, n, typed > file
      printf "  return %s<%s>(%s);\n}\n", name, scalar, args > file
      printf "%d %s %s %s\n", n, name, this_ops, tu > (dir "/map")
    }
    END { for (tu in opened) print "}  // namespace " ns > (dir "/" tu ".cpp") }
  ' "$1"
}

# measure OBJECT I: prints "<text bytes> <stack bytes> <library calls, comma-separated or ->" of
# wrapper report_I in OBJECT (see the file comment for what is counted)
measure() {
  arm-none-eabi-nm -S -t d "$1" >"$1.nm"
  awk -v root="report_$2" '
    function strip(t) { sub(/^[^:]*\.cpp:/, "", t); return t }
    # collects the local functions reachable from f into `reach`, library calls into `lib`
    function walk(f,   list, k, i, c) {
      if (f in reach) return
      reach[f] = 1
      k = split(callees[f], list, " ")
      for (i = 1; i <= k; ++i) {
        c = list[i]
        if (c in external) lib[c] = 1
        else walk(c)
      }
    }
    # the deepest chain of frames from f (generated code does not recurse)
    function depth(f,   list, k, i, c, best, d) {
      best = 0
      k = split(callees[f], list, " ")
      for (i = 1; i <= k; ++i) {
        c = list[i]
        if (c in external) continue
        d = depth(c)
        if (d > best) best = d
      }
      return frame[f] + best
    }
    FNR == 1 { ++file }
    file == 1 { if (NF >= 4) size[$4] = $2 + 0; next }
    $1 == "node:" {
      split($0, field, "\"")
      t = strip(field[2])
      if ($0 ~ /shape : ellipse/) external[t] = 1
      if (match(field[4], /[0-9]+ bytes/)) frame[t] = substr(field[4], RSTART, RLENGTH) + 0
      if (field[4] ~ /bytes \(dynamic/) dynamic = 1
    }
    $1 == "edge:" {
      split($0, field, "\"")
      s = strip(field[2])
      d = strip(field[4])
      if (!((s, d) in edge)) { edge[s, d] = 1; callees[s] = callees[s] " " d; ++ncallees[s] }
    }
    END {
      start = root
      if (ncallees[root] == 1 && size[root] <= 12 && !(substr(callees[root], 2) in external))
        start = substr(callees[root], 2)  # the wrapper only forwards: measure the routine
      walk(start)
      text = 0
      for (f in reach) text += size[f]
      calls = ""
      for (c in lib) calls = calls (calls == "" ? "" : ",") c
      print text, depth(start) (dynamic ? "+dynamic" : ""), (calls == "" ? "-" : calls)
    }
  ' "$1.nm" "${1%.o}.ci"
}

# measure_tu DIR TU: compiles DIR/TU.cpp at -Os, and again with -fno-math-errno, and writes
# DIR/r<i>.txt, "<text> <stack> <calls> <the same with -fno-math-errno>", for its wrappers
measure_tu() {
  local base="$1/$2" i
  compile "$base.cpp" "$base.o"
  compile "$base.cpp" "$base.nme.o" -fno-math-errno
  awk -v tu="$2" '$4 == tu { print $1 }' "$1/map" | while read -r i; do
    echo "$(measure "$base.o" "$i") $(measure "$base.nme.o" "$i")" >"$1/r$i.txt"
  done
}

# run_all DIR...: measures every wrapper TU of the directories, IMPACTGEN_JOBS at a time
run_all() {
  local dir tu i
  for dir in "$@"; do
    while read -r tu; do
      measure_tu "$dir" "$tu" &
      while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
    done < <(awk '{ print $4 }' "$dir/map" | sort -u)
  done
  wait
  for dir in "$@"; do
    while read -r i _; do
      [ -s "$dir/r$i.txt" ] || { echo "embedded_report.sh: measuring $dir failed" >&2; exit 1; }
    done <"$dir/map"
  done
}

# result DIR ROUTINE FIELD: field FIELD (1 text, 2 stack, 3 calls, 4-6 the same with
# -fno-math-errno, 7 ops) of the routine named ROUTINE in DIR
result() {
  local i
  i=$(awk -v r="$2" '$2 == r { print $1; exit }' "$1/map")
  if [ "$3" = 7 ]; then
    awk -v r="$2" '$2 == r { print $3; exit }' "$1/map"
  else
    awk -v f="$3" '{ print $f }' "$1/r$i.txt"
  fi
}

echo "== every routine of models/*.toml (float, -Os)"
models=()
for file in "$root"/models/*.toml; do models+=("$(basename "$file" .toml)"); done
"$IMPACTGEN" generate "$root"/models/*.toml -o "$work/gen" >/dev/null
dirs=()
for model in "${models[@]}"; do
  wrappers "$work/gen/$model.hpp" float '.' "$work/routines/$model"
  dirs+=("$work/routines/$model")
done
run_all "${dirs[@]}"

# link_text OBJECT ENTRY: the .text + .data bytes of the smallest image holding ENTRY and all it
# pulls from newlib and libgcc (sqrtf and errno, tanf, soft-float helpers); prints the image's
# soft-float and libm functions to OBJECT.lib as "<name> <bytes>"
link_text() {
  local elf="${1%.o}.$2.elf"
  arm-none-eabi-g++ "${arm[@]}" -nostartfiles --specs=nosys.specs -Wl,--gc-sections \
    -Wl,--entry="$2" "$1" -o "$elf"
  arm-none-eabi-nm -S -t d --size-sort "$elf" |
    awk 'NF == 4 && $4 ~ /^(__aeabi_|__[a-z]+[sd]f[0-9]?$|__(ieee754|kernel)_|sqrt|tan|__errno|__math)/ { print $4, $2 + 0 }' \
      >"${1%.o}.lib"
  arm-none-eabi-size -B "$elf" | awk 'NR == 2 { print $1 + $2 }'
}

echo "== float or double, strategies, parameter-only terms, -ffp-contract=off"
dpw="$work/routines/double_pendulum_wall"
dpw_impact=$(awk '$2 == "impact_wall" { print $1 }' "$dpw/map")
wrappers "$work/gen/double_pendulum_wall.hpp" double '^impact_wall$' "$work/double"
# the strategies where they differ: models with several bilateral rows
strategy_models=()
for model in "${models[@]}"; do
  rows=$(sed -n 's/^constexpr std::size_t kNumBilateralRows = \([0-9]*\);.*/\1/p' \
           "$work/gen/$model.hpp")
  if [ "$rows" -ge 2 ]; then strategy_models+=("$model"); fi
done
strategy_dirs=()
for strategy in cofactor qr; do
  for model in "${strategy_models[@]}"; do
    "$IMPACTGEN" generate "$root/models/$model.toml" -o "$work/gen" --strategy "$strategy" \
      --suffix "_$strategy" >/dev/null
    wrappers "$work/gen/${model}_$strategy.hpp" float '^impact_' "$work/strategy/${model}_$strategy"
    strategy_dirs+=("$work/strategy/${model}_$strategy")
  done
done
# a parameter-only term: a pendulum striking a wall inclined at alpha, written with tan(alpha),
# with a parameter k = tan(alpha) the controller computes once, and with alpha frozen
mkdir -p "$work/ramp"
ramp_model() {
  cat <<MODEL
name = "$1"
description = "A pendulum striking the wall y = tan(alpha) x - h, written $2."
[parameters]
m = 1
l = 1
h = "1/2"
$3
[[point]]
name = "bob"
mass = "m"
coordinates = ["x", "y"]
[constraints]
rod = "x^2 + y^2 - l^2"
[contacts]
wall = "$4"
MODEL
}
ramp_model ramp_tan "with tan(alpha)" 'alpha = "1/7"' "h + y - tan(alpha)*x" >"$work/ramp/ramp_tan.toml"
ramp_model ramp_k "with k = tan(alpha)" 'k = "1/7"' "h + y - k*x" >"$work/ramp/ramp_k.toml"
cp "$work/ramp/ramp_tan.toml" "$work/ramp/ramp_frozen.toml"
sed -i 's/^name = "ramp_tan"/name = "ramp_frozen"/' "$work/ramp/ramp_frozen.toml"
"$IMPACTGEN" generate "$work/ramp/ramp_tan.toml" "$work/ramp/ramp_k.toml" -o "$work/gen" >/dev/null
"$IMPACTGEN" generate "$work/ramp/ramp_frozen.toml" -o "$work/gen" --freeze alpha >/dev/null
for ramp in ramp_tan ramp_k ramp_frozen; do
  wrappers "$work/gen/$ramp.hpp" float '^impact_wall$' "$work/ramp/$ramp"
done
run_all "$work/double" "${strategy_dirs[@]}" "$work/ramp/ramp_tan" "$work/ramp/ramp_k" \
  "$work/ramp/ramp_frozen"
# -ffp-contract=off (what the firmware example uses for bit-identity)
compile "$dpw/r$dpw_impact.cpp" "$dpw/nocontract.o" -ffp-contract=off
read -r nocontract_text nocontract_stack _ <<<"$(measure "$dpw/nocontract.o" "$dpw_impact")"
float_image=$(link_text "$dpw/r$dpw_impact.o" "report_$dpw_impact")
double_image=$(link_text "$work/double/r1.o" report_1)
declare -A ramp_image
for ramp in ramp_tan ramp_k ramp_frozen; do
  ramp_image[$ramp]=$(link_text "$work/ramp/$ramp/r1.o" report_1)
done

# Instructions per impact under QEMU: a firmware (examples/cortex_m4's startup and linker
# script) calls each variant N times between two reads of SysTick. With -icount shift=0 QEMU's
# virtual clock advances 1 ns per instruction, so SysTick (25 MHz) counts instructions; a loop
# of known length calibrates the ratio. Instructions, not cycles: QEMU does not model timing.
echo "== instructions per impact under QEMU (-icount)"
timing="$work/timing"
mkdir -p "$timing"
"$IMPACTGEN" generate "$root/models/double_pendulum_wall.toml" -o "$work/gen" --suffix _nme \
  >/dev/null
# timing_tu NAME HEADER NAMESPACE SCALAR: one impact of the README's double pendulum state
timing_tu() {
  cat <<SOURCE
// $1: one impact of double_pendulum_wall ($3, $4) at the README's state, for counting
#include "$2"
namespace m = $3;
// globals the compiler cannot see through: every call computes the impact again
$4 $1_q[m::kNumCoordinates] = {0.6, -0.8, 2.2, -2.0};
$4 $1_v0[m::kNumCoordinates] = {0.8, 0.6, 2.0, 2.2};
m::Parameters<$4> $1_params;
m::ImpactResult<$4> $1_out;
extern "C" __attribute__((noinline)) int $1() {
  return static_cast<int>(m::impact_wall($1_q, $1_v0, $1_params, &$1_out));
}
SOURCE
}
timing_tu qr_float double_pendulum_wall.hpp double_pendulum_wall float >"$timing/qr_float.cpp"
timing_tu qr_float_nme double_pendulum_wall_nme.hpp double_pendulum_wall_nme float \
  >"$timing/qr_float_nme.cpp"
timing_tu cofactor_float double_pendulum_wall_cofactor.hpp double_pendulum_wall_cofactor float \
  >"$timing/cofactor_float.cpp"
timing_tu qr_double double_pendulum_wall.hpp double_pendulum_wall double >"$timing/qr_double.cpp"
echo 'extern "C" int nothing() { return 0; }  // the loop and call alone' >"$timing/nothing.cpp"
cat >"$timing/main.cpp" <<'SOURCE'
// Counts the instructions of each impact variant with SysTick under qemu -icount shift=0.
#include <cstdint>
#include <cstdio>

extern "C" int qr_float();
extern "C" int qr_float_nme();
extern "C" int cofactor_float();
extern "C" int qr_double();
extern "C" int nothing();

namespace {

constexpr int kCalls = 1000;
constexpr std::uint32_t kSpins = 100000;  // 2 instructions each

// SysTick: control, reload, current value (a 24-bit down counter)
volatile std::uint32_t* const systick = reinterpret_cast<volatile std::uint32_t*>(0xE000E010);

// SysTick ticks elapsed since `start`
std::uint32_t since(std::uint32_t start) { return (start - systick[2]) & 0xFFFFFFu; }

// kSpins iterations of a 2-instruction loop
__attribute__((noinline)) void spin() {
  std::uint32_t n = kSpins;
  __asm__ volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n));
}

// ticks of kCalls calls of f
std::uint32_t ticks(int (*f)()) {
  const std::uint32_t start = systick[2];
  for (int i = 0; i < kCalls; ++i) f();
  return since(start);
}

}  // namespace

// prints "calibration <instructions> <ticks>", "calls <n>" and "<variant> <status> <ticks>"
int main() {
  systick[1] = 0xFFFFFFu;
  systick[2] = 0;
  systick[0] = 5;  // enabled, processor clock, no interrupt
  const std::uint32_t start = systick[2];
  spin();
  std::printf("calibration %lu %lu\ncalls %d\n", static_cast<unsigned long>(2 * kSpins),
              static_cast<unsigned long>(since(start)), kCalls);
  const struct {
    const char* name;
    int (*f)();
  } variants[] = {{"nothing", nothing},
                  {"qr_float", qr_float},
                  {"qr_float_nme", qr_float_nme},
                  {"cofactor_float", cofactor_float},
                  {"qr_double", qr_double}};
  for (const auto& v : variants)
    std::printf("%s %d %lu\n", v.name, v.f(), static_cast<unsigned long>(ticks(v.f)));
  std::fflush(stdout);
  return 0;
}
SOURCE
for source in qr_float qr_float_nme cofactor_float qr_double nothing main; do
  extra=()
  if [ "$source" = qr_float_nme ]; then extra=(-fno-math-errno); fi
  arm-none-eabi-g++ "${cxxflags[@]}" "${extra[@]}" -c "$timing/$source.cpp" -o "$timing/$source.o"
done
arm-none-eabi-g++ "${cxxflags[@]}" -c "$root/examples/cortex_m4/startup.cpp" -o "$timing/startup.o"
arm-none-eabi-g++ "${arm[@]}" -T "$root/examples/cortex_m4/mps2_an386.ld" --specs=rdimon.specs \
  -nostartfiles -Wl,--gc-sections "$timing"/*.o -o "$timing/timing.elf"
timeout 120 qemu-system-arm -M mps2-an386 -nographic -semihosting -icount shift=0 \
  -kernel "$timing/timing.elf" </dev/null >"$timing/timing.log"
# instructions_of VARIANT: instructions per call, the loop and call subtracted
instructions_of() {
  awk -v v="$1" '
    $1 == "calibration" { per_tick = $2 / $3 }
    $1 == "calls" { calls = $2 }
    $1 == "nothing" { base = $3 }
    $1 == v { if ($2 != 0) { print "status " $2 > "/dev/stderr"; exit 1 }; ticks = $3 }
    END { printf "%.0f\n", (ticks - base) * per_tick / calls }
  ' "$timing/timing.log"
}
declare -A instructions
for v in qr_float qr_float_nme cofactor_float qr_double; do
  instructions[$v]=$(instructions_of "$v")
done

echo "== writing docs/embedded.md"
# constant NAME HEADER: the value of a generated size constant
constant() { sed -n "s/^constexpr std::size_t $1 = \\([0-9]*\\);.*/\\1/p" "$2" | head -1; }
# model_table MODEL: the markdown table of every routine of MODEL
model_table() {
  local dir="$work/routines/$1" header="$work/gen/$1.hpp" sets
  sets=$(grep -c '^constexpr std::size_t kImpactSet_' "$header" || true)
  echo "### $1"
  echo
  echo "Strategy $(sed -n 's/^constexpr const char\* kStrategy = "\([a-z]*\)".*/\1/p' "$header");" \
       "$(constant kNumCoordinates "$header") coordinates; bilateral rows:" \
       "$(constant kNumBilateralRows "$header"); contacts: $(constant kNumContacts "$header");" \
       "impact sets: $sets."
  echo
  echo "| routine | ops | .text (B) | stack (B) | .text, -fno-math-errno | stack, -fno-math-errno | library calls (-fno-math-errno) |"
  echo "|---|---:|---:|---:|---:|---:|---|"
  while read -r i name ops _; do
    read -r text stack calls text_nme stack_nme calls_nme <"$dir/r$i.txt"
    calls_shown="$calls"
    if [ "$calls" != "$calls_nme" ]; then calls_shown="$calls (${calls_nme/#-/none})"; fi
    echo "| \`$name\` | $ops | $text | $stack | $text_nme | $stack_nme | ${calls_shown//,/, } |"
  done <"$dir/map"
  echo
}
# sum_impacts FIELD: the sum of FIELD over every model's impact routines (impact_*)
sum_impacts() {
  local model i name total=0
  for model in "${models[@]}"; do
    while read -r i name _; do
      if [[ $name == impact_* ]]; then
        total=$((total + $(awk -v f="$1" '{ print $f + 0 }' "$work/routines/$model/r$i.txt")))
      fi
    done <"$work/routines/$model/map"
  done
  echo "$total"
}
count_impacts=$(cat "$work"/routines/*/map | awk '$2 ~ /^impact_/' | wc -l)
impact_text=$(sum_impacts 1)
impact_text_nme=$(sum_impacts 4)
impact_stack=$(sum_impacts 2)
impact_stack_nme=$(sum_impacts 5)
cradle_set=$(awk '$2 == "impact_cradle" { print $1 }' "$work/routines/newtons_cradle/map")
read -r cradle_text cradle_stack _ <"$work/routines/newtons_cradle/r$cradle_set.txt"
read -r dpw_text dpw_stack dpw_calls dpw_text_nme dpw_stack_nme _ <"$dpw/r$dpw_impact.txt"
read -r double_text double_stack double_calls _ <"$work/double/r1.txt"
declare -A ramp_text ramp_stack ramp_calls ramp_ops
for ramp in ramp_tan ramp_k ramp_frozen; do
  read -r ramp_text[$ramp] ramp_stack[$ramp] ramp_calls[$ramp] _ <"$work/ramp/$ramp/r1.txt"
  ramp_ops[$ramp]=$(awk '{ print $3 }' "$work/ramp/$ramp/map")
done
revision=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
if [ -n "$(git -C "$root" status --porcelain --untracked-files=no -- generator runtime models \
           2>/dev/null)" ]; then
  revision="$revision with uncommitted changes to generator/, runtime/ or models/"
fi
newlib=$(dpkg-query -W -f='${Version}' libnewlib-arm-none-eabi 2>/dev/null || echo unknown)
elapsed=$(($(date +%s) - started))

{
cat <<MARKDOWN
# Embedded use (Cortex-M4F)

<!-- Written by scripts/embedded_report.sh; do not edit: regenerate with scripts/embedded_report.sh. -->

Generated headers are C++17 without heap, exceptions or RTTI, and take any scalar type. This page
measures what they cost on a Cortex-M4F (single-precision FPU) in float, and answers what embedded
users ask. The test \`embedded_cortex_m4\` (tests/embedded) runs
[examples/cortex_m4](../examples/cortex_m4) under QEMU on every test run: its float results are
bit-identical to an x86-64 float build of the same code (within the float error bound where a
model calls sinf and cosf, which newlib and glibc round differently), and within the float error
bound of double (see [below](#the-firmware-example-and-its-test)).

Measured with $(arm-none-eabi-g++ --version | head -1), newlib $newlib,
$(qemu-system-arm --version | head -1); sources git $revision; $(date -u +%Y-%m-%d);
\`scripts/embedded_report.sh\` took ${elapsed} s. Flags: \`${arm[*]} -std=c++17 -Os
-fno-exceptions -fno-rtti -ffunction-sections\` (the default \`-ffp-contract=fast\`: GCC fuses
\`a * b + c\` into \`vfma.f32\`), Scalar = float, the default strategy unless stated.

In short: double_pendulum_wall's impact routine (qr, 4 coordinates, 2 bilateral rows) takes
$dpw_text B of code and $dpw_stack B of stack ($dpw_text_nme B and $dpw_stack_nme B with
\`-fno-math-errno\`) and about ${instructions[qr_float]} instructions per impact; in double it
takes $double_text B and about ${instructions[qr_double]} instructions (soft float).

## Answers

### -fno-math-errno

With errno semantics (the default) GCC at \`-Os\` compiles \`std::sqrt(x)\` into a call to
newlib's \`sqrtf\`, which must set \`errno\` for a negative argument, and the routine keeps the
values live across it in a stack frame; with \`-fno-math-errno\` it is one \`vsqrt.f32\`
instruction. Generated routines never rely on \`errno\` (a negative ratio makes them report
\`degenerate\` themselves), so \`-fno-math-errno\` is safe for them. Measured over the
$count_impacts impact routines of models/ (one per contact and per impact set): .text $impact_text B -> $impact_text_nme B, summed
stack $impact_stack B -> $impact_stack_nme B. For double_pendulum_wall's \`impact_wall\`:
$dpw_text B -> $dpw_text_nme B of .text, $dpw_stack B -> $dpw_stack_nme B of stack, and
${instructions[qr_float]} -> ${instructions[qr_float_nme]} instructions per impact under QEMU.
Equal numbers mean no routine took a square root: since 0.3.0 the impact routines test their
bound squared, and only the \`householder\` strategy or a model's own \`sqrt\` takes one; where one
does, the flag also drops \`sqrtf\` and \`__errno\` from the image. Use it at least for the translation unit
that holds the impact code.

### float or double

The FPv4-SP unit has no double-precision arithmetic: every double operation becomes a call into
libgcc's soft float (\`__aeabi_dadd\`, \`__aeabi_dmul\`, \`__aeabi_ddiv\`, comparisons,
conversions) and \`sqrt\` runs in software. double_pendulum_wall's \`impact_wall\`:

| | float | double |
|---|---:|---:|
| .text of the routine (B) | $dpw_text | $double_text |
| stack (B) | $dpw_stack | $double_stack |
| smallest image holding it, with the library code it pulls in (B) | $float_image | $double_image |
| instructions per impact (QEMU \`-icount\`) | ${instructions[qr_float]} | ${instructions[qr_double]} |
| library calls | ${dpw_calls//,/, } | ${double_calls//,/, } |

QEMU counts instructions, not cycles (it does not model the pipeline): on the hardware a float
division or square root takes 14 cycles, so cycles exceed these counts, but the soft-float ratio
stands. Float is enough where the routine's own bound is: the relative error of the velocities is
about \`n * conditioning * FLT_EPSILON\` (n coordinates), 5e-7 at conditioning 1 for n = 4; the
routine reports \`degenerate\` when that bound reaches 1. Keep double for
the host (simulation, offline checks).

### cofactor or qr

\`auto\` (the default) takes \`cofactor\` for at most one bilateral row, where both coincide, and
otherwise the cheaper of \`qr\` and \`householder\` by the generator's estimate (\`qr\` on every
model here; \`householder\`, which takes a square root per row, from about seven rows of a chain). With several rows \`cofactor\` is smaller and faster but its error grows like
cond(J)^2 u against cond(J) u for \`qr\` ([generated-api.md](generated-api.md),
[benchmarks.md](benchmarks.md)). In float that decides where a routine still answers: it reports
\`degenerate\` once \`n * conditioning * FLT_EPSILON >= 1\`, so \`qr\` serves configurations up to
cond(J) of about 1/(n FLT_EPSILON) (2e6 for n = 4) and \`cofactor\` only up to about its square root
(1.4e3). Measured (float, impact routine):

| model | strategy | ops | .text (B) | stack (B) | .text, -fno-math-errno | stack, -fno-math-errno |
|---|---|---:|---:|---:|---:|---:|
MARKDOWN
for model in "${strategy_models[@]}"; do
  for strategy in cofactor qr; do
    d="$work/strategy/${model}_$strategy"
    read -r t st _ tn stn _ <"$d/r1.txt"
    echo "| $model | $strategy | $(awk '{ print $3 }' "$d/map") | $t | $st | $tn | $stn |"
  done
done
cat <<MARKDOWN

double_pendulum_wall under QEMU: ${instructions[cofactor_float]} instructions per impact with
\`cofactor\`, ${instructions[qr_float]} with \`qr\`. Choose \`qr\` (the default) unless the
configurations stay far from singular and the bytes matter.

### Impact sets (the two-phase law)

A set routine adds \`impactgen::two_phase_law\` (small_lcp.hpp): two LCPs solved by enumerating
the 2^P active sets of its P contacts, each a P x P elimination on the stack. newtons_cradle's
\`impact_cradle\` (P = 4): $cradle_text B of .text and $cradle_stack B of stack, the chained frames
of the set routine (its R and D arrays), \`two_phase_law\`, \`solve_small_lcp\` and
\`solve_subset\` (the elimination). The running time is bounded by the enumeration, whatever the
data. Reserve stack for the deepest set routine you call (the tables below).

### degenerate and non_finite_input in a controller

Both leave \`*out\` untouched (never NaN): a controller must check the status before it reads the
result.

- \`not_approaching\`: the contact is separating (\`gamma0 >= 0\`); the velocities are copied
  unchanged. Typically the detector fired again right after an impact, or the contact grazes;
  carry on.
- \`degenerate\`: no admissible velocity can strike the contact (its normal lies in the span of
  the constraint normals), the bilateral rows are redundant, or float cannot vouch for one digit
  (\`n * conditioning * FLT_EPSILON >= 1\`). Do not apply an impulse from this call: keep the
  pre-impact velocities or stop the motion along the contact normal, latch a fault, and log q and
  v0 to replay them on the host (\`impactgen eval\` prints the high-precision reference). Near
  singular configurations prefer \`qr\`, and watch \`conditioning\` on \`ok\` results: it tells
  how close the next call is to \`degenerate\`.
- \`non_finite_input\`: a NaN or Inf reached q, v0, t or the parameters, which is an upstream
  failure (estimator, sensor, a diverged integration). Discard the step, reset the estimator or go
  to a safe state; retrying with the same inputs cannot help.

The firmware example runs every status: its states include a separating contact, a NaN input and a
degenerate configuration (the double pendulum with both rods along the wall's normal).

### Parameter-only terms (tan(alpha))

Generated code recomputes every term that depends only on parameters at each call: cheap for
\`1 / m\`, not for \`tan(alpha)\`, which calls \`tanf\` at each impact and pulls in newlib's
argument reduction. A pendulum striking a wall inclined at alpha, three ways (float, impact
routine; image: the smallest image holding it, with its library code):

| written as | ops | .text (B) | stack (B) | library calls | image (B) |
|---|---:|---:|---:|---|---:|
| \`tan(alpha)\` in the model | ${ramp_ops[ramp_tan]} | ${ramp_text[ramp_tan]} | ${ramp_stack[ramp_tan]} | ${ramp_calls[ramp_tan]//,/, } | ${ramp_image[ramp_tan]} |
| a parameter \`k\`, set once to tan(alpha) by the controller | ${ramp_ops[ramp_k]} | ${ramp_text[ramp_k]} | ${ramp_stack[ramp_k]} | ${ramp_calls[ramp_k]//,/, } | ${ramp_image[ramp_k]} |
| \`tan(alpha)\` with alpha frozen (\`--freeze alpha\`, CMake \`FREEZE alpha\`) | ${ramp_ops[ramp_frozen]} | ${ramp_text[ramp_frozen]} | ${ramp_stack[ramp_frozen]} | ${ramp_calls[ramp_frozen]//,/, } | ${ramp_image[ramp_frozen]} |

Write parameter-only transcendental terms as parameters of their own and compute them once, when
the parameters change. A parameter that never changes can be frozen instead: \`FREEZE\` folds it
into the code as an exact constant and GCC evaluates \`tan(1/7)\` at compile time (constant
expressions in a model, such as \`cos(pi/7)\`, fold likewise).

### -ffp-contract=off

GCC fuses \`a * b + c\` into \`vfma.f32\` by default, also in \`-std=c++17\`: results then differ in
the last bits from a build without fused multiply-adds (x86-64 without FMA). The firmware example
compiles with \`-ffp-contract=off\` so that its results can be compared bit for bit with the host;
it costs double_pendulum_wall's \`impact_wall\` $dpw_text B -> $nocontract_text B of .text
($dpw_stack B -> $nocontract_stack B of stack). Leave contraction on in production unless you
need bit-identity with another platform.

## The firmware example and its test

[examples/cortex_m4](../examples/cortex_m4) is a standalone CMake project for the QEMU board
mps2-an386 (Cortex-M4F): toolchain file \`arm-none-eabi.cmake\`, startup code (vector table,
reset handler copying .data, zeroing .bss, enabling the FPU, calling main, exiting through
semihosting with main's status), linker script, and \`impacts.cpp\`, the only translation unit
with generated code (Scalar = float). It runs double_pendulum_wall (qr), pendulum_slanted_wall
(cofactor), newtons_cradle (an impact set, the two-phase law), skate_wall (a velocity constraint),
paddle_ball (a moving contact) and two models in generalized coordinates (format v2, a mass matrix
M(q) with sin and cos): compass_gait_angles (the heel strike in leg angles) and rabbit_biped
(RABBIT's plastic heel strike, impact set \`strike\`: a floating base, 7 coordinates). It runs them
on states embedded as exact float constants (states.hpp, written by
tests/embedded/embedded_make_states; the bipeds' states are drawn around a walking posture), and
prints every result through semihosting with its bit pattern. The build fails if \`arm-none-eabi-nm -u\` finds
heap (\`malloc\`, \`_Znwj\`, \`_Zdl*\`), exception (\`__cxa_*\`, \`_Unwind_*\`) or double-precision
(\`__aeabi_d*\`) symbols in the impact object. Build and run it:

\`\`\`sh
scripts/install_dependencies.sh --embedded   # gcc-arm-none-eabi, newlib, libstdc++, qemu-system-arm
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 --target impactgen impactgen_runtime
cmake --install build --prefix /tmp/impactgen-host
cmake -S examples/cortex_m4 -B build-m4 -DCMAKE_TOOLCHAIN_FILE=examples/cortex_m4/arm-none-eabi.cmake \\
      -Dimpactgen_DIR=/tmp/impactgen-host/lib/cmake/impactgen
cmake --build build-m4 -j2
qemu-system-arm -M mps2-an386 -nographic -semihosting -kernel build-m4/app.elf
\`\`\`

The test does the same from the build tree and compares: \`ctest --test-dir build -R
embedded_cortex_m4 --output-on-failure\` (skipped, naming \`scripts/install_dependencies.sh
--embedded\`, when the toolchain or QEMU is missing). It checks that every state is admissible up
to its rounding to float, that each routine returns the status its state was built for, that the
firmware's floats equal an x86-64 float build of the same code (\`-ffp-contract=off\` on both) bit
for bit, and that float is within \`4 n conditioning FLT_EPSILON\` of double, relative to the scale
of each group of values. For a format v2 model the velocities and normal velocities are measured
in the norms of M(q), in which its routines are backward stable: velocity i against
\`sqrt((M^-1)_ii) max |v|_M\`, a normal velocity \`b . v\` also against \`|b|_(M^-1) max |v|_M\`. The
format v1 routines use only + - * / and sqrt, which IEEE 754 rounds correctly on both targets; a
routine whose model calls sinf, cosf, ... (both format v2 models: newlib and glibc may differ in
the last bit) is compared within twice that bound instead.

## Cross-compiling with a host generator

The generator runs on the build machine; the firmware only includes its headers and
\`impactgen/*.hpp\` (impactgen::runtime_headers). Install impactgen on the host and point the
cross build at it:

\`\`\`cmake
find_package(impactgen REQUIRED)   # -Dimpactgen_DIR=<host prefix>/lib/cmake/impactgen
impactgen_generate(my_models MODELS models/my_robot.toml
                   CONTACTS heel IMPACTS heel_toe FREEZE g=9.81)  # only what the firmware needs
target_link_libraries(my_firmware PRIVATE my_models)
\`\`\`

\`IMPACTGEN_EXECUTABLE=/path/to/impactgen\` overrides the generator the package names (for
instance a generator built elsewhere). A cross build that adds impactgen's source tree with
\`add_subdirectory\` builds no generator either: it takes \`IMPACTGEN_EXECUTABLE\` or \`impactgen\`
from the host PATH. The package's \`impactgen::runtime\` (Eigen) is not offered when
cross-compiling; generated headers do not need it. \`CONTACTS\` and \`IMPACTS\` shorten the
header and its compile time; the image holds only the inline routines the firmware calls anyway
(a dispatching routine such as \`impact(contact, ...)\` holds every contact's).

## Code size and stack per routine

Every routine of every model in models/, float, \`-Os\`. ops: the header's \`// Total ops\` count
(for impact sets, before the LCP). .text: the bytes of the routine's out-of-line float
instantiation and of every function it calls in its translation unit that GCC did not inline
(each counted once), from \`arm-none-eabi-nm -S\`; where GCC inlined the routine into the
extern "C" noinline wrapper the report calls it through, the wrapper's bytes. Stack: the deepest
chain of frames from there, from \`-fstack-usage\` with GCC's call graph
(\`-fcallgraph-info=su\`). Library calls are listed, not counted: \`sqrtf\` (only with errno
semantics), \`memset\`/\`memcpy\` (clearing and copying result structs). Impact routines, which call
shared helpers, are each compiled alone, as in a program calling only that routine; the other
routines call nothing and share one translation unit per model. The dispatching routines
(\`phi\`, \`impact\`, ...) switch over the contacts and include every contact's routine.

MARKDOWN
for model in "${models[@]}"; do model_table "$model"; done
} >"$out"
echo "wrote docs/embedded.md ($(($(date +%s) - started)) s)"
