# Experiment 2 of the QMP paper: a mechanical snake (10 dof, SE(3) x R^4,
# free-floating; snake.urdf: a head sphere and two cylinders, radius
# 0.12 m, joined by pairs of revolute joints z, y with limits +-pi/4)
# threads a series of offset holes.
#
# The world: three walls 0.1 m thick across the whole workspace (y, z in
# [-2.5, 2.5], beyond the base bounds plus the snake's length of 1.1 m, so
# there is no way around), each with one square hole of side 0.48 m (the
# snake is 0.24 m thick: 0.12 m of clearance on each side), each hole
# offset from the one before it:
#   wall 1 at x = 0.0, hole centre (y, z) = (0, 0)
#   wall 2 at x = 1.3, hole centre (0.4, 0)
#   wall 3 at x = 2.6, hole centre (0.4, 0.4)
# The walls are 1.3 m apart, a little more than the snake's length, so the
# head meets the next hole while the tail is still leaving the last one.
# The snake starts straight before wall 1 and ends straight beyond wall 3.
#
# Levels, hand-chosen as in the paper: R^3 < SE(3) < SE(3) x R^4.
#   1. a sphere in the head: the head's own, radius 0.12 m, at its
#      centre, inflated by delta (1.2 by default) to 0.144 m,
#   2. the head alone, SE(3): snake_head.urdf. The problem format cannot
#      write "the root link and no joint" as a joint subset (`joints` wants
#      at least one); `levels: auto` makes that level itself, see
#      snake_auto.yaml,
#   3. the full snake.
#
# Run: qmp bench benchmarks/snake/snake.yaml \
#        --planners qmp,prm,rrtconnect,est,kpiece,qrrt --runs 10 --time-limit 60
name: snake
robot:
  urdf: snake.urdf
  base: floating
  bounds: {min: [-1.5, -1.2, -1.2], max: [4.4, 1.2, 1.2]}
levels:
  - sphere: {radius: 0.12}
    name: head-sphere
  - urdf: snake_head.urdf
    space: SE3
    name: head
  - full
world:
  - name: wall-1-below
    box: [0.1, 5, 2.26]
    pose: {xyz: [0, 0, -1.37]}
  - name: wall-1-above
    box: [0.1, 5, 2.26]
    pose: {xyz: [0, 0, 1.37]}
  - name: wall-1-left
    box: [0.1, 2.26, 0.48]
    pose: {xyz: [0, -1.37, 0]}
  - name: wall-1-right
    box: [0.1, 2.26, 0.48]
    pose: {xyz: [0, 1.37, 0]}
  - name: wall-2-below
    box: [0.1, 5, 2.26]
    pose: {xyz: [1.3, 0, -1.37]}
  - name: wall-2-above
    box: [0.1, 5, 2.26]
    pose: {xyz: [1.3, 0, 1.37]}
  - name: wall-2-left
    box: [0.1, 2.66, 0.48]
    pose: {xyz: [1.3, -1.17, 0]}
  - name: wall-2-right
    box: [0.1, 1.86, 0.48]
    pose: {xyz: [1.3, 1.57, 0]}
  - name: wall-3-below
    box: [0.1, 5, 2.66]
    pose: {xyz: [2.6, 0, -1.17]}
  - name: wall-3-above
    box: [0.1, 5, 1.86]
    pose: {xyz: [2.6, 0, 1.57]}
  - name: wall-3-left
    box: [0.1, 2.66, 0.48]
    pose: {xyz: [2.6, -1.17, 0.4]}
  - name: wall-3-right
    box: [0.1, 1.86, 0.48]
    pose: {xyz: [2.6, 1.57, 0.4]}
start:
  base: {xyz: [-0.6, 0, 0]}
goal:
  base: {xyz: [4.0, 0.4, 0.4]}
planner:
  name: qmp
  time_limit: 60
  seed: 1
  # Clearances are 0.12 m; the default (the walls' 0.1 m thickness) lets
  # shallow contacts through that the 2 mm certificate then rejects.
  motion_resolution: 0.02
benchmark:
  time_limit: 60
  run_count: 10
  planners: [qmp, prm, rrtconnect, est, kpiece, qrrt]
