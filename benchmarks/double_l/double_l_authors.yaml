# The double L problem as the QMP paper's authors set it up (their start
# and goal): the wall, the hole and the sphere level of double_l.yaml, the
# start at (3, 0, 0) turned rpy (0.3, 0.6, -2.0), the goal at
# (-3, -1, 0.45) turned rpy (0, -0.6, -0.8) (URDF roll-pitch-yaw, radians).
#
# Run: qmp bench benchmarks/double_l/double_l_authors.yaml \
#        --planners qmp,prm,rrtconnect,est,kpiece,qrrt --runs 10 --time-limit 60
# A brief run (--planners prm,rrtconnect,kpiece,est,qrrt,qmp --runs 3
# --time-limit 10 --seed 1, 2026-12-16, a 2-core machine shared with builds):
# qmp 3/3 (median 0.35 s), prm 1/3, kpiece 1/3, rrtconnect, est, qrrt 0/3.
name: double-l-authors
robot:
  urdf: double_l.urdf
  base: floating
  bounds: {min: [-8, -8, -4], max: [8, 8, 4]}
levels:
  - sphere: {radius: 0.1}
    name: sphere
  - full
# The wall fills x in [-0.2, 0], y in [-11, 13], z in [-12, 12], except a
# square hole at y in [0.231, 1.785], z in [-0.796, 0.758]: four boxes.
world:
  - name: wall-below-hole
    box: [0.2, 24, 11.204]
    pose: {xyz: [-0.1, 1, -6.398]}
  - name: wall-above-hole
    box: [0.2, 24, 11.242]
    pose: {xyz: [-0.1, 1, 6.379]}
  - name: wall-left-of-hole
    box: [0.2, 11.231, 1.554]
    pose: {xyz: [-0.1, -5.3845, -0.019]}
  - name: wall-right-of-hole
    box: [0.2, 11.215, 1.554]
    pose: {xyz: [-0.1, 7.3925, -0.019]}
start:
  base: {xyz: [3, 0, 0], rpy: [0.3, 0.6, -2.0]}
goal:
  base: {xyz: [-3, -1, 0.45], rpy: [0, -0.6, -0.8]}
planner:
  name: qmp
  time_limit: 60
  seed: 1
benchmark:
  time_limit: 60
  run_count: 10
  planners: [qmp, prm, rrtconnect, est, kpiece, qrrt]
