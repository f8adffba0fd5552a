<?xml version="1.0"?>
<!-- A xacro template saved with a .urdf name: its macros must be expanded before loading. -->
<robot name="cartpole" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="pole_mass" value="0.2"/>
  <link name="base"/>
</robot>
