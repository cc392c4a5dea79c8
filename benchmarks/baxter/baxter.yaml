# Experiment 4 of the QMP paper: Baxter (two 7-dof arms, fixed base) reaches
# with both hands into two small openings in the top of a water tank.
#
# This file: the real Baxter, read in place from ../shared/assets/baxter
# (its URDF, meshes and MoveIt SRDF; needs ../shared beside the repository).
# The model has a 15th dof, head_pan, which no obstacle is near; it is the
# last level. baxter_primitive.yaml is the same problem without ../shared.
#
# The world (metres, Baxter's torso frame: x forward, z up; the floor at
# z = -0.93): the tank is a closed box, x in [0.55, 1.05], y in
# [-0.45, 0.45], z in [-0.93, 0], walls 0.02 m thick. Its lid has two
# square holes of side 0.2, centred at (x, y) = (0.8, +-0.22); the arm
# links are cylinders of radius 0.06 m, so each hole leaves 0.04 m of
# clearance around a wrist passing straight down. The start is Baxter's
# neutral pose (SRDF left_neutral/right_neutral); at the goal each gripper
# points down 0.15 m below the lid, its wrist inside its hole.
#
# Levels, hand-chosen as in the paper: R^5 < R^7 < R^12 < R^14 < R^15:
# the left arm up to w0, the left arm, plus the right arm up to w0, both
# arms, then the full robot with the head. (`levels: auto` gives the same
# nested robots, the right arm first.)
#
# Run: qmp bench benchmarks/baxter/baxter.yaml \
#        --planners qmp,prm,rrtconnect,est,kpiece,qrrt --runs 10 --time-limit 60
name: baxter-tank
robot:
  urdf: ../../../shared/assets/baxter/baxter.urdf
  srdf: ../../../shared/assets/baxter/baxter.srdf
  base: fixed
levels:
  - joints: [left_s0, left_s1, left_e0, left_e1, left_w0]
    name: left-arm-to-w0
  - joints: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2]
    name: left-arm
  - joints: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2,
             right_s0, right_s1, right_e0, right_e1, right_w0]
    name: left-arm-right-arm-to-w0
  - joints: [left_s0, left_s1, left_e0, left_e1, left_w0, left_w1, left_w2,
             right_s0, right_s1, right_e0, right_e1, right_w0,
             right_w1, right_w2]
    name: both-arms
  - full
world:
  - name: floor
    box: [4, 4, 0.1]
    pose: {xyz: [0, 0, -0.98]}
  - name: tank-bottom
    box: [0.5, 0.9, 0.02]
    pose: {xyz: [0.8, 0, -0.92]}
  - name: tank-front
    box: [0.02, 0.9, 0.89]
    pose: {xyz: [1.04, 0, -0.465]}
  - name: tank-back
    box: [0.02, 0.9, 0.89]
    pose: {xyz: [0.56, 0, -0.465]}
  - name: tank-left
    box: [0.46, 0.02, 0.89]
    pose: {xyz: [0.8, 0.44, -0.465]}
  - name: tank-right
    box: [0.46, 0.02, 0.89]
    pose: {xyz: [0.8, -0.44, -0.465]}
  - name: tank-top-back
    box: [0.15, 0.9, 0.02]
    pose: {xyz: [0.625, 0, -0.01]}
  - name: tank-top-front
    box: [0.15, 0.9, 0.02]
    pose: {xyz: [0.975, 0, -0.01]}
  - name: tank-top-strip-1
    box: [0.2, 0.13, 0.02]
    pose: {xyz: [0.8, -0.385, -0.01]}
  - name: tank-top-strip-2
    box: [0.2, 0.24, 0.02]
    pose: {xyz: [0.8, 0, -0.01]}
  - name: tank-top-strip-3
    box: [0.2, 0.13, 0.02]
    pose: {xyz: [0.8, 0.385, -0.01]}
start:
  joints:
    left_s0: 0
    left_s1: -0.55
    left_e0: 0
    left_e1: 0.75
    left_w0: 0
    left_w1: 1.26
    left_w2: 0
    right_s0: 0
    right_s1: -0.55
    right_e0: 0
    right_e1: 0.75
    right_w0: 0
    right_w1: 1.26
    right_w2: 0
    head_pan: 0
goal:
  joints:
    left_s0: -0.872
    left_s1: 0.33
    left_e0: 0.119
    left_e1: -0.05
    left_w0: -0.044
    left_w1: 1.337
    left_w2: -0.112
    right_s0: 0.872
    right_s1: 0.33
    right_e0: -0.119
    right_e1: -0.05
    right_w0: 0.044
    right_w1: 1.337
    right_w2: 0.112
    head_pan: 0
planner:
  name: qmp
  time_limit: 60
  seed: 1
  motion_resolution: 0.01
benchmark:
  time_limit: 60
  run_count: 10
  planners: [qmp, prm, rrtconnect, est, kpiece, qrrt]
