robot:
  urdf: dummy.urdf
  base: planar
  bounds: {min: [-1, -1], max: [1, 1]}
levels: [disk, full]
start:
  base: {x: 0.5, y: -0.5, theta: 1.5707963267948966}
goal:
  base: {x: -0.5, y: 0.5}
