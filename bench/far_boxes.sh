#!/usr/bin/env bash
# Scenes of many objects (docs/results.md, issue 15 item 5): box_panda 0001 with N far boxes, BurARAstar and
# RRTConnect through burstar's checker to their first solution. One process per run (planner seed = run), the
# counts and planners interleaved, so that every N sees the same samples; prints every run, then per N and planner
# the median solve time and its ratio to N = 0.
#   bench/far_boxes.sh [RUNS] [COUNTS]     defaults: 5 runs, counts 0,100,1000,5000; EXTRA passes more options
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
counts=${2:-0,100,1000,5000}
binary=${BUILD_DIR:-build}/bench/burstar_far_boxes
out=$(mktemp)
for ((run = 1; run <= runs; ++run)); do
  for count in ${counts//,/ }; do
    for planner in BurARAstar RRTConnect; do
      "$binary" --counts "$count" --repeat 1 --planner "$planner" --planner-seed "$run" ${EXTRA:-} | tail -n +2
    done
  done
done | tee "$out"
python3 - "$out" <<'PY'
import statistics, sys
rows = [line.split("\t") for line in open(sys.argv[1]) if line.strip()]
times = {}
for count, planner, _, _, solved, solve_s, *_ in rows:
    times.setdefault((planner, int(count)), []).append(float(solve_s) if solved == "1" else float("inf"))
print(f"{'planner':<12} {'far boxes':>9} {'median solve ms':>16} {'vs none':>8} {'runs':>5}")
for planner in ("BurARAstar", "RRTConnect"):
    base = statistics.median(times.get((planner, 0), [float("nan")]))
    for (p, count), values in sorted(times.items()):
        if p == planner:
            median = statistics.median(values)
            print(f"{planner:<12} {count:>9} {1e3 * median:>16.1f} {median / base:>7.2f}x {len(values):>5}")
PY
rm -f "$out"
