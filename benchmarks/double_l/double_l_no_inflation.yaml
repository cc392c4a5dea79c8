# Experiment 1 of the QMP paper (Orthey, Escande, Yoshida 2018): the double
# L-shape (6 dof, SE(3)) through a square hole in a wall, after van den Berg
# and Overmars (2005). The hole is 1.554 m square, the shape's arms are
# 1.5 m long and 0.2 m thick, so it passes only turned along the hole's
# axis, one arm after the other: a narrow passage of the rotations.
#
# Levels, hand-chosen as in the paper: R^3 < SE(3).
#   1. a sphere of radius 0.1 m at the body's origin (inside box A, whose
#      cross-section is 0.2 m square), inflated by delta (1.2 by default),
#   2. the full rigid body.
# double_l_auto.yaml is the same problem with `levels: auto`.
# This file (double_l_no_inflation.yaml): the same with delta = 1, the
# ablation of heuristic (c), increasing clearance.
#
# Run: qmp bench benchmarks/double_l/double_l.yaml \
#        --planners qmp,prm,rrtconnect,est,kpiece,qrrt --runs 10 --time-limit 60
name: double-l-no-inflation
robot:
  urdf: double_l.urdf
  base: floating
  bounds: {min: [-8, -8, -4], max: [8, 8, 4]}
levels:
  - sphere: {radius: 0.1}
    delta: 1.0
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
  base: {xyz: [3, 0, 0], rpy: [0, 0, 0]}
goal:
  base: {xyz: [-3, -1, 0.45], rpy: [0, 0, 1.5707963267948966]}
planner:
  name: qmp
  time_limit: 60
  seed: 1
benchmark:
  time_limit: 60
  run_count: 10
  planners: [qmp, prm, rrtconnect, est, kpiece, qrrt]
