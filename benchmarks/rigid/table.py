#!/usr/bin/python3
"""Writes the results table of benchmarks/rigid/README.md from the JSON
summaries of `qmp bench` (benchmarks/rigid/results/<problem>.json).

    table.py RESULTS_DIR README COMMAND

The table replaces everything between the markers <!-- table --> and
<!-- /table --> in README (appended if missing)."""
import datetime
import glob
import json
import os
import sys

PLANNERS = ["qmp", "prm", "rrtconnect", "kpiece", "est", "qrrt"]


def cell(p):
    if p is None:
        return "-"
    text = "%d/%d" % (p["solved"], p["runs"])
    if p["solved"] > 0:
        text += ", %.3g s" % p["median_time"]
    if p.get("uncertified"):
        text += " (%d uncertified)" % p["uncertified"]
    if p.get("certify_retries"):
        text += " (%d retries)" % p["certify_retries"]
    return text


def main():
    results, readme, command = sys.argv[1], sys.argv[2], sys.argv[3]
    rows = []
    for path in sorted(glob.glob(os.path.join(results, "*.json"))):
        with open(path) as f:
            data = json.load(f)
        by_name = {p["name"]: p for p in data["planners"]}
        name = os.path.splitext(os.path.basename(path))[0]
        rows.append("| %s | %s |" % (name, " | ".join(cell(by_name.get(n)) for n in PLANNERS)))
    table = [
        "<!-- table -->",
        "Solved runs / runs (certified paths only), and the median time over all runs, an",
        "unsolved run counting as the time limit (shown where at least one run solved).",
        "",
        "Command: `%s`, %s." % (command, datetime.date.today().isoformat()),
        "",
        "| problem | " + " | ".join(PLANNERS) + " |",
        "|---|" + "---|" * len(PLANNERS),
    ] + rows + ["<!-- /table -->"]
    text = open(readme).read() if os.path.exists(readme) else ""
    start, end = text.find("<!-- table -->"), text.find("<!-- /table -->")
    block = "\n".join(table)
    if start >= 0 and end > start:
        text = text[:start] + block + text[end + len("<!-- /table -->"):]
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    with open(readme, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
