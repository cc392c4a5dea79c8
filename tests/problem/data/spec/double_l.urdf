<?xml version="1.0"?>
<!-- A rigid double L-shape: two L-shapes, each of two boxes, joined at
     their long bars. Its arms point along +y and +z, so it fits through a
     0.6 m square hole only when its long bar is turned along the hole's
     axis. -->
<robot name="double_l">
  <link name="body">
    <collision>
      <origin xyz="0.25 0 0"/>
      <geometry><box size="0.5 0.1 0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.45 0.25 0"/>
      <geometry><box size="0.1 0.4 0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.25 0 0"/>
      <geometry><box size="0.5 0.1 0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.45 0 0.25"/>
      <geometry><box size="0.1 0.1 0.4"/></geometry>
    </collision>
  </link>
</robot>
