# A plate twisted a quarter turn along its length passes a slot
# 0.64 x 0.16 in a wall 0.1 thick, screwing (turning about its long
# axis as it goes).
# The same problem as problem.cfg (written by scripts/make_rigid_suite.py).
name: twisted_plate
robot:
  urdf: robot.urdf
  base: floating
  bounds: {min: [-2.0, -1.0, -1.0], max: [2.0, 1.0, 1.0]}
levels: auto
world:
  - mesh: world.stl
    name: world
start:
  base: {xyz: [1.2, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
goal:
  base: {xyz: [-1.2, 0.3, 0.2], rpy: [0.0, 0.0, 0.0]}
planner:
  name: qmp
  time_limit: 60
benchmark:
  time_limit: 60
  run_count: 10
  planners: [qmp, prm, rrtconnect, kpiece, est, qrrt]
