#!/usr/bin/env bash
# Installs the Debian 12 packages burstar builds, tests and benchmarks with; idempotent.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libompl-dev ompl-demos libfcl-dev libccd-dev libeigen3-dev
  liburdfdom-dev libtinyxml-dev libboost-program-options-dev libboost-filesystem-dev
  libboost-system-dev libboost-serialization-dev
  libyaml-cpp-dev libgtest-dev libbenchmark-dev
  python3 python3-matplotlib python3-numpy sqlite3 valgrind
  clang-14 libclang-rt-14-dev llvm-14
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
