<?xml version="1.0"?>
<!-- Baxter (Rethink Robotics), two 7-dof arms, in primitive shapes only, so
     that the benchmark runs without ../shared. DERIVED FILE: the link and
     joint names, joint origins, axes and limits, and the arms' collision
     cylinders are copied from the public baxter.urdf (RethinkRobotics/
     baxter_common 6c4b0f37, BSD-3-Clause, Copyright (c) 2013-2015 Rethink
     Robotics; see ../shared/assets/baxter/PROVENANCE.md and PROVENANCE.md
     here). Changed: the torso and pedestal meshes are replaced by boxes that
     cover the meshes' extents; the head (its only collision shape a 1 mm
     dummy sphere) and head_pan are left out, so the robot has the paper's
     14 dof; sensor, camera and gripper links without collision shapes are
     left out; inertias, visuals and transmissions are dropped. -->
<robot name="baxter">
  <link name="base">
  </link>
  <link name="torso">
    <!-- lower torso (the mesh: x -0.22..0.2, y -0.34..0.34 with the shoulder mounts, which the arm links cover) -->
    <collision>
      <origin xyz="0 0 0.069" rpy="0 0 0"/>
      <geometry><box size="0.36 0.36 0.262"/></geometry>
    </collision>
    <!-- chest -->
    <collision>
      <origin xyz="-0.04 0 0.4" rpy="0 0 0"/>
      <geometry><box size="0.32 0.42 0.4"/></geometry>
    </collision>
  </link>
  <link name="pedestal">
    <!-- pedestal feet -->
    <collision>
      <origin xyz="-0.04 0 -0.762" rpy="0 0 0"/>
      <geometry><box size="0.92 0.84 0.324"/></geometry>
    </collision>
    <!-- pedestal column -->
    <collision>
      <origin xyz="0 0 -0.331" rpy="0 0 0"/>
      <geometry><box size="0.33 0.33 0.538"/></geometry>
    </collision>
  </link>
  <link name="collision_head_link_1">
    <collision>
      <origin xyz="-0.07 -0.04 0.0" rpy="0 0 0.0"/>
      <geometry><sphere radius="0.22"/></geometry>
    </collision>
  </link>
  <link name="collision_head_link_2">
    <collision>
      <origin xyz="-0.07 0.04 0.00" rpy="0 0 0"/>
      <geometry><sphere radius="0.22"/></geometry>
    </collision>
  </link>
  <link name="right_arm_mount">
  </link>
  <link name="right_upper_shoulder">
    <collision>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder length="0.2722" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_lower_shoulder">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.12" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_upper_elbow">
    <collision>
      <origin xyz="0 0 -0.0535" rpy="0 0 0"/>
      <geometry><cylinder length="0.107" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_upper_elbow_visual">
    <collision>
      <origin xyz="0 0 0.1365" rpy="0 0 0"/>
      <geometry><cylinder length="0.273" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_lower_elbow">
    <collision>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <geometry><cylinder length="0.10" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_upper_forearm">
    <collision>
      <origin xyz="0 0 -0.044" rpy="0 0 0"/>
      <geometry><cylinder length="0.088" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_upper_forearm_visual">
    <collision>
      <origin xyz="0 0 0.136" rpy="0 0 0"/>
      <geometry><cylinder length="0.272" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_lower_forearm">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.10" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_wrist">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.165" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="right_hand">
    <collision>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder length="0.0464" radius="0.04"/></geometry>
    </collision>
  </link>
  <link name="left_arm_mount">
  </link>
  <link name="left_upper_shoulder">
    <collision>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder length="0.2722" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_lower_shoulder">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.12" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_upper_elbow">
    <collision>
      <origin xyz="0 0 -0.0535" rpy="0 0 0"/>
      <geometry><cylinder length="0.107" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_upper_elbow_visual">
    <collision>
      <origin xyz="0 0 0.1365" rpy="0 0 0"/>
      <geometry><cylinder length="0.273" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_lower_elbow">
    <collision>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
      <geometry><cylinder length="0.10" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_upper_forearm">
    <collision>
      <origin xyz="0 0 -0.044" rpy="0 0 0"/>
      <geometry><cylinder length="0.088" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_upper_forearm_visual">
    <collision>
      <origin xyz="0 0 0.136" rpy="0 0 0"/>
      <geometry><cylinder length="0.272" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_lower_forearm">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.10" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_wrist">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.165" radius="0.06"/></geometry>
    </collision>
  </link>
  <link name="left_hand">
    <collision>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder length="0.0464" radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="collision_head_1" type="fixed">
    <parent link="base"/>
    <child link="collision_head_link_1"/>
    <origin xyz="0.11 0 0.75" rpy="0 0 0"/>
  </joint>
  <joint name="collision_head_2" type="fixed">
    <parent link="base"/>
    <child link="collision_head_link_2"/>
    <origin xyz="0.11 0 0.75" rpy="0 0 0"/>
  </joint>
  <joint name="torso_t0" type="fixed">
    <parent link="base"/>
    <child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="pedestal_fixed" type="fixed">
    <parent link="torso"/>
    <child link="pedestal"/>
    <origin xyz="0.0 0.0 0.0" rpy="0 0 0"/>
  </joint>
  <joint name="right_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="right_arm_mount"/>
    <origin xyz="0.024645 -0.219645 0.118588" rpy="0 0 -0.7854"/>
  </joint>
  <joint name="right_s0" type="revolute">
    <parent link="right_arm_mount"/>
    <child link="right_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.70167993878" upper="1.70167993878" effort="50.0" velocity="1.5"/>
  </joint>
  <joint name="right_s1" type="revolute">
    <parent link="right_upper_shoulder"/>
    <child link="right_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" effort="100.0" velocity="1.5"/>
  </joint>
  <joint name="right_e0" type="revolute">
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05417993878" upper="3.05417993878" effort="50.0" velocity="1.5"/>
  </joint>
  <joint name="right_e0_fixed" type="fixed">
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow_visual"/>
    <origin xyz="0.107 0 0" rpy="1.57079632679 0 1.57079632679"/>
  </joint>
  <joint name="right_e1" type="revolute">
    <parent link="right_upper_elbow"/>
    <child link="right_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="-1.57079632679 -1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" effort="50.0" velocity="1.5"/>
  </joint>
  <joint name="right_w0" type="revolute">
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15.0" velocity="4.0"/>
  </joint>
  <joint name="right_w0_fixed" type="fixed">
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm_visual"/>
    <origin xyz="0.088 0 0" rpy="1.57079632679 0 1.57079632679"/>
  </joint>
  <joint name="right_w1" type="revolute">
    <parent link="right_upper_forearm"/>
    <child link="right_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="-1.57079632679 -1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="2.094" effort="15.0" velocity="4.0"/>
  </joint>
  <joint name="right_w2" type="revolute">
    <parent link="right_lower_forearm"/>
    <child link="right_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15.0" velocity="4.0"/>
  </joint>
  <joint name="right_hand" type="fixed">
    <parent link="right_wrist"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>
  <joint name="left_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="left_arm_mount"/>
    <origin xyz="0.024645 0.219645 0.118588" rpy="0 0 0.7854"/>
  </joint>
  <joint name="left_s0" type="revolute">
    <parent link="left_arm_mount"/>
    <child link="left_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.70167993878" upper="1.70167993878" effort="50.0" velocity="1.5"/>
  </joint>
  <joint name="left_s1" type="revolute">
    <parent link="left_upper_shoulder"/>
    <child link="left_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" effort="100.0" velocity="1.5"/>
  </joint>
  <joint name="left_e0" type="revolute">
    <parent link="left_lower_shoulder"/>
    <child link="left_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05417993878" upper="3.05417993878" effort="50.0" velocity="1.5"/>
  </joint>
  <joint name="left_e0_fixed" type="fixed">
    <parent link="left_lower_shoulder"/>
    <child link="left_upper_elbow_visual"/>
    <origin xyz="0.107 0 0" rpy="1.57079632679 0 1.57079632679"/>
  </joint>
  <joint name="left_e1" type="revolute">
    <parent link="left_upper_elbow"/>
    <child link="left_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="-1.57079632679 -1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" effort="50.0" velocity="1.5"/>
  </joint>
  <joint name="left_w0" type="revolute">
    <parent link="left_lower_elbow"/>
    <child link="left_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15.0" velocity="4.0"/>
  </joint>
  <joint name="left_w0_fixed" type="fixed">
    <parent link="left_lower_elbow"/>
    <child link="left_upper_forearm_visual"/>
    <origin xyz="0.088 0 0" rpy="1.57079632679 0 1.57079632679"/>
  </joint>
  <joint name="left_w1" type="revolute">
    <parent link="left_upper_forearm"/>
    <child link="left_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="-1.57079632679 -1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="2.094" effort="15.0" velocity="4.0"/>
  </joint>
  <joint name="left_w2" type="revolute">
    <parent link="left_lower_forearm"/>
    <child link="left_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15.0" velocity="4.0"/>
  </joint>
  <joint name="left_hand" type="fixed">
    <parent link="left_wrist"/>
    <child link="left_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>
</robot>
