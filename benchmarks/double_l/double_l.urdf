<?xml version="1.0"?>
<!-- The double L-shape of the QMP paper's first experiment (after van den
     Berg and Overmars 2005): two L-shapes glued together, four rigidly
     joined boxes, in metres. Box A (1.5 x 0.2 x 0.2) lies along x through
     the origin; B and D stand along z at its two ends, pointing opposite
     ways; C joins A's +x end to D along y. -->
<robot name="double_l">
  <link name="body">
    <collision name="A">
      <origin xyz="0 0 0"/>
      <geometry><box size="1.5 0.2 0.2"/></geometry>
    </collision>
    <collision name="B">
      <origin xyz="-0.65 0 0.85"/>
      <geometry><box size="0.2 0.2 1.5"/></geometry>
    </collision>
    <collision name="C">
      <origin xyz="0.65 0.85 0"/>
      <geometry><box size="0.2 1.5 0.2"/></geometry>
    </collision>
    <collision name="D">
      <origin xyz="0.65 1.5 -0.85"/>
      <geometry><box size="0.2 0.2 1.5"/></geometry>
    </collision>
  </link>
</robot>
