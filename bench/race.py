#!/usr/bin/env python3
"""BurARAstar's first solution against RRTConnect's, through `burstar plan` (the same checker, the same motion
resolution), on the problems the repository holds: the paper's six planar scenarios and the 21 MotionBenchMaker
Panda problems.

Each problem is planned --runs times by each planner, the two interleaved (their order alternates run by run):
BurARAstar with its defaults and repair_time 0 (stop at the first solution; with the experience heuristic that
is the guide path) and seed = the run number, so that its runs differ as RRTConnect's do; RRTConnect with OMPL's
defaults. Prints per problem the medians of the first-solution time, of the guide time, of the counts (state
checks, distance queries) and of the raw path length, and the ratio of the median times.

With --warmup N, each plan first solves its problem N times untimed (`burstar plan --warmup`), so that the timed
run is warm, as in a long-running application or OMPL's Benchmark, instead of a fresh process's first solve.

With --configs, OMPL.app problem files instead (`burstar plan --config`), each planned within its own
[benchmark] time_limit, at most --time-cap seconds.

usage: bench/race.py [--burstar build/burstar] [--problems paper,mbm] [--runs N] [--time T]
                     [--configs FILE.cfg ...] [--time-cap S] [--bur-set KEY=VALUE ...] [--warmup N]
                     [--json FILE]
"""

import argparse
import json
import re
import statistics
import subprocess
import sys
from pathlib import Path

SOURCE_DIR = Path(__file__).resolve().parent.parent
CONFIGS = SOURCE_DIR / "configs"
MBM_SCENES = ("bookshelf_small_panda", "bookshelf_tall_panda", "bookshelf_thin_panda", "box_panda", "cage_panda",
              "table_pick_panda", "table_under_pick_panda")
PAPER_NAMES = ("EASY", "MEDIUM", "HARD")


def problems(kinds):
    found = []
    if "paper" in kinds:
        for dof in (2, 7):
            arm = "planar_%ddof" % dof
            for number, name in enumerate(PAPER_NAMES, 1):
                folder = CONFIGS / "scenarios" / arm
                found.append(("%dDoF_%s" % (dof, name), ["--robot", CONFIGS / "robots" / arm / (arm + ".urdf"),
                                                         "--scene", folder / ("scene%04d.yaml" % number),
                                                         "--request", folder / ("request%04d.yaml" % number)]))
    if "mbm" in kinds:
        for scene in MBM_SCENES:
            for number in (1, 2, 3):
                folder = CONFIGS / "scenarios" / "mbm_panda" / scene
                found.append(("%s %04d" % (scene, number),
                              ["--robot", CONFIGS / "robots" / "panda" / "panda_spherized.urdf",
                               "--srdf", CONFIGS / "robots" / "panda" / "panda.srdf",
                               "--scene", folder / ("scene%04d.yaml" % number),
                               "--request", folder / ("request%04d.yaml" % number)]))
    return found


def omplapp_problems(files, cap):
    """(name, plan arguments, seconds) of OMPL.app problem files: their own time limit, at most cap."""
    found = []
    for file in files:
        text = Path(file).read_text()
        limit = re.search(r"^\s*time_limit\s*=\s*([0-9.eE+-]+)", text, re.M)
        seconds = min(float(limit.group(1)), cap) if limit else cap
        found.append((Path(file).stem, ["--config", file], seconds))
    return found


def plan(args, problem, planner, extra, seconds):
    command = ([args.burstar, "plan"] + problem + ["--planner", planner, "--time", str(seconds),
                                                    "--warmup", str(args.warmup)] + extra)
    done = subprocess.run([str(c) for c in command], capture_output=True, text=True)
    try:
        d = json.loads(done.stdout)
    except json.JSONDecodeError:
        # A problem burstar refuses counts as unsolved, said on stderr; the race goes on.
        print("race: %s: burstar plan gave no JSON (exit %d): %s" % (planner, done.returncode,
                                                                     done.stderr.strip()), file=sys.stderr)
        return {"solved": False, "error": done.stderr.strip(), "first_solution_time": None, "guide_time": None,
                "state_checks": None, "distance_queries": None, "path_length": None}
    d.pop("path", None)
    return d


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--burstar", default=str(SOURCE_DIR / "build" / "burstar"))
    parser.add_argument("--problems", default="paper,mbm")
    parser.add_argument("--runs", type=int, default=21)
    parser.add_argument("--time", type=float, default=5.0, help="seconds per plan")
    parser.add_argument("--configs", nargs="+", default=[], help="OMPL.app problem files instead of --problems")
    parser.add_argument("--time-cap", type=float, default=60.0, help="at most this many seconds per --configs plan")
    parser.add_argument("--bur-set", action="append", default=[], help="another BurARAstar KEY=VALUE")
    parser.add_argument("--warmup", type=int, default=0, help="untimed solves before each timed one")
    parser.add_argument("--json", help="also write every run's JSON (without paths) to this file")
    args = parser.parse_args()
    kinds = args.problems.split(",")
    bur_extra = ["--set", "repair_time=0"] + [a for s in args.bur_set for a in ("--set", s)]
    everything = []
    print("| problem | BurARAstar solved | first solution [ms] | guide [ms] | checks | queries | raw path | "
          "RRTConnect solved | first solution [ms] | checks | raw path | time ratio |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    ratios = []
    chosen = (omplapp_problems(args.configs, args.time_cap) if args.configs else
              [(name, problem, args.time) for name, problem in problems(kinds)])
    for name, problem, seconds in chosen:
        runs = {"BurARAstar": [], "RRTConnect": []}
        for k in range(args.runs):
            order = ("BurARAstar", "RRTConnect") if k % 2 == 0 else ("RRTConnect", "BurARAstar")
            for planner in order:
                extra = bur_extra + ["--set", "seed=%d" % (k + 1)] if planner == "BurARAstar" else []
                runs[planner].append(plan(args, problem, planner, extra, seconds))
        everything.append({"problem": name, "runs": runs})
        b, r = runs["BurARAstar"], runs["RRTConnect"]
        bt = median([1e3 * d["first_solution_time"] for d in b if d["solved"]])
        rt = median([1e3 * d["first_solution_time"] for d in r if d["solved"]])
        ratio = bt / rt if bt is not None and rt else None
        if ratio is not None:
            ratios.append(ratio)
        cell = lambda v, f: "-" if v is None else f % v
        print("| %s | %d/%d | %s | %s | %s | %s | %s | %d/%d | %s | %s | %s | %s |" % (
            name, sum(d["solved"] for d in b), len(b), cell(bt, "%.2f"),
            cell(median([1e3 * d["guide_time"] for d in b if d.get("guide_time") is not None]), "%.2f"),
            cell(median([d["state_checks"] for d in b]), "%.0f"),
            cell(median([d["distance_queries"] for d in b]), "%.0f"),
            cell(median([d["path_length"] for d in b if d["solved"]]), "%.2f"),
            sum(d["solved"] for d in r), len(r), cell(rt, "%.2f"), cell(median([d["state_checks"] for d in r]), "%.0f"),
            cell(median([d["path_length"] for d in r if d["solved"]]), "%.2f"), cell(ratio, "%.2f")), flush=True)
    if ratios:
        print("\nratio of median first-solution times, BurARAstar / RRTConnect: median %.2f, largest %.2f, "
              "at most 1 on %d of %d" % (statistics.median(ratios), max(ratios), sum(x <= 1.0 for x in ratios),
                                         len(ratios)))
    if args.json:
        Path(args.json).write_text(json.dumps(everything, indent=1) + "\n")


if __name__ == "__main__":
    main()
