# Two interlocked curved tubes pulled apart: a C-shaped tube (a ring
# with a 26 degree gap, 0.125 clear) hooked through a closed ring of
# tube 0.1 thick comes off only through its gap.
# The same problem as problem.cfg (written by scripts/make_rigid_suite.py).
name: interlocked_tubes
robot:
  urdf: robot.urdf
  base: floating
  bounds: {min: [-2.2, -1.5, -1.5], max: [2.2, 1.5, 1.5]}
levels: auto
world:
  - mesh: world.stl
    name: world
start:
  base: {xyz: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
goal:
  base: {xyz: [1.6, 0.0, 0.8], rpy: [0.0, 0.0, 0.0]}
planner:
  name: qmp
  time_limit: 60
benchmark:
  time_limit: 60
  run_count: 10
  planners: [qmp, prm, rrtconnect, kpiece, est, qrrt]
