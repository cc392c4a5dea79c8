<?xml version="1.0"?>
<!-- The robot of problem.cfg: its mesh moved so that the mean of its vertices
     is the body origin, as OMPL.app moves it. -->
<robot name="cubicles">
  <link name="body">
    <collision>
      <origin xyz="-1.431818155 0.699999988 -0.600000008"/>
      <geometry><mesh filename="robot.stl"/></geometry>
    </collision>
  </link>
</robot>
