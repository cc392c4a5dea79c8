# Every key the reader knows, for the tests; the robot is a placeholder.
robot:
  urdf: dummy.urdf
  srdf: dummy.srdf
  base: floating
  bounds:
    min: [-1, -2, -3]
    max: [1, 2, 3]
  package_path: [meshes, .]
levels:
  - urdf: dummy.urdf
    space: SE3xR4
    name: coarse
    delta: 1.5
  - joints: 2
  - joints: [shoulder, elbow]
  - sphere: 0.25
  - full: true
world:
  - sphere: 0.5
    pose: {xyz: [1, 2, 3], rpy: [1.5707963267948966, 0, 1.5707963267948966]}
  - cylinder: [0.2, 1.5]
    pose: {quaternion: [0, 0, 0.7071067811865476, 0.7071067811865476]}
  - mesh: meshes/wall.stl
    scale: 0.001
  - mesh: meshes/../meshes/robot.stl
    scale: [1, 2, 3]
world_urdf: dummy.urdf
start:
  base: {xyz: [0, 0, 0]}
  joints: {shoulder: 0.5, elbow: -1}
goal:
  base: {xyz: [0.5, 0.5, 0.5], quaternion: [0, 0, 2, 2]}
  joints: {shoulder: 1, elbow: 0}
planner:
  name: prm
  time_limit: 2.5
  seed: 42
  motion_resolution: 0.005
  parameters: {max_nearest_neighbors: 10, lazy: true}
benchmark:
  time_limit: 1
  mem_limit: 512
  run_count: 4
  planners: [qmp, prm]
