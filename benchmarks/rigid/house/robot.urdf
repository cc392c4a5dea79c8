<?xml version="1.0"?>
<!-- The robot of problem.cfg: its mesh moved so that the mean of its vertices
     is the body origin, as OMPL.app moves it. -->
<robot name="house">
  <link name="body">
    <collision>
      <origin xyz="-1.300000012 0.699999988 -0.46500001"/>
      <geometry><mesh filename="robot.stl"/></geometry>
    </collision>
  </link>
</robot>
