<?xml version="1.0"?>
<!-- A placeholder: the spec reader only checks that this file exists. -->
<robot name="dummy">
  <link name="base"/>
</robot>
