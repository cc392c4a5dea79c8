<?xml version="1.0"?>
<!-- The robot of problem.cfg: its mesh moved so that the mean of its vertices
     is the body origin, as OMPL.app moves it. -->
<robot name="cage">
  <link name="body">
    <collision>
      <origin xyz="-1.40909092 0.581818174 -0.450000003"/>
      <geometry><mesh filename="robot.stl"/></geometry>
    </collision>
  </link>
</robot>
