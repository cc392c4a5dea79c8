# Cubicles: six 2 x 3 m cubicles (partitions 1.2 high, 2 m ceiling);
# a body 0.7 x 0.4 x 0.6 flies from one corner cubicle to the far one,
# through openings or over the partitions.
# The same problem as problem.cfg (written by scripts/make_rigid_suite.py).
name: cubicles
robot:
  urdf: robot.urdf
  base: floating
  bounds: {min: [-2.9, -2.9, 0.2], max: [2.9, 2.9, 1.8]}
levels: auto
world:
  - mesh: world.stl
    name: world
start:
  base: {xyz: [-2.0, -1.5, 0.5], rpy: [0.0, 0.0, 0.0]}
goal:
  base: {xyz: [2.0, 1.5, 0.5], rpy: [0.0, 0.0, 1.0]}
planner:
  name: qmp
  time_limit: 60
benchmark:
  time_limit: 60
  run_count: 10
  planners: [qmp, prm, rrtconnect, kpiece, est, qrrt]
