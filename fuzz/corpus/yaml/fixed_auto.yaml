robot: {urdf: dummy.urdf}
levels: auto
start: {joints: {a: 0}}
goal: {joints: {a: 1}}
