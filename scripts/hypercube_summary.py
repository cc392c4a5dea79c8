#!/usr/bin/env python3
"""Tables of the JSON files that scripts/bench-hypercube.sh writes.

    scripts/hypercube_summary.py DIR [DIR ...]

For each directory: per binary and N, the runs pooled over the repetitions
(solved, min, quartiles, p90, max of the solve times, in ms), then
least-squares fits of log(median) against log(N); and, if the directory has
instructions.tsv, the instructions per run and their fits. The paper's problems
(paper-*.json) get the same spread in seconds. Standard library only.
"""
import json
import math
import re
import statistics
import sys
from collections import defaultdict
from pathlib import Path


def spread(times):
    """min, q1, median, q3, p90 (nearest rank), max of a list."""
    t = sorted(times)
    q1, med, q3 = statistics.quantiles(t, n=4, method="inclusive") if len(t) > 1 else (t[0],) * 3
    p90 = t[min(len(t) - 1, math.ceil(0.9 * len(t)) - 1)]
    return t[0], q1, med, q3, p90, t[-1]


def slope(points):
    """Least-squares slope of log(y) against log(x)."""
    xs = [math.log(x) for x, _ in points]
    ys = [math.log(y) for _, y in points]
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def fits(medians, ranges=((10, 100), (10, 200), (100, 200))):
    out = []
    for lo, hi in ranges:
        pts = [(n, m) for n, m in sorted(medians.items()) if lo <= n <= hi and m > 0]
        out.append(f"{slope(pts):.2f}" if len(pts) >= 2 else "-")
    return out


def load(path):
    p = json.loads(path.read_text())["planners"][0]
    return p["times"], p["solved"], p["runs"], p.get("uncertified", 0)


def cube_tables(d):
    pooled = defaultdict(lambda: [[], 0, 0, 0])
    for f in d.glob("*.json"):
        m = re.fullmatch(r"(before|after|after-two)-(\d+)-r\d+", f.stem)
        if not m:
            continue
        times, solved, runs, uncert = load(f)
        cell = pooled[(m.group(1), int(m.group(2)))]
        cell[0] += times
        cell[1] += solved
        cell[2] += runs
        cell[3] += uncert
    if not pooled:
        return
    print(f"\n### {d}\n")
    print("| binary | N | solved | min | q1 | median | q3 | p90 | max | uncertified |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    medians = defaultdict(dict)
    for (which, n), (times, solved, runs, uncert) in sorted(pooled.items()):
        s = spread([1e3 * t for t in times])
        medians[which][n] = s[2]
        print(f"| {which} | {n} | {solved}/{runs} | " + " | ".join(f"{v:.2f}" for v in s) +
              f" | {uncert} |")
    print("\nFits of log(median) against log(N), slope = exponent of N:\n")
    print("| binary | N = 10..100 | N = 10..200 | N = 100..200 |")
    print("|---|---|---|---|")
    for which, med in sorted(medians.items()):
        print(f"| {which} | " + " | ".join(fits(med)) + " |")


def instruction_table(d):
    f = d / "instructions.tsv"
    if not f.exists():
        return
    rows = [line.split("\t") for line in f.read_text().splitlines()[1:] if line]
    per = defaultdict(dict)
    for tag, _problem, count in rows:
        m = re.fullmatch(r"(before|after|after-two)-(\d+)", tag)
        per[m.group(1)][int(m.group(2))] = int(count)
    print(f"\n### {f}\n")
    ns = sorted({n for v in per.values() for n in v})
    print("| binary | " + " | ".join(f"N = {n}" for n in ns) + " | fit 10..100 | 10..200 | 100..200 |")
    print("|---|" + "---|" * (len(ns) + 3))
    for which, v in sorted(per.items()):
        cells = [f"{v[n] / 1e6:.2f} M" if n in v else "-" for n in ns]
        print(f"| {which} | " + " | ".join(cells) + " | " + " | ".join(fits(v)) + " |")


def paper_table(d):
    pooled = defaultdict(lambda: [[], 0, 0])
    for f in d.glob("paper-*.json"):
        m = re.fullmatch(r"paper-(.+)-(before|after)-r\d+", f.stem)
        times, solved, runs, _ = load(f)
        cell = pooled[(m.group(1), m.group(2))]
        cell[0] += times
        cell[1] += solved
        cell[2] += runs
    if not pooled:
        return
    print(f"\n### {d} (paper problems, seconds)\n")
    print("| problem | binary | solved | min | q1 | median | q3 | p90 | max |")
    print("|---|---|---|---|---|---|---|---|---|")
    for (name, which), (times, solved, runs) in sorted(pooled.items()):
        print(f"| {name} | {which} | {solved}/{runs} | " +
              " | ".join(f"{v:.3f}" for v in spread(times)) + " |")


def main():
    if len(sys.argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    for arg in sys.argv[1:]:
        d = Path(arg)
        cube_tables(d)
        instruction_table(d)
        paper_table(d)
    return 0


if __name__ == "__main__":
    sys.exit(main())
