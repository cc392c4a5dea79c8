<?xml version="1.0"?>
<!-- The robot of problem.cfg: its mesh moved so that the mean of its vertices
     is the body origin, as OMPL.app moves it. -->
<robot name="maze_2d">
  <link name="body">
    <collision>
      <origin xyz="-1.015454558 1.276363665 -0.0"/>
      <geometry><mesh filename="robot.stl"/></geometry>
    </collision>
  </link>
</robot>
