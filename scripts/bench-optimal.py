#!/usr/bin/env python3
"""The path cost of the optimizing planners against their time limit.

Runs QMP* (qmpstar), OMPL's PRM* (prmstar) and RRT* (rrtstar) on the
double L (examples/double_l.yaml) and the KUKA (benchmarks/kuka/kuka.yaml,
which needs ../shared/assets; --primitive takes the primitive KUKA) with
time limits of 1, 2, 5, 10 and 20 s, each with `qmp bench`, one run per
command (--shard r/RUNS), in the order time limit, run, planner, so that
the planners alternate under the same load. A run's seed depends on the
problem, the planner and the run index, not on the time limit: run r of a
planner draws the same random numbers at every limit.

Every planner plans for 0.9 of the limit and certifies its path in the
rest (qmp bench); a path that fails certification counts as unsolved. The
cost is the length of the planner's own path (no simplification).

Writes, into --out (default benchmarks/results/optimal/):
  runs.csv   one line per run: problem, planner, limit, run, seed, solved, cost,
             time (what the planner used), note (why a path was not certified)
  table.md   per problem, planner and limit: solved count, and the minimum,
             first quartile, median, third quartile and maximum cost of the
             solved runs

Usage: scripts/bench-optimal.py [--runs N] [--limits 1,2,5,10,20]
           [--planners qmpstar,prmstar,rrtstar] [--problems FILE,...]
           [--seed S] [--qmp PATH] [--out DIR] [--primitive]
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def quartiles(values):
    """min, q1, median, q3, max of a non-empty list (inclusive quartiles)."""
    v = sorted(values)
    if len(v) == 1:
        return v[0], v[0], v[0], v[0], v[0]
    q = statistics.quantiles(v, n=4, method="inclusive")
    return v[0], q[0], q[1], q[2], v[-1]


def run_one(args, problem, planner, limit, run, tmp):
    out = os.path.join(tmp, "run.json")
    cmd = [args.qmp, "bench", problem, "--planners", planner, "--runs", str(args.runs),
           "--shard", "%d/%d" % (run, args.runs), "--seed", str(args.seed),
           "--time-limit", str(limit), "--log", "", "--plot", "", "--json", out, "--quiet"]
    proc = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True)
    if proc.returncode not in (0, 1):
        sys.exit("bench-optimal: %s failed (%d): %s" % (" ".join(cmd), proc.returncode,
                                                        proc.stderr.strip()))
    with open(out) as f:
        summary = json.load(f)
    p = summary["planners"][0]
    solved = bool(p["solved_flags"][0])
    cost = p["lengths"][0] if solved else None
    return p["seeds"][0], solved, cost, p["times"][0], "; ".join(p["notes"])


def table(rows, problems, planners, limits):
    lines = []
    for problem in problems:
        lines.append("### %s\n" % problem)
        lines.append("| planner | limit [s] | solved | min | q1 | median | q3 | max |")
        lines.append("|---|---|---|---|---|---|---|---|")
        for planner in planners:
            for limit in limits:
                runs = [r for r in rows if r["problem"] == problem and r["planner"] == planner
                        and r["limit"] == limit]
                costs = [r["cost"] for r in runs if r["solved"]]
                cells = ["%.3f" % c for c in quartiles(costs)] if costs else ["-"] * 5
                lines.append("| %s | %g | %d/%d | %s |" % (planner, limit, len(costs), len(runs),
                                                          " | ".join(cells)))
        lines.append("")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--limits", default="1,2,5,10,20")
    ap.add_argument("--planners", default="qmpstar,prmstar,rrtstar")
    ap.add_argument("--problems", default=None)
    ap.add_argument("--primitive", action="store_true")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--qmp", default=os.path.join(ROOT, "build", "qmp"))
    ap.add_argument("--out", default=os.path.join(ROOT, "benchmarks", "results", "optimal"))
    args = ap.parse_args()
    if args.runs < 1:
        sys.exit("bench-optimal: --runs must be at least 1")
    limits = [float(x) for x in args.limits.split(",")]
    planners = args.planners.split(",")
    if args.problems:
        problems = args.problems.split(",")
    else:
        kuka = "benchmarks/kuka/kuka.yaml"
        if args.primitive or not os.path.isfile(
                os.path.join(ROOT, "..", "shared", "assets", "kuka_lwr", "kuka_lwr.urdf")):
            kuka = "benchmarks/kuka/kuka_primitive.yaml"
        problems = ["examples/double_l.yaml", kuka]
    if not os.access(args.qmp, os.X_OK):
        sys.exit("bench-optimal: no qmp executable at %s; build it first" % args.qmp)
    os.makedirs(args.out, exist_ok=True)

    rows = []
    started = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        for problem in problems:
            for limit in limits:
                for run in range(args.runs):
                    for planner in planners:
                        seed, solved, cost, seconds, note = run_one(args, problem, planner,
                                                                    limit, run, tmp)
                        rows.append({"problem": problem, "planner": planner, "limit": limit,
                                     "run": run, "seed": seed, "solved": solved, "cost": cost,
                                     "time": seconds, "note": note})
                        print("%s %s %gs run %d: %s %s" % (
                            problem, planner, limit, run,
                            "%.3f" % cost if solved else "unsolved", note),
                              file=sys.stderr, flush=True)
    with open(os.path.join(args.out, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["problem", "planner", "limit", "run", "seed", "solved", "cost", "time",
                    "note"])
        for r in rows:
            w.writerow([r["problem"], r["planner"], r["limit"], r["run"], r["seed"],
                        int(r["solved"]), "" if r["cost"] is None else "%.6f" % r["cost"],
                        "%.3f" % r["time"], r["note"]])
    text = table(rows, problems, planners, limits)
    with open(os.path.join(args.out, "table.md"), "w") as f:
        f.write(text + "\n")
    print(text)
    print("%.0f s in all" % (time.time() - started), file=sys.stderr)


if __name__ == "__main__":
    main()
