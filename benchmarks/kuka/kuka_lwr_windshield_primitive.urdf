<?xml version="1.0"?>
<!-- KUKA LWR 4 (7 dof) holding a windshield, in primitive shapes only, so
     that the benchmark runs without ../shared. The kinematics (joint
     origins, axes and limits) are the public figures of the LWR 4, the same
     as in kuka_lwr_windshield.urdf; the shapes are written by this project:
     each arm segment a cylinder of radius 0.07 m from its joint to the next
     with a sphere at the next joint (the real hulls are 0.073 m to 0.125 m
     from the axis), the wrist a sphere, the flange a disc. -->
<robot name="lwr_windshield">
  <link name="lwr_arm_base_link">
    <collision>
      <origin xyz="0 0 0.065" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="lwr_arm_0_joint" type="revolute">
    <parent link="lwr_arm_base_link"/>
    <child link="lwr_arm_1_link"/>
    <origin xyz="0 0 0.11" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="100" velocity="1.7453292519943295"/>
  </joint>
  <link name="lwr_arm_1_link">
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>
  <joint name="lwr_arm_1_joint" type="revolute">
    <parent link="lwr_arm_1_link"/>
    <child link="lwr_arm_2_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="100" velocity="1.7453292519943295"/>
  </joint>
  <link name="lwr_arm_2_link">
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>
  <joint name="lwr_arm_2_joint" type="revolute">
    <parent link="lwr_arm_2_link"/>
    <child link="lwr_arm_3_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="100" velocity="1.7453292519943295"/>
  </joint>
  <link name="lwr_arm_3_link">
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>
  <joint name="lwr_arm_3_joint" type="revolute">
    <parent link="lwr_arm_3_link"/>
    <child link="lwr_arm_4_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="100" velocity="1.7453292519943295"/>
  </joint>
  <link name="lwr_arm_4_link">
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>
  <joint name="lwr_arm_4_joint" type="revolute">
    <parent link="lwr_arm_4_link"/>
    <child link="lwr_arm_5_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="100" velocity="1.7453292519943295"/>
  </joint>
  <link name="lwr_arm_5_link">
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="lwr_arm_5_joint" type="revolute">
    <parent link="lwr_arm_5_link"/>
    <child link="lwr_arm_6_link"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="100" velocity="1.7453292519943295"/>
  </joint>
  <link name="lwr_arm_6_link">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>
  <joint name="lwr_arm_6_joint" type="revolute">
    <parent link="lwr_arm_6_link"/>
    <child link="lwr_arm_7_link"/>
    <origin xyz="0 0 0.078" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="100" velocity="1.7453292519943295"/>
  </joint>
  <link name="lwr_arm_7_link">
    <collision>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.03"/></geometry>
    </collision>
  </link>
  <joint name="lwr_arm_hand_fixed_joint" type="fixed">
    <parent link="lwr_arm_7_link"/>
    <child link="lwr_tool_mount"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="lwr_tool_mount"/>
  <!-- The windshield, held by a suction cup on the flange: a 0.5 x 0.8 x
       0.01 m plate whose face is normal to the tool axis, its centre
       0.06 m out along the axis. -->
  <joint name="windshield_mount" type="fixed">
    <parent link="lwr_tool_mount"/>
    <child link="windshield"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="windshield">
    <collision name="suction_cup">
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.055"/></geometry>
    </collision>
    <collision name="plate">
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.5 0.8 0.01"/></geometry>
    </collision>
  </link>
</robot>
