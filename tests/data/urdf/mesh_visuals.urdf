<?xml version="1.0"?>
<!-- models/cartpole.urdf's masses and joints with mesh visuals: the cart a mesh relative to this
     file, the pole a mesh in a package (give tests/data/meshes/packages as the package path). -->
<robot name="mesh_visuals">
  <material name="cart_blue">
    <color rgba="0.16 0.38 0.75 1"/>
  </material>
  <material name="pole_orange">
    <color rgba="0.93 0.52 0.13 1"/>
  </material>
  <link name="rail"/>
  <link name="cart">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0020833333333333333" ixy="0" ixz="0"
               iyy="0.0041666666666666667" iyz="0" izz="0.0054166666666666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry>
        <mesh filename="../meshes/box.stl"/>
      </geometry>
      <material name="cart_blue"/>
    </visual>
  </link>
  <link name="pole">
    <inertial>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.016666666666666667" ixy="0" ixz="0"
               iyy="0.016666666666666667" iyz="0" izz="0.00001"/>
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://demo_description/meshes/pole.stl"/>
      </geometry>
      <material name="pole_orange"/>
    </visual>
  </link>
  <joint name="cart_slide" type="prismatic">
    <parent link="rail"/>
    <child link="cart"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e6" velocity="1e6"/>
  </joint>
  <joint name="pole_hinge" type="continuous">
    <parent link="cart"/>
    <child link="pole"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
