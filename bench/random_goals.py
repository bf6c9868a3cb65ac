#!/usr/bin/env python3
"""Problems the repository does not hold: the Panda's ready pose to random goals near obstacles.

For each MotionBenchMaker scene named, draws goals uniformly in the Panda's joint limits until `burstar check`
calls one valid with a clearance below --max-clearance, writes a MoveIt request for it, and plans it with
BurARAstar (its defaults, repair off) and RRTConnect through `burstar plan`. Prints one line per problem and the
medians. Deterministic for a given --seed (the planners' own seeds stay at their defaults).

usage: bench/random_goals.py [--burstar build/burstar] [--scenes a,b,...] [--count N] [--seed S]
                             [--max-clearance M] [--time T] [--out DIR]
"""

import argparse
import json
import random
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
SCENES = "bookshelf_tall_panda,bookshelf_thin_panda,cage_panda,table_under_pick_panda,box_panda,table_pick_panda"


def run_json(command):
    done = subprocess.run([str(c) for c in command], capture_output=True, text=True)
    try:
        return json.loads(done.stdout)
    except json.JSONDecodeError:
        sys.exit("random_goals: %s gave no JSON (exit %d): %s" % (command[1], done.returncode, done.stderr.strip()))


def sample_goal(args, rng, scene):
    for _ in range(100000):
        q = [rng.uniform(low, high) for low, high in LIMITS]
        d = run_json([args.burstar, "check", "--robot", URDF, "--srdf", SRDF, "--scene", scene, "--state",
                      ",".join("%.6f" % v for v in q)])
        if d["valid"] and d["clearance"] is not None and d["clearance"] < args.max_clearance:
            return [float("%.6f" % v) for v in q]
    sys.exit("random_goals: no valid goal with clearance below %g found in %s" % (args.max_clearance, scene))


def request_yaml(goal):
    names = ["panda_joint%d" % (i + 1) for i in range(7)]
    constraints = "".join("      - joint_name: %s\n        position: %r\n" % (n, v) for n, v in zip(names, goal))
    return ("group_name: panda_arm\nallowed_planning_time: 10\nstart_state:\n  joint_state:\n"
            "    name: [%s]\n    position: [%s]\ngoal_constraints:\n  - joint_constraints:\n%s"
            % (", ".join(names), ", ".join(repr(v) for v in READY), constraints))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--burstar", default=str(SOURCE_DIR / "build" / "burstar"))
    parser.add_argument("--scenes", default=SCENES)
    parser.add_argument("--count", type=int, default=5, help="goals per scene")
    parser.add_argument("--seed", type=int, default=11)
    parser.add_argument("--max-clearance", type=float, default=0.03, help="metres")
    parser.add_argument("--time", type=float, default=10.0, help="seconds per plan")
    parser.add_argument("--out", default="results/random_goals", help="where the requests are written")
    args = parser.parse_args()
    rng = random.Random(args.seed)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    results = {"BurARAstar": [], "RRTConnect": []}
    print("| scene | goal | BurARAstar: solved, time [ms], expansions, length | RRTConnect: solved, time [ms], length |")
    print("|---|---:|---|---|")
    for name in args.scenes.split(","):
        scene = CONFIGS / "scenarios" / "mbm_panda" / name / "scene0001.yaml"
        for k in range(args.count):
            request = out / ("%s_%02d.yaml" % (name, k))
            request.write_text(request_yaml(sample_goal(args, rng, scene)))
            cells = []
            for planner, extra in (("BurARAstar", ["--set", "repair_time=0"]), ("RRTConnect", [])):
                d = run_json([args.burstar, "plan", "--robot", URDF, "--srdf", SRDF, "--scene", scene, "--request",
                              request, "--planner", planner, "--time", args.time] + extra)
                results[planner].append(d)
                if not d["solved"]:
                    cells.append("no")
                elif planner == "BurARAstar":
                    cells.append("yes, %.1f, %d, %.2f" % (1e3 * d["first_solution_time"],
                                                          d["first_solution_expansions"], d["path_length"]))
                else:
                    cells.append("yes, %.1f, %.2f" % (1e3 * d["first_solution_time"], d["path_length"]))
            print("| %s | %d | %s | %s |" % (name, k, cells[0], cells[1]), flush=True)
    print()
    for planner, runs in results.items():
        solved = [d for d in runs if d["solved"]]
        line = "%s: %d of %d solved" % (planner, len(solved), len(runs))
        if solved:
            times = [d["first_solution_time"] for d in solved]
            line += ", median %.1f ms, slowest %.1f ms, median path %.2f rad" % (
                1e3 * statistics.median(times), 1e3 * max(times),
                statistics.median(d["path_length"] for d in solved))
        print(line)


if __name__ == "__main__":
    main()
