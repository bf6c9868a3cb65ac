#!/usr/bin/env bash
# Sets up, builds and runs every test through ctest, then the sanitizer and fuzz jobs.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j2
# The installed package as an application uses it (reuses the build above; under a minute).
./scripts/check_install.sh
# The tests again under AddressSanitizer and UndefinedBehaviorSanitizer, then each input parser's fuzz target for
# a bounded time (docs/reliability.md); each builds in a directory of its own.
./scripts/sanitize.sh
./scripts/fuzz.sh
