#!/usr/bin/env bash
# Configures and builds burstar in ./build (Release by default; BUILD_TYPE and BUILD_DIR override).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" "$@" >/dev/null
cmake --build "$build_dir" -j"${JOBS:-2}"
