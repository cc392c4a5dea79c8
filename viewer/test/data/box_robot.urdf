<?xml version="1.0"?>
<!-- A small rigid box, the robot of the viewer's mesh-world test. -->
<robot name="box_robot">
  <link name="body">
    <collision>
      <geometry><box size="0.4 0.3 0.2"/></geometry>
    </collision>
  </link>
</robot>
