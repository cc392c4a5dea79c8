#!/usr/bin/python3
"""qmp.plan(threads=2) against threads=1 on the paper problems.

For seeds 1..SEEDS, plans each problem with one planner and with two raced
planners (seeds s and s+1 on two copies of the problem) and prints the
median and 90th percentile of the call's wall time (for threads=2 it
includes building the second copy), of the winner's planner time, and the
process CPU time per mode. A benchmark, not a test; on a loaded machine with
few cores the wall times say little, the CPU times more.

  PYTHONPATH=build/python /usr/bin/python3 scripts/bench-race.py [SEEDS] [LIMIT]
"""
import statistics
import sys
import time

import qmp

PROBLEMS = ["benchmarks/double_l/double_l.yaml", "benchmarks/snake/snake.yaml",
            "benchmarks/kuka/kuka.yaml", "benchmarks/baxter/baxter_primitive.yaml"]


def p90(values):
    values = sorted(values)
    return values[min(len(values) - 1, int(round(0.9 * (len(values) - 1))))]


def main():
    seeds = int(sys.argv[1]) if len(sys.argv) > 1 else 10
    limit = float(sys.argv[2]) if len(sys.argv) > 2 else 10.0
    print("| problem | threads | wall median s | wall p90 s | planner median s | solved | "
          "CPU s | racer 1 won |")
    print("|---|---|---|---|---|---|---|---|")
    for path in PROBLEMS:
        problem = qmp.load(path)
        for threads in (1, 2):
            walls, times, solved, wins = [], [], 0, 0
            cpu = time.process_time()
            for seed in range(1, seeds + 1):
                start = time.perf_counter()
                result = qmp.plan(problem, seed=seed, time_limit=limit, threads=threads)
                walls.append(time.perf_counter() - start)
                times.append(result.time)
                solved += result.solved
                wins += result.winner == 1
            cpu = time.process_time() - cpu
            print(f"| {problem.name} | {threads} | {statistics.median(walls):.3f} | "
                  f"{p90(walls):.3f} | {statistics.median(times):.3f} | {solved}/{seeds} | "
                  f"{cpu:.1f} | {wins if threads > 1 else '-'} |", flush=True)


if __name__ == "__main__":
    main()
