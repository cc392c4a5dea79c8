# An L-shaped body (arms 0.6 and 0.4, 0.1 thick) escapes a closed cage
# (1.2 inside) through a square window 0.24 wide: long arm first.
# The same problem as problem.cfg (written by scripts/make_rigid_suite.py).
name: cage
robot:
  urdf: robot.urdf
  base: floating
  bounds: {min: [-0.7, -0.7, -0.7], max: [1.8, 0.7, 0.7]}
levels: auto
world:
  - mesh: world.stl
    name: world
start:
  base: {xyz: [-0.1, -0.1, 0.0], rpy: [0.0, 0.0, 0.0]}
goal:
  base: {xyz: [1.4, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
planner:
  name: qmp
  time_limit: 60
benchmark:
  time_limit: 60
  run_count: 10
  planners: [qmp, prm, rrtconnect, kpiece, est, qrrt]
