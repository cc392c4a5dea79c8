# A ring threaded on a bent pole (standing on a base plate) is taken
# off the pole's free end, round the bend.
# The same problem as problem.cfg (written by scripts/make_rigid_suite.py).
name: ring_on_pole
robot:
  urdf: robot.urdf
  base: floating
  bounds: {min: [-1.2, -1.2, -0.9], max: [2.4, 1.2, 1.6]}
levels: auto
world:
  - mesh: world.stl
    name: world
start:
  base: {xyz: [0.0, 0.0, -0.5], rpy: [0.0, 0.0, 0.0]}
goal:
  base: {xyz: [1.9, 0.0, 1.2], rpy: [0.0, 0.0, 0.0]}
planner:
  name: qmp
  time_limit: 60
benchmark:
  time_limit: 60
  run_count: 10
  planners: [qmp, prm, rrtconnect, kpiece, est, qrrt]
