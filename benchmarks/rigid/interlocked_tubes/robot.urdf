<?xml version="1.0"?>
<!-- The robot of problem.cfg: its mesh moved so that the mean of its vertices
     is the body origin, as OMPL.app moves it. -->
<robot name="interlocked_tubes">
  <link name="body">
    <collision>
      <origin xyz="-1.280984013 0.7 -0.449999999"/>
      <geometry><mesh filename="robot.stl"/></geometry>
    </collision>
  </link>
</robot>
