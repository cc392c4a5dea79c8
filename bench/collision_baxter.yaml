# The world of the collision benchmark (bench/collision_bench.cpp) for
# Baxter: one mesh obstacle, the bookshelf of bench/shelf.obj (996
# triangles, written by bench/make_shelf_mesh.py), 0.75 m in front of the
# torso frame and standing on the floor (z = -0.93), its open side towards
# the robot. Baxter is read in place from ../shared/assets/baxter (needs
# ../shared beside the repository). Only the full robot is checked, so the
# one level is `full`; start and goal are Baxter's neutral pose (the
# problem file requires both).
name: collision-baxter-shelf
robot:
  urdf: ../../shared/assets/baxter/baxter.urdf
  srdf: ../../shared/assets/baxter/baxter.srdf
  base: fixed
levels: [full]
world:
  - name: shelf
    mesh: shelf.obj
    pose: {xyz: [0.75, 0, -0.93]}
start:
  joints: {left_s1: -0.55, left_e1: 0.75, left_w1: 1.26,
           right_s1: -0.55, right_e1: 0.75, right_w1: 1.26}
goal:
  joints: {left_s1: -0.55, left_e1: 0.75, left_w1: 1.26,
           right_s1: -0.55, right_e1: 0.75, right_w1: 1.26}
