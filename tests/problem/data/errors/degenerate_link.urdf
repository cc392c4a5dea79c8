<?xml version="1.0"?>
<!-- A robot whose only collision mesh is degenerate (zero area). -->
<robot name="flat">
  <link name="base">
    <collision><geometry><mesh filename="degenerate.obj"/></geometry></collision>
  </link>
  <link name="tip"/>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="tip"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
