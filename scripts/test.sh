#!/usr/bin/env bash
# Sets up, builds and runs every test through ctest, then checks the installed package as an application sees it.
# The sanitizer and fuzz jobs (scripts/sanitize.sh, scripts/fuzz.sh; docs/reliability.md) run when
# BURSTAR_CI_SANITIZE=1: they are not yet verified to fit CI's time on a clean machine.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j2
./scripts/check_install.sh
if [[ ${BURSTAR_CI_SANITIZE:-0} == 1 ]]; then
  ./scripts/sanitize.sh
  ./scripts/fuzz.sh
fi
