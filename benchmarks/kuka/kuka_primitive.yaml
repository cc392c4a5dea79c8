# Experiment 3 of the QMP paper: a KUKA LWR 4 (7 dof, fixed base) carries
# a windshield, a 0.5 x 0.8 x 0.01 m plate held face-on by a suction cup on
# the flange, from a rack on its left through a window in a factory wall.
#
# This file: the primitive-geometry copy
# (kuka_lwr_windshield_primitive.urdf: cylinders and spheres, the same
# kinematics), so that the benchmark runs without ../shared. kuka.yaml is
# the same problem with the real hulls.
#
# The world (metres; the robot's base frame at the origin, z up):
#   - the robot stands on a pedestal (top at z = -0.02) on the floor (z = -0.8),
#   - a wall 0.1 m thick, x in [0.5, 0.6], spanning y in [-2, 2] and z up
#     to 2, with a window 0.9 m wide (y) and 0.6 m tall (z) centred at
#     (y, z) = (0, 0.6): 5 cm of clearance on each side of the plate, which
#     passes only face-on, parallel to the wall, its long side horizontal,
#   - a rack on the left (top at z = 0.1) where the plate starts, lying
#     flat, held from above,
#   - beyond the wall a conveyor (top at z = 0.15); a pillar behind the robot.
# At the start the plate lies flat over the rack, its centre near
# (0, 0.59, 0.22); at the goal the flange is at (0.74, 0, 0.6), the arm
# reaching through the window and the plate upright beyond the wall.
#
# Levels, hand-chosen as in the paper: R^5 < R^7, the first five joints
# (the arm up to the forearm, without the wrist and the plate), then all.
# kuka.srdf: the hulls of links 5 and 7 overlap at every wrist angle; that
# pair is never checked (used for both variants).
#
# Run: qmp bench benchmarks/kuka/kuka_primitive.yaml \
#        --planners qmp,prm,rrtconnect,est,kpiece,qrrt --runs 10 --time-limit 60
name: kuka-windshield-primitive
robot:
  urdf: kuka_lwr_windshield_primitive.urdf
  srdf: kuka.srdf
  base: fixed
levels:
  - joints: 5
    name: arm-to-forearm
  - full
world:
  - name: floor
    box: [6, 6, 0.1]
    pose: {xyz: [0, 0, -0.85]}
  - name: pedestal
    box: [0.3, 0.3, 0.78]
    pose: {xyz: [0, 0, -0.41]}
  - name: wall-below-window
    box: [0.1, 4, 1.1]
    pose: {xyz: [0.55, 0, -0.25]}
  - name: wall-above-window
    box: [0.1, 4, 1.1]
    pose: {xyz: [0.55, 0, 1.45]}
  - name: wall-left-of-window
    box: [0.1, 1.55, 0.6]
    pose: {xyz: [0.55, 1.225, 0.6]}
  - name: wall-right-of-window
    box: [0.1, 1.55, 0.6]
    pose: {xyz: [0.55, -1.225, 0.6]}
  - name: rack-left
    box: [0.6, 0.8, 0.9]
    pose: {xyz: [0, 0.7, -0.35]}
  - name: conveyor-beyond-wall
    box: [0.8, 1.6, 0.95]
    pose: {xyz: [1.3, 0, -0.325]}
  - name: pillar-behind
    box: [0.3, 0.3, 2.8]
    pose: {xyz: [-0.7, -0.5, 0.6]}
start:
  joints:
    lwr_arm_0_joint: 1.57
    lwr_arm_1_joint: -0.77
    lwr_arm_2_joint: 0.07
    lwr_arm_3_joint: 1.46
    lwr_arm_4_joint: -0.19
    lwr_arm_5_joint: -0.83
    lwr_arm_6_joint: 0.61
goal:
  joints:
    lwr_arm_0_joint: 0
    lwr_arm_1_joint: -0.747
    lwr_arm_2_joint: 0
    lwr_arm_3_joint: 0.831
    lwr_arm_4_joint: 0
    lwr_arm_5_joint: 0.007
    lwr_arm_6_joint: 0
planner:
  name: qmp
  time_limit: 60
  seed: 1
  motion_resolution: 0.01
benchmark:
  time_limit: 60
  run_count: 10
  planners: [qmp, prm, rrtconnect, est, kpiece, qrrt]
