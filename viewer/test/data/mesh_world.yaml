# The viewer's mesh-world test: a box flies through a ring, a mesh obstacle.
name: ring
robot:
  urdf: box_robot.urdf
  base: floating
  bounds: {min: [-3, -2, -2], max: [3, 2, 2]}
world:
  - name: ring
    mesh: ring.stl
start:
  base: {xyz: [2, 0, 0]}
goal:
  base: {xyz: [-2, 0, 0], rpy: [0, 0, 1.5707963267948966]}
