#!/usr/bin/python3
"""Several queries on one planner against a new planner per query.

For each problem: four queries (the file's start and goal, reversed, and two
pairs of states along a path planned with seed 1 to the goal and the start),
planned with qmp.plan_queries once with one planner (QMP keeps its roadmaps)
and once with a fresh planner per query, for several seeds. Prints the
median planner time of query 1 and of queries 2..4 in each mode, and the
process CPU time of each mode. A benchmark, not a test.

  PYTHONPATH=build/python /usr/bin/python3 scripts/bench-queries.py [SEEDS] [LIMIT]
"""
import statistics
import sys
import time

import qmp

PROBLEMS = ["benchmarks/double_l/double_l.yaml", "benchmarks/snake/snake.yaml",
            "benchmarks/kuka/kuka.yaml", "benchmarks/baxter/baxter_primitive.yaml"]


def queries_of(problem, limit):
    first = qmp.plan(problem, seed=1, time_limit=limit, simplify=False)
    if not first.solved:
        raise SystemExit(f"{problem.name}: no path with seed 1 ({first.reason})")
    raw = first.raw_path.tolist()
    a, b = raw[len(raw) // 3], raw[2 * len(raw) // 3]
    return [(problem.start, problem.goal), (problem.goal, problem.start),
            (a, problem.goal), (b, problem.start)]


def main():
    seeds = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    limit = float(sys.argv[2]) if len(sys.argv) > 2 else 30.0
    print(f"| problem | mode | query 1 median s | queries 2-4 median s | solved | CPU s |")
    print("|---|---|---|---|---|---|")
    for path in PROBLEMS:
        problem = qmp.load(path)
        queries = queries_of(problem, limit)
        for fresh in (False, True):
            first, later, solved, total = [], [], 0, 0
            cpu = time.process_time()
            for seed in range(1, seeds + 1):
                results = qmp.plan_queries(problem, queries, seed=seed, time_limit=limit,
                                           fresh_planner=fresh)
                first.append(results[0].time)
                later += [r.time for r in results[1:]]
                solved += sum(r.solved for r in results)
                total += len(results)
            cpu = time.process_time() - cpu
            mode = "fresh planner" if fresh else "one planner"
            print(f"| {problem.name} | {mode} | {statistics.median(first):.3f} | "
                  f"{statistics.median(later):.3f} | {solved}/{total} | {cpu:.1f} |", flush=True)


if __name__ == "__main__":
    main()
