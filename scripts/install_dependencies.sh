#!/usr/bin/env bash
# Installs the Debian 12 packages impactgen needs, only those missing (no other downloads).
# --benchmarks also installs Google Benchmark (libbenchmark-dev), which only bench/ needs.
set -euo pipefail
packages=(g++ cmake make pkg-config libginac-dev libcln-dev libeigen3-dev libtoml11-dev
          nlohmann-json3-dev libgtest-dev)
if [ "${1:-}" = "--benchmarks" ]; then
  packages+=(libbenchmark-dev)
fi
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
