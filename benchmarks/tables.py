#!/usr/bin/env python3
"""Markdown tables from the JSON summaries that `qmp bench --json` writes.

Usage: benchmarks/tables.py FILE.json [FILE.json ...]

One table per file: for each planner, solved/runs, the median time (an
unsolved run counts at the time limit, as `qmp bench` records it), the
slowest run, the median path length over the solved runs, the runs that had
paths but none certified by the time limit and the certify-and-retry retries
(both "-" in summaries written before `qmp bench` retried).
"""
import json
import sys


def table(path):
    with open(path) as f:
        doc = json.load(f)
    lines = [
        f"{doc['problem']} ({doc['time_limit']:g} s limit, seed {doc['seed']}):",
        "",
        "| planner | solved | median time [s] | slowest [s] | median length | uncertified | retries |",
        "|---|---|---|---|---|---|---|",
    ]
    for p in doc["planners"]:
        length = p.get("median_path_length")
        retries = p.get("certify_retries")
        uncertified = p.get("uncertified") if retries is not None else None
        lines.append(
            f"| {p['name']} | {p['solved']}/{p['runs']} | {p['median_time']:.3f} | "
            f"{max(p['times']):.3f} | {'-' if length is None else f'{length:.2f}'} | "
            f"{'-' if uncertified is None else uncertified} | "
            f"{'-' if retries is None else retries} |")
    return "\n".join(lines)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("\n\n".join(table(p) for p in sys.argv[1:]))
