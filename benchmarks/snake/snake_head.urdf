<?xml version="1.0"?>
<!-- The snake's head alone (the head link of snake.urdf, same geometry):
     the nested robot of snake.yaml's SE(3) level. -->
<robot name="snake_head">
  <link name="head">
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.12"/></geometry>
    </collision>
  </link>
</robot>
