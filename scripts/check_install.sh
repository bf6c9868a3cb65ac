#!/usr/bin/env bash
# Checks burstar as an application sees it: installs an existing build (BUILD_DIR, default build) into a
# temporary prefix, builds examples/point_among_discs against the installed CMake package and runs it, builds
# examples/pkg_config/minimal.cpp with pkg-config against burstar.pc and runs it, and runs the installed
# burstar tool (plan, and a one-run bench with its report). Nothing outside the temporary directory is touched;
# it is removed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir=$PWD
build_dir=$(cd "${BUILD_DIR:-build}" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/burstar-install.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

step() { echo "check_install: $*"; }

step "cmake --install $build_dir --prefix $prefix"
cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log"
for expected in include/burstar/burstar.h bin/burstar; do
    [[ -e $prefix/$expected ]] || { echo "check_install: $expected was not installed" >&2; exit 1; }
done
config=$(find "$prefix" -name burstarConfig.cmake | head -n1)
pc=$(find "$prefix" -name burstar.pc | head -n1)
[[ -n $config && -n $pc ]] || { echo "check_install: burstarConfig.cmake or burstar.pc missing" >&2; exit 1; }
libdir=$(dirname "$(find "$prefix" -name 'libburstar.so' | head -n1)")

step "examples/point_among_discs against the CMake package"
cmake -S "$source_dir/examples/point_among_discs" -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_BUILD_TYPE=Release >"$work/example-configure.log" || { cat "$work/example-configure.log" >&2; exit 1; }
cmake --build "$work/example" -j"${JOBS:-2}" >"$work/example-build.log" || { cat "$work/example-build.log" >&2; exit 1; }
"$work/example/point_among_discs"

step "examples/pkg_config/minimal.cpp against burstar.pc"
flags=$(PKG_CONFIG_PATH=$(dirname "$pc") pkg-config --cflags --libs burstar)
# shellcheck disable=SC2086  # the flags are words
"${CXX:-c++}" -std=c++17 -O1 "$source_dir/examples/pkg_config/minimal.cpp" $flags -o "$work/minimal"
LD_LIBRARY_PATH=$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH} "$work/minimal"

step "the installed burstar tool"
"$prefix/bin/burstar" plan --robot configs/robots/planar_2dof/planar_2dof.urdf \
    --scene configs/scenarios/planar_2dof/scene0001.yaml --request configs/scenarios/planar_2dof/request0001.yaml \
    --planner BurARAstar --time 10 >"$work/plan.json"
grep -q '"solved": true' "$work/plan.json" || { cat "$work/plan.json" >&2; exit 1; }

step "the installed burstar bench and its report"
[[ -e $prefix/share/burstar/report.py && -e $prefix/share/burstar/reference/paper_tables_2dof.csv ]] ||
    { echo "check_install: share/burstar/report.py or its reference figures were not installed" >&2; exit 1; }
"$prefix/bin/burstar" bench configs/benchmarks/quick/2DoF_EASY_m08.cfg --runs 1 --out "$work/bench" >"$work/bench.out" 2>&1 ||
    { cat "$work/bench.out" >&2; exit 1; }
commit=$(sed -n 's/^burstar commit: //p' "$work/bench/2DoF_EASY_m08.log" | head -n1)
[[ -n $commit ]] && grep -qF "| burstar commit (report) | $commit |" "$work/bench/report.md" &&
    grep -q "paper" "$work/bench/report.md" ||
    { echo "check_install: the installed tool's report lacks its commit ($commit) or the paper's figures" >&2; exit 1; }
step "passed"
