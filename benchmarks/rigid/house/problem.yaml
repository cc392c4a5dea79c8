# A house of four rooms (2 x 2 m, 1 m high) joined by three doors
# (0.6 x 0.75): a table-like body goes from the room at (1, -1) to
# the room at (1, 1), through the two other rooms.
# The same problem as problem.cfg (written by scripts/make_rigid_suite.py).
name: house
robot:
  urdf: robot.urdf
  base: floating
  bounds: {min: [-1.9, -1.9, 0.2], max: [1.9, 1.9, 0.8]}
levels: auto
world:
  - mesh: world.stl
    name: world
start:
  base: {xyz: [1.0, -1.0, 0.3], rpy: [0.0, 0.0, 0.0]}
goal:
  base: {xyz: [1.0, 1.0, 0.3], rpy: [0.0, 0.0, 0.0]}
planner:
  name: qmp
  time_limit: 60
benchmark:
  time_limit: 60
  run_count: 10
  planners: [qmp, prm, rrtconnect, kpiece, est, qrrt]
