<?xml version="1.0"?>
<!--
  The cart-pole of Rahmani et al. (2021), Table 1: cart M = 0.5 kg, pole m = 0.2 kg, a uniform rod
  of length 2l = 1.0 m (half-length l = 0.5 m).

  Frames: world = the frame of link "rail" (fixed base, massless), z up. The cart moves along +x
  (prismatic joint "cart_slide"); at x = 0 the cart frame is the world frame. The pole is hinged at
  the top face of the cart on the continuous joint "pole_hinge" about +y, whose origin is the cart
  frame origin, so the pivot is at the world origin at x = 0. The pole frame's +z runs along the
  rod from the pivot to its tip; theta = 0 is upright.
  Units: SI (m, kg, kg·m², N), radians.
  Signs: a positive pole angle theta (a rotation about +y) leans the pole toward +x. The cart force
  F acts along +x. The paper's control input u is -F.
  Rail: effectively unbounded (the cart travels about 524 m in one scenario); urdfdom requires
  <limit> on a prismatic joint, hence +-1e6 m. The cart joint's effort (1e6 N) is the actuator's
  default force limit, so in effect none; a scenario's actuator.force_limit replaces it.
  No joint damping or friction: the paper's plant has none (<dynamics> would add them).
-->
<robot name="cartpole">
  <material name="rail_grey">
    <color rgba="0.45 0.45 0.48 1"/>
  </material>
  <material name="cart_blue">
    <color rgba="0.16 0.38 0.75 1"/>
  </material>
  <material name="pole_orange">
    <color rgba="0.93 0.52 0.13 1"/>
  </material>

  <link name="rail">
    <visual>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry>
        <box size="40 0.03 0.02"/>
      </geometry>
      <material name="rail_grey"/>
    </visual>
  </link>

  <!-- A uniform 0.3 x 0.2 x 0.1 m box below the pivot (inertia m(b^2+c^2)/12 and so on). The
       cart only translates, so only its mass enters the dynamics. -->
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
        <box size="0.3 0.2 0.1"/>
      </geometry>
      <material name="cart_blue"/>
    </visual>
  </link>

  <!-- A uniform rod, 1.0 m, COM 0.5 m up the rod. Across the rod: m(2l)^2/12 = 0.2/12; about the
       rod axis a thin cylinder of radius 0.01 m: m r^2/2 = 1e-5 (keeps the inertia positive
       definite and the triangle inequality). -->
  <link name="pole">
    <inertial>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.016666666666666667" ixy="0" ixz="0"
               iyy="0.016666666666666667" iyz="0" izz="0.00001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.01" length="1.0"/>
      </geometry>
      <material name="pole_orange"/>
    </visual>
  </link>

  <joint name="cart_slide" type="prismatic">
    <parent link="rail"/>
    <child link="cart"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e6" velocity="1e6"/>
  </joint>

  <joint name="pole_hinge" type="continuous">
    <parent link="cart"/>
    <child link="pole"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
