<?xml version="1.0"?>
<!-- The robot of the error tests: a box base and a planar 2R arm above
     it, both joints about z with limits [-3, 3]. At shoulder 1.5708 the
     arm points along +y; folding the elbow to 3 brings the lower link back
     over the base (a self-collision of two links that are not parent and
     child). -->
<robot name="arm">
  <link name="base">
    <collision><geometry><box size="0.2 0.2 0.4"/></geometry></collision>
  </link>
  <link name="upper">
    <collision><origin xyz="0.5 0 0"/><geometry><box size="1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="lower">
    <collision><origin xyz="0.5 0 0"/><geometry><box size="1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/><origin xyz="0 0 0.2"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="lower"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
</robot>
