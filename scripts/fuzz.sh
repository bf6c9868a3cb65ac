#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (one per input parser) with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer, and runs each for FUZZ_SECONDS (default 25) over a seed corpus of the real files in
# configs/ and ../shared/datasets. Fails on the first crash, sanitizer report, escaped exception (anything but
# burstar::InputError), input slower than 10 s or leak; the reproducer is kept in BUILD/findings/ and can be
# replayed with BUILD/fuzz/fuzz_<target> FILE. fuzz/seeds/ adds seeds for what no real file holds yet (meshes).
# FUZZ_BUILD_DIR (default build-fuzz), FUZZ_CXX (default clang++-14), FUZZ_TARGETS (default all four) override.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${FUZZ_BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-25}
targets=(${FUZZ_TARGETS:-robot scene request bench_config})
shared=../shared

cmake -S . -B "$build_dir" -DCMAKE_CXX_COMPILER="${FUZZ_CXX:-clang++-14}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DBURSTAR_FUZZ=ON -DBURSTAR_BUILD_TESTS=OFF -DBURSTAR_BUILD_BENCH=OFF >/dev/null
cmake --build "$build_dir" -j"${JOBS:-2}" --target fuzz_targets

# Seeds: every real file of each kind. Robot inputs are a URDF, or a URDF, the separator and an SRDF.
seeds=$build_dir/seeds
rm -rf "$seeds"
mkdir -p "$seeds"/{robot,scene,request,bench_config} "$build_dir/findings"
roots=(configs fuzz/seeds)
[[ -d $shared/datasets ]] && roots+=("$shared/datasets" "$shared/robots")
n=0
while IFS= read -r -d '' file; do
  n=$((n + 1)); cp "$file" "$seeds/robot/urdf$n"
done < <(find "${roots[@]}" -name '*.urdf' -print0)
for srdf in configs/robots/panda/panda.srdf; do
  { cat "${srdf%/*}/panda_spherized.urdf"; printf '\n<!-- burstar-fuzz: srdf -->\n'; cat "$srdf"; } \
    > "$seeds/robot/with_srdf"
done
n=0
while IFS= read -r -d '' file; do
  n=$((n + 1)); cp "$file" "$seeds/scene/scene$n"
done < <(find "${roots[@]}" -name 'scene*.yaml' -print0)
n=0
while IFS= read -r -d '' file; do
  n=$((n + 1)); cp "$file" "$seeds/request/request$n"
done < <(find "${roots[@]}" -name 'request*.yaml' -print0)
n=0
while IFS= read -r -d '' file; do
  n=$((n + 1)); cp "$file" "$seeds/bench_config/cfg$n"
done < <(find configs/benchmarks fuzz/seeds -name '*.cfg' -print0)

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
# Readable stacks; Debian's llvm-14 names its symbolizer with the version.
[[ -z ${ASAN_SYMBOLIZER_PATH:-} && -x /usr/bin/llvm-symbolizer-14 ]] && export ASAN_SYMBOLIZER_PATH=/usr/bin/llvm-symbolizer-14
status=0
for target in "${targets[@]}"; do
  case $target in
    robot) dict=fuzz/urdf.dict ;;
    scene | request) dict=fuzz/yaml.dict ;;
    bench_config) dict=fuzz/cfg.dict ;;
    *) echo "fuzz: unknown target '$target'" >&2; exit 2 ;;
  esac
  # New inputs go to the first directory (kept between local runs); the seeds stay as they are.
  corpus=$build_dir/corpus/$target
  mkdir -p "$corpus"
  echo "fuzz: $target for $seconds s ($(ls "$seeds/$target" | wc -l) seeds)"
  start=$(date +%s)
  if "$build_dir/fuzz/fuzz_$target" "$corpus" "$seeds/$target" -dict="$dict" -max_total_time="$seconds" \
      -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
      -artifact_prefix="$build_dir/findings/$target-" > "$build_dir/fuzz_$target.log" 2>&1; then
    echo "fuzz: $target passed: $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$build_dir/fuzz_$target.log" \
      | grep -o '[0-9]*$') inputs in $(( $(date +%s) - start )) s"
  else
    status=1
    echo "fuzz: $target FAILED; the log is $build_dir/fuzz_$target.log, the input in $build_dir/findings/:" >&2
    grep -E -A30 'ERROR|runtime error|terminate|deadly signal|Timeout|leak' "$build_dir/fuzz_$target.log" | head -60 >&2
  fi
done
exit "$status"
