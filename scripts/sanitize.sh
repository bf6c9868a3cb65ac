#!/usr/bin/env bash
# Builds burstar, its tool and its tests with AddressSanitizer and UndefinedBehaviorSanitizer (clang, -O1, line
# tables; in build-asan, SANITIZE_BUILD_DIR overrides) and runs ctest there. Any sanitizer report, including a leak,
# fails its test: the build does not recover from undefined behaviour, and UBSAN_OPTIONS/ASAN_OPTIONS halt.
# Skipped: the heaviest planner study (minutes under ASan; its code runs in the other planner tests too) and the
# Panda study, whose 30 s deadline ASan's slowdown breaks. SANITIZE_SKIP sets the ctest -E regular expression,
# empty to run everything.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${SANITIZE_BUILD_DIR:-build-asan}
cxx=${SANITIZE_CXX:-clang++-14}
debug_info=-gline-tables-only
[[ $cxx == *g++* ]] && debug_info=-g1
skip=${SANITIZE_SKIP-PaperScenarios\.ReturnedPathsPassAFineMotionCheckAndRepeat|PandaPlanning\.DefaultBurARAstarSolvesDevelopmentProblems}

cmake -S . -B "$build_dir" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 $debug_info" -DBURSTAR_SANITIZE=ON -DBURSTAR_BUILD_BENCH=OFF >/dev/null
cmake --build "$build_dir" -j"${JOBS:-2}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
# Readable stacks; Debian's llvm-14 names its symbolizer with the version.
[[ -z ${ASAN_SYMBOLIZER_PATH:-} && -x /usr/bin/llvm-symbolizer-14 ]] && export ASAN_SYMBOLIZER_PATH=/usr/bin/llvm-symbolizer-14
ctest --test-dir "$build_dir" --output-on-failure -j2 ${skip:+-E "$skip"}
