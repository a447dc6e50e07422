<?xml version="1.0"?>
<!-- A Panda-like hand on a two-joint arm: finger_r (prismatic) mirrors finger_l, and
     thumb (revolute, on a third branch) follows finger_l with multiplier 3 and offset
     -0.2, so the reduced mass matrix couples branches that the tree keeps apart.
     mimic_hand_full.urdf is the same file without the <mimic> elements. mimic_joint_test. -->
<robot name="mimic_hand">
  <link name="base"/>
  <link name="upper">
    <inertial><origin xyz="0 0.01 0.2" rpy="0 0 0"/><mass value="2.0"/>
      <inertia ixx="0.03" ixy="0" ixz="0.001" iyy="0.028" iyz="0" izz="0.004"/></inertial>
  </link>
  <link name="palm">
    <inertial><origin xyz="0.01 0 0.04" rpy="0 0 0.4"/><mass value="0.6"/>
      <inertia ixx="0.0012" ixy="0.0001" ixz="0" iyy="0.0009" iyz="0.00005" izz="0.0011"/></inertial>
  </link>
  <link name="finger_l_link">
    <inertial><origin xyz="0 0.01 0.03" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="0.00002" ixy="0" ixz="0" iyy="0.000018" iyz="0.000001" izz="0.000008"/></inertial>
  </link>
  <link name="finger_r_link">
    <inertial><origin xyz="0 -0.01 0.03" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="0.00002" ixy="0" ixz="0" iyy="0.000018" iyz="-0.000001" izz="0.000008"/></inertial>
  </link>
  <link name="thumb_link">
    <inertial><origin xyz="0.02 0 0.01" rpy="0 0 0"/><mass value="0.08"/>
      <inertia ixx="0.00003" ixy="0.000002" ixz="0" iyy="0.00004" iyz="0" izz="0.000035"/></inertial>
  </link>
  <link name="camera"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="upper"/><child link="palm"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="finger_l" type="prismatic">
    <parent link="palm"/><child link="finger_l_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="finger_r" type="prismatic">
    <parent link="palm"/><child link="finger_r_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <mimic joint="finger_l"/>
  </joint>
  <joint name="thumb" type="revolute">
    <parent link="palm"/><child link="thumb_link"/>
    <origin xyz="0.03 0 0.02" rpy="0 0.2 0"/><axis xyz="1 0 0"/>
    <mimic joint="finger_l" multiplier="3" offset="-0.2"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="palm"/><child link="camera"/>
    <origin xyz="0 0.05 0" rpy="0 0 0"/>
  </joint>
</robot>
