#!/usr/bin/env bash
# Builds and runs the micro-benchmarks (bench/micro/): forward kinematics, a state check, the whole-robot
# clearance query and its parts, an edge check, one BurARAstar and one LatticeARAstar expansion, on 7DoF_HARD
# and on the Panda in a bookshelf. Writes OUT/micro.json (Google Benchmark JSON), OUT/micro.txt (console),
# OUT/machine.txt (commit, CPU, load) and prints the issue's ratios from the JSON. Extra arguments go to the
# benchmark binary, e.g. --benchmark_filter=7DoF_HARD or --benchmark_repetitions=3.
# BUILD_DIR (default build) and OUT (default results/micro) override the directories.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
out=${OUT:-results/micro}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DBURSTAR_BUILD_BENCH=ON >/dev/null
cmake --build "$build_dir" --target burstar_micro -j"${JOBS:-2}"
mkdir -p "$out"
{
  commit=$(git rev-parse HEAD 2>/dev/null || echo unknown)
  if ! git diff --quiet HEAD 2>/dev/null; then commit="$commit (with uncommitted changes)"; fi
  echo "commit: $commit"
  lscpu | grep -E '^(Model name|CPU\(s\)):' || true
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$out/machine.txt"
"$build_dir/bench/burstar_micro" --benchmark_out="$out/micro.json" --benchmark_out_format=json "$@" |
  tee "$out/micro.txt"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/machine.txt"

# The ratios the speed targets are stated in, each from this one run (CPU time).
python3 - "$out/micro.json" <<'EOF'
import json, sys
runs = {b["name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("run_type") != "aggregate"}
def ns(name):
    b = runs.get(name)
    if not b:
        return None
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
    return b["cpu_time"] * scale
for scene in ("7DoF_HARD", "Panda_bookshelf"):
    clearance, ideal = ns(scene + "/Clearance"), ns(scene + "/IdealNarrowphase")
    cold = ns(scene + "/BurExpansionCold")
    reset = ns(scene + "/GraphReset") or 0.0
    search = runs.get(scene + "/BurSearch")
    per = search["us_per_expansion"] * 1e3 if search else None
    print(f"{scene}:")
    if clearance and ideal:
        print(f"  clearance query / ideal narrow phase      {clearance / ideal:6.2f}  ({clearance:.0f} ns / {ideal:.0f} ns)")
    if clearance and per:
        print(f"  BurARAstar expansion (search) / clearance {per / clearance:6.2f}  ({per:.0f} ns / {clearance:.0f} ns)")
    if clearance and cold:
        print(f"  cold expansion - reset / clearance        {(cold - reset) / clearance:6.2f}  ({cold - reset:.0f} ns)")
EOF
