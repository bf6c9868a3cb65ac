#!/usr/bin/env bash
# The main job: installs what is missing, builds, runs the quick benchmark (the paper's study in small,
# configs/benchmarks/quick/, under 10 minutes on 2 cores) and says where its report is.
# OUT (default results/quick) and BUILD_DIR (default build) override the directories.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
build_dir=${BUILD_DIR:-build}
out=${OUT:-results/quick}
start=$(date +%s)
status=0
"$build_dir/burstar" bench configs/benchmarks/quick/*.cfg --out "$out" || status=$?
echo "run: quick benchmark finished in $(( $(date +%s) - start )) s (exit $status)"
if [[ -f $out/report.md ]]; then
  echo "run: report $out/report.md (plots in $out/plots/, database $out/results.db, logs $out/*.log)"
fi
exit "$status"
