<?xml version="1.0"?>
<!-- A mechanical snake for the QMP paper's second experiment: three links,
     a head sphere (radius 0.12 m) and two cylinders (radius 0.12 m, length
     0.3 m) trailing behind it along -x. Each pair of links is joined by two
     revolute joints, z then y, limits +-pi/4; the link between the two
     joints of a pair (neck_*) has no geometry. With the base floating, the
     snake has 6 + 4 = 10 dof (SE3 x R4).

     The head is the root link, so that the R^3 level's sphere sits at the
     base origin, which is what the quotient map SE3 -> R3 keeps. A cylinder
     starts 0.08 m behind its joint and ends 0.08 m before the next one:
     with that gap, no two links touch at any bend within the limits (both
     joints of a pair at pi/4 bend a cylinder by about 60 degrees). -->
<robot name="snake">
  <link name="head">
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.12"/></geometry>
    </collision>
  </link>

  <joint name="neck_1_z" type="revolute">
    <parent link="head"/>
    <child link="neck_1"/>
    <origin xyz="-0.14 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="1" velocity="1"/>
  </joint>
  <link name="neck_1"/>
  <joint name="neck_1_y" type="revolute">
    <parent link="neck_1"/>
    <child link="body_1"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="1" velocity="1"/>
  </joint>
  <link name="body_1">
    <collision>
      <origin xyz="-0.23 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.12" length="0.3"/></geometry>
    </collision>
  </link>

  <joint name="neck_2_z" type="revolute">
    <parent link="body_1"/>
    <child link="neck_2"/>
    <origin xyz="-0.46 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="1" velocity="1"/>
  </joint>
  <link name="neck_2"/>
  <joint name="neck_2_y" type="revolute">
    <parent link="neck_2"/>
    <child link="body_2"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="1" velocity="1"/>
  </joint>
  <link name="body_2">
    <collision>
      <origin xyz="-0.23 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.12" length="0.3"/></geometry>
    </collision>
  </link>
</robot>
