#!/usr/bin/env python3
"""Plans the default example, the double L through a hole in a wall, with QMP.

Run from the repository root after building (`cmake --build build`):

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_double_l.py
"""
import pathlib
import sys

import qmp

example = pathlib.Path(__file__).resolve().parents[1] / "double_l.yaml"
problem = qmp.load(str(example))
for level in problem.levels:
    print(f"level {level.name}: {level.kind}, {level.space}, dimension {level.dimension}")

result = qmp.plan(problem, time_limit=10, seed=1)
print(f"{result.status} in {result.time:.3f} s, reason: {result.reason or '-'}")
if result.length is not None:
    print(f"path: {result.path.shape[0]} waypoints, length {result.length:.3f} "
          f"(raw {result.raw_length:.3f}), certified at {result.certificate_resolution} m")
    print("coordinates:", ", ".join(problem.coordinate_names))
    print("first waypoint:", result.path[0])
sys.exit(0 if result.solved else 1)
