<?xml version="1.0"?>
<!--
  A cart-pole that differs from cartpole.urdf in every way the loader must handle, to prove it is
  general. Not the paper's plant: cart 1.3 kg, pole 0.35 kg, a flat bar 0.8 x 0.04 x 0.02 m.

  What is unusual here:
  - Other names: links ground / track / trolley / pendulum, joints ground_to_track,
    trolley_slide, pendulum_hinge.
  - The base is a chain: the massless root "ground" (= world frame, z up) and "track", a 4 kg
    link fixed to it by "ground_to_track" with an offset (0.2, -0.1, 0.3) m AND a yaw of +90 deg.
  - The cart joint axis is "0 -3 0": not normalized, and in the rotated track frame, where it is
    world +x. The cart therefore still moves along world +x.
  - The pole joint "pendulum_hinge" is revolute (limits -1.5 .. 1.5 rad, enforced by the plants),
    its origin has a translation offset (0.03, -0.02, 0.06) m in the cart frame AND a yaw of
    +90 deg, so the pole frame is yawed 180 deg from world. Its axis "0 -2 0" (not normalized)
    is therefore world +y: the pole swings in the world x-z plane and a positive angle leans it
    toward +x, as in cartpole.urdf. Pivot at x = 0: world (0.22, -0.07, 0.36) m.
  - The pole's <inertial> has an offset (COM 0.4 m up the pole frame's +z) AND a rotation
    rpy = (0.3, -pi/2, 0): the inertia is written for a bar lying along its own x axis
    (ixx = m(w^2+t^2)/12, iyy = m(L^2+t^2)/12, izz = m(L^2+w^2)/12), which the rpy stands up
    along the pole's z and twists by 0.3 rad about its length. In the pole frame the inertia has
    an off-diagonal xy term; the loader must rotate it (I_L = R I R^T).
  - The cart's <inertial> is offset from the cart frame; materials are defined inside <visual>.
  Units: SI (m, kg, kg·m², N), radians. Signs as in cartpole.urdf: +theta leans the pole toward
  world +x, the cart force F acts along world +x, the paper's u is -F.
  No joint damping or friction.
-->
<robot name="cartpole_variant">
  <link name="ground"/>

  <link name="track">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="300.00013333333333" ixy="0" ixz="0" iyy="0.00066666666666666667" iyz="0"
               izz="300.00053333333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry>
        <box size="0.04 30 0.02"/>
      </geometry>
      <material name="track_green">
        <color rgba="0.2 0.55 0.3 1"/>
      </material>
    </visual>
  </link>

  <link name="trolley">
    <inertial>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.014830833333333333" ixy="0" ixz="0" iyy="0.0058933333333333333" iyz="0"
               izz="0.017604166666666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.35 0.12"/>
      </geometry>
      <material name="trolley_red">
        <color rgba="0.8 0.15 0.15 1"/>
      </material>
    </visual>
  </link>

  <!-- m = 0.35 kg, L = 0.8, w = 0.04, t = 0.02 m: ixx = 0.35*(w^2+t^2)/12,
       iyy = 0.35*(L^2+t^2)/12, izz = 0.35*(L^2+w^2)/12 in the inertial frame. -->
  <link name="pendulum">
    <inertial>
      <origin xyz="0 0 0.4" rpy="0.3 -1.5707963267948966 0"/>
      <mass value="0.35"/>
      <inertia ixx="5.8333333333333333e-05" ixy="0" ixz="0"
               iyy="0.018678333333333333" iyz="0" izz="0.018713333333333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.4" rpy="0 0 0.3"/>
      <geometry>
        <box size="0.02 0.04 0.8"/>
      </geometry>
      <material name="pendulum_yellow">
        <color rgba="0.95 0.8 0.1 1"/>
      </material>
    </visual>
  </link>

  <joint name="ground_to_track" type="fixed">
    <parent link="ground"/>
    <child link="track"/>
    <origin xyz="0.2 -0.1 0.3" rpy="0 0 1.5707963267948966"/>
  </joint>

  <joint name="trolley_slide" type="prismatic">
    <parent link="track"/>
    <child link="trolley"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -3 0"/>
    <limit lower="-1e6" upper="1e6" effort="1e6" velocity="1e6"/>
  </joint>

  <joint name="pendulum_hinge" type="revolute">
    <parent link="trolley"/>
    <child link="pendulum"/>
    <origin xyz="0.03 -0.02 0.06" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 -2 0"/>
    <limit lower="-1.5" upper="1.5" effort="1e6" velocity="1e6"/>
  </joint>
</robot>
