# A rigid double L-shape passes through a square hole in a wall.
name: double-l-wall
robot:
  urdf: double_l.urdf          # relative to this file
  base: floating               # the robot flies freely: SE(3)
  bounds: {min: [-2.5, -1.5, -1.5], max: [2.5, 1.5, 1.5]}
levels:                        # coarse to fine; or simply `levels: auto`
  - sphere: {radius: 0.05, link: body, offset: [0, 0, 0]}
    name: centre
  - full
world:                         # a wall at x = 0 with a 0.6 m square hole
  - box: [0.1, 3.0, 1.2]
    pose: {xyz: [0, 0, 0.9]}
    name: wall-top
  - box: [0.1, 3.0, 1.2]
    pose: {xyz: [0, 0, -0.9]}
    name: wall-bottom
  - box: [0.1, 1.2, 0.6]
    pose: {xyz: [0, 0.9, 0]}
    name: wall-left
  - box: [0.1, 1.2, 0.6]
    pose: {xyz: [0, -0.9, 0], rpy: [0, 0, 0]}
    name: wall-right
start:
  base: {xyz: [-1.5, 0, 0], rpy: [0, 0, 1.5707963267948966]}
goal:
  base: {xyz: [1.5, 0, 0], quaternion: [0, 0, 0, 1]}
planner:
  name: qmp
  time_limit: 10
  seed: 1
  motion_resolution: 0.01
