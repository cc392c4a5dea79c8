# A rod 1.6 long through a closed corridor 0.8 wide and 0.8 high with a
# right-angle bend: it turns the corner tilted.
# The same problem as problem.cfg (written by scripts/make_rigid_suite.py).
name: rod_corridor
robot:
  urdf: robot.urdf
  base: floating
  bounds: {min: [-2.8, -0.4, 0.0], max: [0.4, 2.8, 0.8]}
levels: auto
world:
  - mesh: world.stl
    name: world
start:
  base: {xyz: [-2.0, 0.0, 0.4], rpy: [0.0, 0.0, 0.0]}
goal:
  base: {xyz: [0.0, 2.2, 0.4], rpy: [0.0, 0.0, 1.570796327]}
planner:
  name: qmp
  time_limit: 60
benchmark:
  time_limit: 60
  run_count: 10
  planners: [qmp, prm, rrtconnect, kpiece, est, qrrt]
