#!/usr/bin/python3
"""Writes DIR/report.md and DIR/plots/*.png from DIR/results.db, the ompl_benchmark_statistics database that
`burstar bench` fills.

Per scenario (the experiment name, e.g. 2DoF_EASY) and primitive length (the experiment parameter
primitive_length_deg, else the planner's primitive_length setting): medians over runs of t_init, n_init,
t_final, n_final and c for fixed primitives (LatticeARAstar) and burs (BurARAstar) beside the paper's figures
(configs/benchmarks/paper/reference/), the sampling-based planners on the same problem, and the solution
re-checks. Plots in the manner of the paper's Fig. 3 and the anytime history from the progress table.

usage: /usr/bin/python3 bench/report.py DIR
"""

import csv
import datetime
import math
import os
import platform
import re
import sqlite3
import statistics
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

SCRIPT_DIR = Path(__file__).resolve().parent
SOURCE_DIR = SCRIPT_DIR.parent
# Installed, the paper's figures sit beside this script (PREFIX/share/burstar/reference); in the source tree they
# are configs/benchmarks/paper/reference.
REFERENCE_DIR = next((d for d in (SCRIPT_DIR / "reference",
                                   SOURCE_DIR / "configs" / "benchmarks" / "paper" / "reference") if d.is_dir()),
                     SCRIPT_DIR / "reference")
DIFFICULTY_ORDER = {"EASY": 0, "MEDIUM": 1, "HARD": 2}
KIND_LABEL = {"fixed": "fixed primitives (LatticeARAstar)", "burs": "burs (BurARAstar)"}


# ----------------------------------------------------------------------------------------------------------
# Reading the database


def columns(cursor, table):
    cursor.execute("PRAGMA table_info(%s)" % table)
    return [row[1] for row in cursor.fetchall()]


def parse_settings(settings):
    """plannerConfigs.settings holds the planner's common properties as 'name = value' lines joined by ';'."""
    values = {}
    for item in (settings or "").split(";"):
        item = item.strip()
        if " = " in item:
            name, value = item.split(" = ", 1)
            values[name.strip()] = value.strip()
    return values


def planner_kind(settings):
    """Burs need d_crit; both ARA* planners have primitive_length; anything else is a baseline planner. The
    settings decide rather than the name, which a config may change with X.name."""
    if "d_crit" in settings:
        return "burs"
    if "primitive_length" in settings:
        return "fixed"
    return "other"


def read_runs(database):
    connection = sqlite3.connect(database)
    cursor = connection.cursor()
    experiment_columns = columns(cursor, "experiments")
    wanted = ["id", "name", "date", "hostname", "cpuinfo", "setup", "timelimit", "runcount", "version",
              "dof", "primitive_length_deg"]
    present = [c for c in wanted if c in experiment_columns]
    cursor.execute("SELECT %s FROM experiments" % ",".join(present))
    experiments = {}
    for row in cursor.fetchall():
        record = dict(zip(present, row))
        experiments[record["id"]] = record

    cursor.execute("SELECT id, name, settings FROM plannerConfigs")
    planners = {}
    for pid, name, settings in cursor.fetchall():
        parsed = parse_settings(settings)
        planners[pid] = {"name": re.sub(r"^(geometric|control)_", "", name), "settings": parsed,
                         "kind": planner_kind(parsed)}

    run_columns = columns(cursor, "runs")
    wanted = ["id", "experimentid", "plannerid", "time", "solved", "status", "correct_solution",
              "correct_solution_strict", "simplified_correct_solution_strict", "solution_length",
              "simplified_solution_length", "first_solution_time", "first_solution_expansions",
              "final_expansions", "final_epsilon", "memory", "run_index"]
    present = [c for c in wanted if c in run_columns]
    cursor.execute("SELECT %s FROM runs" % ",".join(present))
    runs = []
    for row in cursor.fetchall():
        record = {c: None for c in wanted}
        record.update(zip(present, row))
        runs.append(record)

    progress = defaultdict(list)
    progress_columns = columns(cursor, "progress")
    if {"best_cost", "epsilon"} <= set(progress_columns):
        cursor.execute("SELECT runid, time, best_cost, epsilon FROM progress ORDER BY runid, time")
        for runid, time, cost, epsilon in cursor.fetchall():
            progress[runid].append((time, cost, epsilon))
    connection.close()
    return experiments, planners, runs, progress


def primitive_length(experiment, planner):
    """Degrees, rounded so that runs of one length group together."""
    value = experiment.get("primitive_length_deg")
    if value is None and "primitive_length" in planner["settings"]:
        value = math.degrees(float(planner["settings"]["primitive_length"]))
    return None if value is None else round(float(value), 2)


def scenario_key(name, dof):
    difficulty = name.rsplit("_", 1)[-1].upper()
    return (dof if dof is not None else 0, DIFFICULTY_ORDER.get(difficulty, 9), name)


# ----------------------------------------------------------------------------------------------------------
# The paper's figures


def read_reference():
    """{(scenario, m_prim): {kind: {metric: value}}} with times in seconds, from the two reference files."""
    reference = defaultdict(dict)
    kinds = {"fixed": "fixed", "bur": "burs"}
    path = REFERENCE_DIR / "paper_tables_2dof.csv"
    if path.exists():
        with open(path) as f:
            for row in csv.DictReader(f):
                reference[(row["scenario"], float(row["m_prim_deg"]))][kinds[row["planner"]]] = {
                    "t_init": float(row["t_init_ms"]) / 1000.0, "n_init": float(row["n_init"]),
                    "t_final": float(row["t_final_ms"]) / 1000.0, "n_final": float(row["n_final"]),
                    "c": float(row["c"]), "solved": None, "source": "paper, Tables I-III (means)"}
    path = REFERENCE_DIR / "authors_summary_7dof.csv"
    if path.exists():
        with open(path) as f:
            for row in csv.DictReader(f):
                solved = int(row["solved_runs"])
                # Without a solution the authors' files hold the time limit and the expansions at the end.
                value = (lambda key: float(row[key]) if solved and row[key] else None)
                reference[(row["scenario"], float(row["m_prim_deg"]))][kinds[row["planner"]]] = {
                    "t_init": value("t_init_s_median"), "n_init": value("n_init_median"),
                    "t_final": value("t_final_s_median"), "n_final": value("n_final_median"),
                    "c": value("c_median"), "solved": (solved, int(row["runs"])),
                    "source": "authors' result files (medians)"}
    return reference


# ----------------------------------------------------------------------------------------------------------
# Statistics


def median(values):
    values = [v for v in values if v is not None and not (isinstance(v, float) and math.isnan(v))]
    return statistics.median(values) if values else None


def summarize(runs):
    """Medians over runs for the paper's metrics. t_init/n_init over runs with a first solution; t_final,
    n_final and c over runs with a solution (t_final = the run's time: the planner stops when epsilon reaches
    1 or its repair time is up)."""
    solved = [r for r in runs if r["first_solution_time"] is not None or r["solved"]]
    finished = [r for r in solved if r["final_epsilon"] is not None and r["final_epsilon"] <= 1.0 + 1e-9]
    return {
        "runs": len(runs),
        "solved": len(solved),
        "finished": len(finished),
        "t_init": median([r["first_solution_time"] for r in solved]),
        "n_init": median([r["first_solution_expansions"] for r in solved]),
        "t_final": median([r["time"] for r in solved]),
        "n_final": median([r["final_expansions"] for r in solved]),
        "epsilon": median([r["final_epsilon"] for r in solved]),
        "c": median([r["solution_length"] for r in solved]),
    }


def fmt(value, kind):
    if value is None:
        return "—"
    if kind == "count":
        return "%d" % round(value)
    if kind == "ms":
        return "%.2f" % (value * 1000.0)
    if kind == "s":
        return "%.3g" % value
    if kind == "length":
        return "%.2f" % value
    if kind == "epsilon":
        return "%.3g" % value
    return str(value)


def pair(a, b, kind):
    return "%s / %s" % (fmt(a, kind), fmt(b, kind))


# ----------------------------------------------------------------------------------------------------------
# The machine and the code


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.lower().startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def lscpu_field(text, field):
    for line in (text or "").splitlines():
        if line.startswith(field + ":"):
            return line.split(":", 1)[1].strip()
    return None


def git_commit():
    # `burstar bench` and `burstar report` pass the commit they were built from.
    if os.environ.get("BURSTAR_COMMIT"):
        return os.environ["BURSTAR_COMMIT"]
    try:
        commit = subprocess.run(["git", "-C", str(SOURCE_DIR), "rev-parse", "HEAD"], capture_output=True,
                                text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(SOURCE_DIR), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        return commit + (" (with uncommitted changes)" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "none (not a git checkout, or no commit yet)"


# ----------------------------------------------------------------------------------------------------------
# Plots


def plot_scenarios(scenarios, reference, plot_dir):
    """Fig. 3 of the paper per scenario: first-solution expansions and time against primitive length, fixed
    against burs, ours solid and the paper's dashed. Returns {scenario: file name}."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("report.py: matplotlib is missing: no plots (apt-get install python3-matplotlib)",
              file=sys.stderr)
        return {}, None
    plot_dir.mkdir(parents=True, exist_ok=True)
    styles = {"fixed": ("tab:red", "o"), "burs": ("tab:blue", "s")}
    files = {}

    def draw(axes_pair, name, rows, unit):
        scale = 1000.0 if unit == "ms" else 1.0
        for kind in ("fixed", "burs"):
            color, marker = styles[kind]
            lengths = sorted(m for m in rows if rows[m].get(kind) and rows[m][kind]["n_init"] is not None)
            axes_pair[0].plot(lengths, [rows[m][kind]["n_init"] for m in lengths], color=color, marker=marker,
                              label="%s (ours)" % kind)
            axes_pair[1].plot(lengths, [rows[m][kind]["t_init"] * scale for m in lengths], color=color,
                              marker=marker, label="%s (ours)" % kind)
            ref = sorted(m for (s, m), entry in reference.items()
                         if s == name and entry.get(kind) and entry[kind]["n_init"] is not None)
            if ref:
                axes_pair[0].plot(ref, [reference[(name, m)][kind]["n_init"] for m in ref], color=color,
                                  linestyle="--", marker=marker, fillstyle="none", alpha=0.7,
                                  label="%s (paper)" % kind)
                axes_pair[1].plot(ref, [reference[(name, m)][kind]["t_init"] * scale for m in ref], color=color,
                                  linestyle="--", marker=marker, fillstyle="none", alpha=0.7,
                                  label="%s (paper)" % kind)
        axes_pair[0].set_title("%s – Expansions" % name)
        axes_pair[0].set_ylabel("n_init (median)")
        axes_pair[1].set_title("%s – Planning Time" % name)
        axes_pair[1].set_ylabel("t_init [%s] (median)" % unit)
        for axes in axes_pair:
            axes.set_xlabel("primitive length [deg]")
            axes.grid(True, alpha=0.3)
            if any(line.get_label() for line in axes.get_lines()):
                axes.legend(fontsize="small")
        # Expansions span orders of magnitude across lengths on 7-DoF.
        for axes in axes_pair:
            values = [y for line in axes.get_lines() for y in line.get_ydata() if y and y > 0]
            if values and max(values) / min(values) > 50:
                axes.set_yscale("log")

    for name, (dof, rows) in scenarios.items():
        unit = "ms" if dof is not None and dof <= 3 else "s"
        figure, axes_pair = plt.subplots(1, 2, figsize=(10, 4))
        draw(axes_pair, name, rows, unit)
        figure.tight_layout()
        file = "%s_fig3.png" % name
        figure.savefig(plot_dir / file, dpi=110)
        plt.close(figure)
        files[name] = file

    overview = None
    if scenarios:
        count = len(scenarios)
        columns_per_row = 4 if count > 1 else 2
        rows_needed = math.ceil(2 * count / columns_per_row)
        figure, grid = plt.subplots(rows_needed, columns_per_row, figsize=(4.2 * columns_per_row,
                                                                          3.4 * rows_needed), squeeze=False)
        flat = [axes for row in grid for axes in row]
        for i, (name, (dof, rows)) in enumerate(scenarios.items()):
            draw((flat[2 * i], flat[2 * i + 1]), name, rows, "ms" if dof is not None and dof <= 3 else "s")
        for axes in flat[2 * count:]:
            axes.axis("off")
        figure.tight_layout()
        overview = "fig3_all_scenarios.png"
        figure.savefig(plot_dir / overview, dpi=90)
        plt.close(figure)
    return files, overview


def plot_progress(name, series, plot_dir):
    """The anytime history from the progress table: median best cost and epsilon over the runs against time,
    one line per planner kind and primitive length. series: {(kind, m_prim): [[(t, cost, eps), ...], ...]}."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    usable = {key: runs for key, runs in series.items() if sum(len(r) for r in runs) >= 3}
    if not usable:
        return None
    figure, (cost_axes, epsilon_axes) = plt.subplots(1, 2, figsize=(10, 4))
    colors = {"fixed": "Reds", "burs": "Blues"}
    lengths = sorted({m for (_, m) in usable})
    for (kind, m), runs in sorted(usable.items()):
        shade = plt.get_cmap(colors[kind])(0.3 + 0.7 * (lengths.index(m) + 1) / len(lengths))
        end = max(s[-1][0] for s in runs if s)
        grid = [end * i / 60.0 for i in range(61)]
        costs, epsilons = [], []
        for t in grid:
            # Each run's last sample at or before t (a run that has ended keeps its final value); no solution
            # yet counts as an infinite cost, so the median line starts once half of the runs have one.
            at_t = [next((sample for sample in reversed(run) if sample[0] <= t), None) for run in runs if run]
            cost = median([s[1] if s and s[1] is not None else math.inf for s in at_t])
            costs.append(cost if cost is not None and math.isfinite(cost) else math.nan)
            epsilons.append(median([s[2] for s in at_t if s and s[2]]))
        label = "%s %g°" % (kind, m)
        cost_axes.plot(grid, costs, color=shade, label=label)
        epsilon_axes.plot(grid, epsilons, color=shade, label=label)
    cost_axes.set_ylabel("best cost (median over runs)")
    epsilon_axes.set_ylabel("epsilon (median over runs)")
    for axes in (cost_axes, epsilon_axes):
        axes.set_xlabel("time [s]")
        axes.grid(True, alpha=0.3)
    epsilon_axes.legend(fontsize="x-small", ncol=2)
    figure.suptitle("%s – anytime history (progress table)" % name)
    figure.tight_layout()
    file = "%s_progress.png" % name
    figure.savefig(plot_dir / file, dpi=100)
    plt.close(figure)
    return file


def head_to_head(names, checks, time_limit_of):
    """One table over the scenarios: per planner the median time to a first solution, the solved share and the
    median raw path length, and BurARAstar's median time over RRTConnect's. For the ARA* planners the time is
    their `first solution time`; for the others OMPL's `time` of solve(), a first-solution time when they stop
    there (`stop_at_first_solution`). OMPL's `time` includes joining the termination-condition thread of
    solve(ptc, 0.1), which checks the limits and then sleeps in 1 ms steps: a solve that outlasts its first check
    waits up to a millisecond more, whichever the planner (and a planner with progress properties also waits for
    OMPL's progress-sampling thread, about 0.1 ms idle, milliseconds under load); the last column gives
    BurARAstar's ratio on OMPL's `time` too. Runs without a solution count with the time limit, so failing cannot
    make a planner faster."""
    planner_names = sorted({p for name in names for p in checks[name]},
                           key=lambda p: ({"BurARAstar": 0, "RRTConnect": 1, "LatticeARAstar": 2}.get(p, 3), p))
    if not ("BurARAstar" in planner_names and "RRTConnect" in planner_names):
        return []
    lines = ["## Head to head", "",
             "Per scenario and planner: median time to the first solution [ms] over all runs (a run without a "
             "solution counts with the time limit; ARA* planners: their `first solution time`, others: OMPL's "
             "`time`, which is that with `stop_at_first_solution`), runs solved / runs, median raw path length "
             "(joint space, rad) of the solved runs. Last columns: BurARAstar's median over RRTConnect's, on "
             "its `first solution time` and on OMPL's `time` (which for any planner includes up to about 1 ms "
             "of waiting for OMPL's termination-condition thread, and for BurARAstar, not RRTConnect, its "
             "progress-sampling thread).", ""]
    lines.append("| scenario | %s | Bur / RRTConnect | same, OMPL time |" % " | ".join(planner_names))
    lines.append("|---|%s---:|---:|" % ("---:|" * len(planner_names)))

    def first_time(run, limit):
        if not run["solved"]:
            return limit
        value = run["first_solution_time"]
        return run["time"] if value is None else value

    for name in names:
        limit = time_limit_of(name)
        medians = {}
        cells = []
        for planner_name in planner_names:
            planner_runs = checks[name].get(planner_name, [])
            if not planner_runs:
                cells.append("—")
                continue
            solved = [r for r in planner_runs if r["solved"]]
            medians[planner_name] = median([first_time(r, limit) for r in planner_runs])
            cells.append("%s, %d/%d, %s" % (fmt(medians[planner_name], "ms"), len(solved), len(planner_runs),
                                            fmt(median([r["solution_length"] for r in solved]), "length")))
        bur, rrt = medians.get("BurARAstar"), medians.get("RRTConnect")
        bur_time = median([r["time"] if r["solved"] else limit for r in checks[name].get("BurARAstar", [])])
        ratio = "%.3g" % (bur / rrt) if bur is not None and rrt else "—"
        time_ratio = "%.3g" % (bur_time / rrt) if bur_time is not None and rrt else "—"
        lines.append("| %s | %s | %s | %s |" % (name, " | ".join(cells), ratio, time_ratio))
    lines.append("")
    return lines


# ----------------------------------------------------------------------------------------------------------
# The report


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    out_dir = Path(argv[1])
    database = out_dir / "results.db"
    if not database.exists():
        print("report.py: %s does not exist (run burstar bench first)" % database, file=sys.stderr)
        return 1
    experiments, planners, runs, progress = read_runs(str(database))
    reference = read_reference()

    # scenario -> m_prim -> kind -> [runs]; scenario -> baseline planner -> [runs]
    ara = defaultdict(lambda: defaultdict(lambda: defaultdict(list)))
    baselines = defaultdict(lambda: defaultdict(list))
    checks = defaultdict(lambda: defaultdict(list))
    history = defaultdict(lambda: defaultdict(list))
    dof_of = {}
    for run in runs:
        experiment = experiments.get(run["experimentid"])
        planner = planners.get(run["plannerid"])
        if experiment is None or planner is None:
            continue
        name = experiment["name"]
        dof_of[name] = experiment.get("dof")
        checks[name][planner["name"]].append(run)
        if planner["kind"] == "other":
            baselines[name][planner["name"]].append(run)
            continue
        m = primitive_length(experiment, planner)
        ara[name][m][planner["kind"]].append(run)
        if run["id"] in progress:
            # The samples stop when solve() returns; the run's own columns give the state it ended in.
            samples = list(progress[run["id"]])
            if run["time"] is not None:
                samples.append((run["time"], run["solution_length"], run["final_epsilon"]))
            history[name][(planner["kind"], m)].append(samples)

    names = sorted(set(ara) | set(baselines), key=lambda n: scenario_key(n, dof_of.get(n)))
    summaries = {}
    for name in names:
        rows = {}
        for m, kinds in ara[name].items():
            rows[m] = {kind: summarize(kind_runs) for kind, kind_runs in kinds.items()}
        summaries[name] = (dof_of.get(name), rows)

    plot_dir = out_dir / "plots"
    plot_files, overview = plot_scenarios({n: summaries[n] for n in names if summaries[n][1]}, reference,
                                          plot_dir)
    progress_files = {n: plot_progress(n, history[n], plot_dir) for n in names if history.get(n)}

    lines = []
    write = lines.append
    write("# burstar benchmark report")
    write("")
    write("Generated by `bench/report.py` from `%s` (%d experiments, %d runs)." % (
        database.name, len(experiments), len(runs)))
    write("")
    hosts = sorted({e.get("hostname") or "?" for e in experiments.values()})
    recorded_cpus = sorted({"%s, %s CPUs" % (lscpu_field(e.get("cpuinfo"), "Model name") or "?",
                                             lscpu_field(e.get("cpuinfo"), "CPU(s)") or "?")
                            for e in experiments.values()})
    commits = sorted({m.group(1).strip() for e in experiments.values()
                      for m in [re.search(r"^burstar commit: (.*)$", e.get("setup") or "", re.M)] if m})
    dates = sorted(e.get("date") or "" for e in experiments.values())
    write("| | |")
    write("|---|---|")
    write("| machine (this report) | %s, %d cores (`/proc/cpuinfo`), %s |" % (
        cpu_model(), os.cpu_count() or 0, platform.node()))
    write("| runs recorded on | %s: %s |" % (", ".join(hosts), "; ".join(recorded_cpus) or "?"))
    write("| burstar commit (runs) | %s |" % ("; ".join(commits) or "not recorded"))
    write("| burstar commit (report) | %s |" % git_commit())
    write("| runs dated | %s |" % ((dates[0] + " … " + dates[-1]) if dates else "?"))
    write("| report date | %s |" % datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z"))
    write("| OMPL | %s |" % ", ".join(sorted({e.get("version") or "?" for e in experiments.values()})))
    write("")
    write("Cells read *fixed / burs*: fixed primitives (LatticeARAstar) against burs (BurARAstar). Ours are "
          "medians over the runs; the paper's 2-DoF Tables I-III give means over 100 runs on an Intel Core "
          "i5-8250U (SMPL), the 7-DoF figures are medians of the authors' result files. Expansion counts and "
          "path lengths do not depend on the machine; times do, so compare times as ratios. "
          "t_init, n_init: time and expansions to the first solution (planner properties `first solution "
          "time`, `first solution expansions`); t_final: the run's time (the planner stops when epsilon "
          "reaches 1 or its repair time is up); n_final: expansions at the end; ε: the epsilon reached "
          "(1 = optimal on the lattice; the paper reports t_final and n_final only then); c: the raw "
          "solution's joint-space length; solved: runs with a solution / runs.")
    write("")
    if overview:
        write("![Fig. 3 overview](plots/%s)" % overview)
        write("")

    limits = defaultdict(float)
    for e in experiments.values():
        limits[e["name"]] = max(limits[e["name"]], float(e.get("timelimit") or 0.0))
    lines += head_to_head(names, checks, lambda n: limits[n])

    for name in names:
        dof, rows = summaries[name]
        unit = "ms" if dof is not None and dof <= 3 else "s"
        write("## %s%s" % (name, " (%d DoF)" % dof if dof else ""))
        write("")
        if rows:
            write("| m_prim [deg] | t_init [%s] | paper | n_init | paper | t_final [%s] | paper | n_final | "
                  "paper | ε | c | paper | solved |" % (unit, unit))
            write("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
            for m in sorted(k for k in rows if k is not None):
                ours = rows[m]
                f, b = ours.get("fixed", {}), ours.get("burs", {})
                ref = reference.get((name, float(m)), {})
                rf, rb = ref.get("fixed", {}), ref.get("burs", {})

                def cell(metric, kind, source_f, source_b):
                    if not source_f and not source_b:
                        return "—"
                    return pair(source_f.get(metric), source_b.get(metric), kind)

                solved = "%s / %s" % ("%d/%d" % (f["solved"], f["runs"]) if f else "—",
                                      "%d/%d" % (b["solved"], b["runs"]) if b else "—")
                write("| %g | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                    m, cell("t_init", unit, f, b), cell("t_init", unit, rf, rb),
                    cell("n_init", "count", f, b), cell("n_init", "count", rf, rb),
                    cell("t_final", unit, f, b), cell("t_final", unit, rf, rb),
                    cell("n_final", "count", f, b), cell("n_final", "count", rf, rb),
                    cell("epsilon", "epsilon", f, b), cell("c", "length", f, b), cell("c", "length", rf, rb),
                    solved))
            write("")
            unsolved = defaultdict(list)
            for (s, m), entry in reference.items():
                if s == name:
                    for kind, r in entry.items():
                        if r.get("solved") and r["solved"][0] == 0:
                            unsolved[m].append(kind)
            if unsolved:
                write("The authors' runs found no solution within the planning time at %s." % ", ".join(
                    "%g°%s" % (m, "" if len(kinds) == 2 else " (%s only)" % kinds[0])
                    for m, kinds in sorted(unsolved.items())))
                write("")
        if name in plot_files:
            write("![%s](plots/%s)" % (name, plot_files[name]))
            write("")
        # burstar bench draws OMPL.app's SE(2) problems from above (one extra BurARAstar run).
        if (plot_dir / ("%s_topview.svg" % name)).exists():
            write("![%s from above](plots/%s_topview.svg)" % (name, name))
            write("")
        if progress_files.get(name):
            write("![%s anytime history](plots/%s)" % (name, progress_files[name]))
            write("")

        if baselines.get(name):
            write("Baselines on the same problem (all primitive-length experiments of the scenario pooled):")
            write("")
            write("| planner | runs | success | median time [%s] | p95 time [%s] | median length | "
                  "median simplified length |" % (unit, unit))
            write("|---|---:|---:|---:|---:|---:|---:|")
            for planner_name, planner_runs in sorted(baselines[name].items()):
                solved = [r for r in planner_runs if r["solved"]]
                times = sorted(r["time"] for r in planner_runs if r["time"] is not None)
                p95 = times[min(len(times) - 1, int(math.ceil(0.95 * len(times))) - 1)] if times else None
                write("| %s | %d | %.0f%% | %s | %s | %s | %s |" % (
                    planner_name, len(planner_runs), 100.0 * len(solved) / max(1, len(planner_runs)),
                    fmt(median([r["time"] for r in planner_runs]), unit), fmt(p95, unit),
                    fmt(median([r["solution_length"] for r in solved]), "length"),
                    fmt(median([r["simplified_solution_length"] for r in solved]), "length")))
            write("")

        write("Solution re-checks by OMPL (`correct solution`: at the benchmark's edge resolution; `strict`: 4x "
              "finer; `simplified`: the path after OMPL's simplifier, whose shortcuts are checked at the edge "
              "resolution only):")
        write("")
        write("| planner | solved | correct | correct strict | simplified correct strict |")
        write("|---|---:|---:|---:|---:|")
        for planner_name, planner_runs in sorted(checks[name].items()):
            solved = [r for r in planner_runs if r["solved"]]

            def share(column):
                values = [r[column] for r in solved if r[column] is not None]
                return "%d/%d" % (sum(1 for v in values if v), len(values)) if values else "—"

            write("| %s | %d/%d | %s | %s | %s |" % (planner_name, len(solved), len(planner_runs),
                                                    share("correct_solution"), share("correct_solution_strict"),
                                                    share("simplified_correct_solution_strict")))
        write("")

    if not names:
        write("The database holds no runs yet.")
        write("")
    (out_dir / "report.md").write_text("\n".join(lines))
    print("report.py: wrote %s" % (out_dir / "report.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
