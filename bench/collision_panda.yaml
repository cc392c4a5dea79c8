# The world of the collision benchmark (bench/collision_bench.cpp) for the
# Panda: one mesh obstacle, the bookshelf of bench/shelf.obj (996
# triangles, written by bench/make_shelf_mesh.py), 0.5 m in front of the
# robot with its open side towards it. The Panda is read in place from
# ../shared/assets/panda (needs ../shared beside the repository).
# Only the full robot is checked, so the one level is `full`; start and
# goal are one valid pose (the problem file requires both).
name: collision-panda-shelf
robot:
  urdf: ../../shared/assets/panda/panda.urdf
  srdf: ../../shared/assets/panda/panda.srdf
  base: fixed
levels: [full]
world:
  - name: shelf
    mesh: shelf.obj
    pose: {xyz: [0.5, 0, 0]}
start:  # the elbow bent, the arm turned to its left, away from the shelf
  joints: {panda_joint1: 1.57, panda_joint4: -1.5, panda_joint6: 1.5}
goal:
  joints: {panda_joint1: 1.57, panda_joint4: -1.5, panda_joint6: 1.5}
