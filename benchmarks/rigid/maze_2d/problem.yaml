# A 2-D maze (SE(2)): an L-shaped body (0.7 x 0.48) through a
# serpentine of five corridors 0.9 wide, gaps 0.9 at alternate ends.
# The same problem as problem.cfg (written by scripts/make_rigid_suite.py).
name: maze_2d
robot:
  urdf: robot.urdf
  base: planar
  bounds: {min: [-2.4, -2.4], max: [2.4, 2.4]}
levels: auto
world:
  - mesh: world.stl
    name: world
start:
  base: {x: -1.8, y: -2.0, theta: 0.0}
goal:
  base: {x: 1.8, y: 2.0, theta: 3.141592654}
planner:
  name: qmp
  time_limit: 60
benchmark:
  time_limit: 60
  run_count: 10
  planners: [qmp, prm, rrtconnect, kpiece, est, qrrt]
