#!/usr/bin/env bash
# Instruction counts of the micro-benchmarks (bench/micro/) under callgrind: machine-independent figures for
# before/after comparisons on a shared machine, where times are noise. Every benchmark runs a fixed number of
# iterations (BURSTAR_MICRO_ITERATIONS; ITERATIONS below, the *Search benchmarks one search each), and callgrind
# dumps the instructions of each benchmark function, its set-up included, from entry to exit.
#   scripts/micro_counts.sh [REGEX]      REGEX selects benchmarks as --benchmark_filter does (default: all)
# Prints one line per benchmark: its name, instructions in all, and per iteration. BUILD_DIR (default build),
# ITERATIONS (default 2000) and OUT (default results/micro_counts) override.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
out=${OUT:-results/micro_counts}
iterations=${ITERATIONS:-2000}
filter=${1:-.}
if [[ -z ${MICRO_BINARY:-} ]]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DBURSTAR_BUILD_BENCH=ON >/dev/null
  cmake --build "$build_dir" --target burstar_micro -j"${JOBS:-2}" >/dev/null
fi
binary=${MICRO_BINARY:-$build_dir/bench/burstar_micro}
rm -rf "$out"
mkdir -p "$out"

# The benchmark functions of bench/micro/micro_bench.cpp, as callgrind names them.
functions=(
  "forwardKinematics(benchmark::State&, unsigned long)" "stateCheck(benchmark::State&, unsigned long)"
  "clearance(benchmark::State&, unsigned long, bool)" "worldDistance(benchmark::State&, unsigned long, bool)"
  "enclosingRadii(benchmark::State&, unsigned long)" "idealNarrowphase(benchmark::State&, unsigned long)"
  "edgeCheck(benchmark::State&, unsigned long)" "graphReset(benchmark::State&, unsigned long)"
  "burMoves(benchmark::State&, unsigned long, int)" "halfSpaces(benchmark::State&, unsigned long)"
  "expansionCold(benchmark::State&, unsigned long, bool)" "search(benchmark::State&, unsigned long, bool)")
dumps=()
for f in "${functions[@]}"; do
  dumps+=("--dump-before=burstar::micro::(anonymous namespace)::$f"
          "--dump-after=burstar::micro::(anonymous namespace)::$f")
done

run() {  # run NAME ITERATIONS FILTER
  BURSTAR_MICRO_ITERATIONS=$2 valgrind --tool=callgrind --callgrind-out-file="$out/$1.%p" "${dumps[@]}" \
    "$binary" --benchmark_filter="$3" --benchmark_format=json >"$out/$1.json" 2>"$out/$1.log"
}
# Searches are long: one search each; everything else ITERATIONS iterations.
run states "$iterations" "-Search"
run searches 1 "Search"

python3 - "$out" "$filter" "$iterations" <<'EOF'
import glob, json, os, re, sys
out, pattern, iterations = sys.argv[1], re.compile(sys.argv[2]), int(sys.argv[3])
print(f"{'benchmark':<40} {'instructions':>15} {'per iteration':>14}")
for run, count in (("states", iterations), ("searches", 1)):
    names = [b["name"].split("/iterations:")[0] for b in json.load(open(f"{out}/{run}.json"))["benchmarks"]]
    # One dump at every benchmark function's entry (the cost before it) and exit (its own cost), in order.
    files = sorted(glob.glob(f"{out}/{run}.*.*"), key=lambda f: int(f.rsplit(".", 1)[1]))
    costs = []
    for f in files:
        text = open(f).read()
        if "Trigger: Dump after" in text:
            costs.append(int(re.search(r"^totals: (\d+)", text, re.M).group(1)))
    if len(costs) != len(names):
        sys.exit(f"{run}: {len(costs)} dumps for {len(names)} benchmarks")
    for name, cost in zip(names, costs):
        if pattern.search(name):
            print(f"{name:<40} {cost:>15,} {cost / count:>14,.0f}")
EOF
