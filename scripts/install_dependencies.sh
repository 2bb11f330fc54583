#!/usr/bin/env bash
# Installs the Debian 12 packages impactgen needs, only those missing (no other downloads).
# --benchmarks also installs Google Benchmark (libbenchmark-dev) and sympy (python3-sympy, the
# benchmarks' peer, bench/sympy_closed_form.py), which only bench/ needs.
# --embedded also installs the Cortex-M cross toolchain (GCC, newlib and its C++ library) and
# QEMU, which the embedded_cortex_m4 test and scripts/embedded_report.sh need.
# --fuzz also installs clang and its libFuzzer and sanitizer runtimes (libclang-rt-14-dev, which
# clang only recommends), which the fuzz build (build-fuzz/, docs/reliability.md) needs.
# --lint also installs clang-format and clang-tidy (14, Debian 12's) and python3, which
# scripts/lint.sh needs.
# The flags combine: install_dependencies.sh --benchmarks --embedded --fuzz --lint.
set -euo pipefail
packages=(g++ cmake make pkg-config libginac-dev libcln-dev libeigen3-dev libtoml11-dev
          nlohmann-json3-dev libgtest-dev ccache)
for flag in "$@"; do
  case "$flag" in
    --benchmarks) packages+=(libbenchmark-dev python3 python3-sympy) ;;
    --embedded)
      packages+=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
                 qemu-system-arm) ;;
    --fuzz) packages+=(clang libclang-rt-14-dev) ;;
    --lint) packages+=(clang-format clang-tidy python3) ;;
    *) echo "install_dependencies.sh: unknown option $flag (--benchmarks, --embedded, --fuzz," \
            "--lint)" >&2
       exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "dependencies: all installed"
  exit 0
fi
echo "dependencies: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
