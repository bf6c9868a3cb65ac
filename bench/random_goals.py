#!/usr/bin/env python3
"""Problems the repository does not hold: the Panda's ready pose to random goals in MotionBenchMaker's scenes.

For each scene named, makes --count goals and writes a MoveIt request for each; problem k uses the scene's
sceneNNNN.yaml with NNNN = 1 + k mod 3 (the three held in configs/scenarios/mbm_panda/<scene>/). Goals:
  uniform  drawn uniformly in the Panda's joint limits until `burstar check` calls one valid with a clearance
           below --max-clearance (near obstacles, most of them outside cages and shelves);
  near     the goal of the scene's own requestNNNN.yaml moved by up to --spread rad on every joint (uniformly,
           kept within the limits) until `burstar check` calls it valid: grasps deep in the cage or the shelf,
           like MotionBenchMaker's own problems.
Each problem is planned with BurARAstar (its defaults, repair_time 0: stop at the first solution, plus any
--bur-set) and with RRTConnect through `burstar plan`, --runs runs each (default 1), the two interleaved (their
order alternates from run to run). Prints one line per problem and the figures of issue 15: runs solved, the
per-problem ratio of first-solution times (BurARAstar over RRTConnect; median, 95th percentile, geometric mean,
over the problems both solved), and on how many of those BurARAstar's raw path is the shorter one. With several
runs a problem's time is the median over its runs (a run without a solution counts as --time), a planner has
solved it when at least half its runs did, and its raw path is the median over the runs that solved it:
RRTConnect's first-solution time on one problem varies several-fold from run to run, and one run per problem
moves the median ratio by tenths between series. Deterministic problems for a given --seed; with one run the
planners' own seeds stay at their defaults, with several BurARAstar's seed is the run number (as in race.py). With --warmup N,
each plan first solves its problem N times untimed (`burstar plan --warmup`), so that the timed run is warm, as in
a long-running application or OMPL's Benchmark, instead of a fresh process's first solve.

usage: bench/random_goals.py [--burstar build/burstar] [--scenes a,b,...] [--count N] [--seed S]
                             [--goals uniform|near] [--spread R] [--max-clearance M] [--time T] [--runs N]
                             [--bur-set KEY=VALUE ...] [--warmup N] [--out DIR] [--json FILE]
--json writes one object per problem: scene, scene_file, request, and per planner the list of its runs' JSON.
"""

import argparse
import json
import math
import random
import re
import statistics
import subprocess
import sys
from pathlib import Path

SOURCE_DIR = Path(__file__).resolve().parent.parent
CONFIGS = SOURCE_DIR / "configs"
URDF = CONFIGS / "robots" / "panda" / "panda_spherized.urdf"
SRDF = CONFIGS / "robots" / "panda" / "panda.srdf"
# panda_spherized.urdf's limits of panda_joint1..7, and MotionBenchMaker's start (the "ready" pose).
LIMITS = [(-2.8973, 2.8973), (-1.7628, 1.7628), (-2.8973, 2.8973), (-3.0718, -0.0698), (-2.8973, 2.8973),
          (-0.0175, 3.7525), (-2.8973, 2.8973)]
READY = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
SCENES = ("bookshelf_small_panda,bookshelf_tall_panda,bookshelf_thin_panda,box_panda,cage_panda,"
          "table_pick_panda,table_under_pick_panda")
PLANNERS = ("BurARAstar", "RRTConnect")


def run_json(command):
    done = subprocess.run([str(c) for c in command], capture_output=True, text=True)
    try:
        return json.loads(done.stdout)
    except json.JSONDecodeError:
        sys.exit("random_goals: %s gave no JSON (exit %d): %s" % (command[1], done.returncode, done.stderr.strip()))


def check(args, scene, q):
    return run_json([args.burstar, "check", "--robot", URDF, "--srdf", SRDF, "--scene", scene, "--state",
                     ",".join("%.6f" % v for v in q)])


def request_goal(path):
    """The joint goal of a MotionBenchMaker request, in panda_joint1..7 order (keys in any order per item)."""
    text = path.read_text()
    block = text[text.index("joint_constraints:"):] if "joint_constraints:" in text else ""
    goal = {}
    for item in re.split(r"\n\s*- ", block)[1:]:
        name = re.search(r"joint_name:\s*(panda_joint\d)\b", item)
        value = re.search(r"(?:^|\n)\s*position:\s*([-0-9.eE+]+)\s*(?:\n|$)", item)
        if name and value:
            goal[name.group(1)] = float(value.group(1))
    if len(goal) != 7:
        sys.exit("random_goals: %s: expected joint goal constraints of panda_joint1..7" % path)
    return [goal["panda_joint%d" % (i + 1)] for i in range(7)]


def sample_goal(args, rng, scene, around):
    for _ in range(100000):
        if around is None:
            q = [rng.uniform(low, high) for low, high in LIMITS]
        else:
            q = [min(max(v + rng.uniform(-args.spread, args.spread), low), high)
                 for v, (low, high) in zip(around, LIMITS)]
        d = check(args, scene, q)
        near_enough = around is not None or (d["clearance"] is not None and d["clearance"] < args.max_clearance)
        if d["valid"] and near_enough:
            return [float("%.6f" % v) for v in q]
    sys.exit("random_goals: no valid goal found in %s" % scene)


def request_yaml(goal):
    names = ["panda_joint%d" % (i + 1) for i in range(7)]
    constraints = "".join("      - joint_name: %s\n        position: %r\n" % (n, v) for n, v in zip(names, goal))
    return ("group_name: panda_arm\nallowed_planning_time: 10\nstart_state:\n  joint_state:\n"
            "    name: [%s]\n    position: [%s]\ngoal_constraints:\n  - joint_constraints:\n%s"
            % (", ".join(names), ", ".join(repr(v) for v in READY), constraints))


def percentile(values, p):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, max(0, math.ceil(p / 100.0 * len(ordered)) - 1))]


def outcome(runs, limit):
    """A planner's runs on one problem: whether it solved the problem (at least half its runs did), its median
    first-solution time (an unsolved run counted as the time limit) and its median raw path over the solved runs."""
    solved = [d for d in runs if d["solved"]]
    return {"solved": 2 * len(solved) >= len(runs) and bool(solved),
            "time": statistics.median(d["first_solution_time"] if d["solved"] else limit for d in runs),
            "path": statistics.median(d["path_length"] for d in solved) if solved else None}


def summary(problems, limit):
    lines = []
    for planner in PLANNERS:
        runs = [d for p in problems for d in p[planner]]
        solved = [d for d in runs if d["solved"]]
        line = "%s: %d of %d runs solved" % (planner, len(solved), len(runs))
        if solved:
            times = [d["first_solution_time"] for d in solved]
            line += ", median %.1f ms, slowest %.1f ms, median raw path %.2f rad" % (
                1e3 * statistics.median(times), 1e3 * max(times),
                statistics.median(d["path_length"] for d in solved))
        lines.append(line)
    outcomes = [{planner: outcome(p[planner], limit) for planner in PLANNERS} for p in problems]
    both = [o for o in outcomes if o["BurARAstar"]["solved"] and o["RRTConnect"]["solved"]]
    if both:
        ratios = [o["BurARAstar"]["time"] / max(o["RRTConnect"]["time"], 1e-9) for o in both]
        shorter = sum(o["BurARAstar"]["path"] < o["RRTConnect"]["path"] for o in both)
        lines.append("time ratio BurARAstar / RRTConnect over the %d problems both solved: median %.2f, p95 %.2f, "
                     "geometric mean %.2f, largest %.1f" % (
                         len(both), statistics.median(ratios), percentile(ratios, 95),
                         math.exp(statistics.mean(math.log(max(r, 1e-9)) for r in ratios)), max(ratios)))
        lines.append("BurARAstar's raw path shorter than RRTConnect's on %d of %d (%.1f%%)" % (
            shorter, len(both), 100.0 * shorter / len(both)))
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--burstar", default=str(SOURCE_DIR / "build" / "burstar"))
    parser.add_argument("--scenes", default=SCENES)
    parser.add_argument("--count", type=int, default=5, help="goals per scene")
    parser.add_argument("--seed", type=int, default=11)
    parser.add_argument("--goals", choices=("uniform", "near"), default="uniform")
    parser.add_argument("--spread", type=float, default=0.3, help="rad, for --goals near")
    parser.add_argument("--max-clearance", type=float, default=0.03, help="metres, for --goals uniform")
    parser.add_argument("--time", type=float, default=5.0, help="seconds per plan")
    parser.add_argument("--bur-set", action="append", default=[], help="another BurARAstar KEY=VALUE")
    parser.add_argument("--warmup", type=int, default=0, help="untimed solves before each timed one")
    parser.add_argument("--runs", type=int, default=1, help="runs per planner and problem")
    parser.add_argument("--out", default="results/random_goals", help="where the requests are written")
    parser.add_argument("--json", help="also write every run's JSON (without paths) to this file")
    args = parser.parse_args()
    if args.runs < 1:
        parser.error("--runs: expected a whole number >= 1, got %d" % args.runs)
    rng = random.Random(args.seed)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    settings = {"BurARAstar": ["--set", "repair_time=0"] + [a for s in args.bur_set for a in ("--set", s)],
                "RRTConnect": []}
    problems = []
    print("| scene | goal | BurARAstar: solved, time [ms], expansions, length "
          "| RRTConnect: solved, time [ms], length |")
    print("|---|---:|---|---|")
    for name in args.scenes.split(","):
        folder = CONFIGS / "scenarios" / "mbm_panda" / name
        for k in range(args.count):
            number = 1 + k % 3
            scene = folder / ("scene%04d.yaml" % number)
            around = request_goal(folder / ("request%04d.yaml" % number)) if args.goals == "near" else None
            request = out / ("%s_%02d.yaml" % (name, k))
            request.write_text(request_yaml(sample_goal(args, rng, scene, around)))
            problem = {"scene": name, "scene_file": str(scene), "request": str(request),
                       "BurARAstar": [], "RRTConnect": []}
            for run in range(args.runs):
                order = PLANNERS if (len(problems) + run) % 2 == 0 else tuple(reversed(PLANNERS))
                for planner in order:
                    seed = ["--set", "seed=%d" % (run + 1)] if planner == "BurARAstar" and args.runs > 1 else []
                    d = run_json([args.burstar, "plan", "--robot", URDF, "--srdf", SRDF, "--scene", scene,
                                  "--request", request, "--planner", planner, "--time", args.time, "--warmup",
                                  args.warmup] + settings[planner] + seed)
                    d.pop("path", None)
                    problem[planner].append(d)
            problems.append(problem)
            cells = []
            for planner in PLANNERS:
                runs = problem[planner]
                o = outcome(runs, args.time)
                solved = sum(d["solved"] for d in runs)
                if not solved:
                    cells.append("no")
                    continue
                cell = "yes" if args.runs == 1 else "%d/%d" % (solved, args.runs)
                cell += ", %.1f" % (1e3 * o["time"])
                if planner == "BurARAstar":
                    cell += ", %d" % statistics.median(d["first_solution_expansions"] for d in runs if d["solved"])
                cells.append(cell + ", %.2f" % o["path"])
            print("| %s | %d | %s | %s |" % (name, k, cells[0], cells[1]), flush=True)
    print()
    for line in summary(problems, args.time):
        print(line)
    if args.json:
        Path(args.json).write_text(json.dumps(problems, indent=1) + "\n")


if __name__ == "__main__":
    main()
