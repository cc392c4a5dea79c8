# The default example: the double L-shape (6 dof, SE(3)) through a square
# hole in a wall, the narrow passage of the QMP paper's first experiment.
# Levels are automatic: a sphere inscribed at the body's origin (inside box
# A, radius 0.1 m, inflated by delta = 1.2), R^3, then the body, SE(3).
name: double-l
robot:
  urdf: double_l.urdf
  base: floating
  bounds: {min: [-8, -8, -4], max: [8, 8, 4]}
levels: auto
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
