#!/usr/bin/env bash
# Instruction counts of the micro-benchmarks (bench/micro/) under callgrind: machine-independent figures for
# before/after comparisons on a shared machine, where times are noise. Every benchmark runs a fixed number of
# iterations (BURSTAR_MICRO_ITERATIONS: ITERATIONS below; each *Search one search, each first-solution benchmark
# at most 20 solves), and callgrind counts the instructions of each benchmark function, its set-up included.
#   scripts/micro_counts.sh [REGEX]      REGEX selects benchmarks as --benchmark_filter does (default: all)
# Prints one line per benchmark: its name, instructions in all, and per iteration. BUILD_DIR (default build),
# ITERATIONS (default 2000), OUT (default results/micro_counts) and MICRO_BINARY (a burstar_micro built
# elsewhere, then not rebuilt) override. All benchmarks take about 10 minutes.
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

# The benchmark functions of bench/micro/, as callgrind names them.
functions=(
  "forwardKinematics(benchmark::State&, unsigned long)" "stateCheck(benchmark::State&, unsigned long)"
  "clearance(benchmark::State&, unsigned long, bool)" "worldDistance(benchmark::State&, unsigned long, bool)"
  "enclosingRadii(benchmark::State&, unsigned long)" "idealNarrowphase(benchmark::State&, unsigned long)"
  "edgeCheck(benchmark::State&, unsigned long)" "graphReset(benchmark::State&, unsigned long)"
  "burMoves(benchmark::State&, unsigned long, int)" "halfSpaces(benchmark::State&, unsigned long)"
  "expansionCold(benchmark::State&, unsigned long, bool)" "search(benchmark::State&, unsigned long, bool)"
  "meshClearance(benchmark::State&, int)" "meshStateCheck(benchmark::State&, int)"
  "guide(benchmark::State&, unsigned long)" "firstSolution(benchmark::State&, unsigned long, bool)")
# A dump at the exit of each, and of the scenarios' loading before them. (Callgrind 3.19 honours only the first
# of several --dump-before, --zero-before or --toggle-collect options, but every --dump-after.)
dumps=("--dump-after=burstar::micro::scenarios()" "--dump-after=burstar::micro::firstSolutionProblems()")
for f in "${functions[@]}"; do
  dumps+=("--dump-after=burstar::micro::(anonymous namespace)::$f")
done

BURSTAR_MICRO_ITERATIONS=$iterations valgrind --tool=callgrind --callgrind-out-file="$out/callgrind.%p" \
  "${dumps[@]}" "$binary" --benchmark_filter="$filter" --benchmark_format=json >"$out/micro.json" \
  2>"$out/valgrind.log"

python3 - "$out" "$iterations" <<'PY'
import glob, json, re, sys
out = sys.argv[1]
benchmarks = json.load(open(f"{out}/micro.json"))["benchmarks"]
names = [b["name"].split("/iterations:")[0] for b in benchmarks]
# The dump at a benchmark function's exit holds what ran since the dump before: the function and Google
# Benchmark's own work between benchmarks (a few hundred instructions).
files = sorted(glob.glob(f"{out}/callgrind.*.*"), key=lambda f: int(f.rsplit(".", 1)[1]))
costs = []
for f in files:
    text = open(f).read()
    if "Trigger: --dump-after=burstar::micro::(anonymous namespace)::" in text:
        costs.append(int(re.search(r"^totals: (\d+)", text, re.M).group(1)))
if len(costs) != len(names):
    sys.exit(f"micro_counts: {len(costs)} dumps for {len(names)} benchmarks")
print(f"{'benchmark':<40} {'instructions':>15} {'per iteration':>14}")
for name, cost, b in zip(names, costs, benchmarks):
    count = b["iterations"]  # 1 for each *Search, fewer than ITERATIONS for the first-solution benchmarks
    print(f"{name:<40} {cost:>15,} {cost / count:>14,.0f}")
PY
