<?xml version="1.0"?>
<!-- xacro output: expanded, and still declaring xmlns:xacro on <robot> (it must load).
     Otherwise the fixture point_mass_pole.urdf. -->
<!-- Physical: a point-mass pole (zero inertia) on a cart with zero inertia (it only slides). -->
<robot name="fixture" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
  <link name="cart">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="pole">
    <inertial>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="base"/>
    <child link="cart"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e6" velocity="1e6"/>
  </joint>
  <joint name="hinge" type="continuous">
    <parent link="cart"/>
    <child link="pole"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
