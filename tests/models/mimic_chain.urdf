<?xml version="1.0"?>
<!-- A 3D chain whose joints b and c follow a through a chain of mimics (multipliers
     and offsets not 1 and 0): c = -0.5 b + 0.08 with b = 2 a + 0.1, so c = -a + 0.03. d is
     independent: two coordinates (a, d) of four joints. mimic_chain_full.urdf is the
     same file without the <mimic> elements. mimic_joint_test. -->
<robot name="mimic_chain">
  <link name="base"/>
  <link name="l1">
    <inertial><origin xyz="0.02 0.01 0.15" rpy="0.1 0 0.2"/><mass value="1.3"/>
      <inertia ixx="0.021" ixy="0.001" ixz="-0.002" iyy="0.018" iyz="0.0015" izz="0.009"/></inertial>
  </link>
  <link name="l2">
    <inertial><origin xyz="0.12 -0.02 0.03" rpy="0 0.3 0"/><mass value="0.9"/>
      <inertia ixx="0.006" ixy="-0.0004" ixz="0.0003" iyy="0.011" iyz="0.0002" izz="0.012"/></inertial>
  </link>
  <link name="l3">
    <inertial><origin xyz="0.08 0.03 -0.01" rpy="0 0 0"/><mass value="0.7"/>
      <inertia ixx="0.004" ixy="0.0002" ixz="0" iyy="0.005" iyz="-0.0003" izz="0.006"/></inertial>
  </link>
  <link name="l4">
    <inertial><origin xyz="0.05 0 0.04" rpy="0.2 0.1 0"/><mass value="0.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0.0001" iyy="0.003" iyz="0" izz="0.0025"/></inertial>
  </link>
  <joint name="a" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="b" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.03 0 0.3" rpy="0.2 0 0"/><axis xyz="0 1 0"/>
    <mimic joint="a" multiplier="2" offset="0.1"/>
  </joint>
  <joint name="c" type="prismatic">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0.25 0 0" rpy="0 0 0.3"/><axis xyz="1 0 0"/>
    <mimic joint="b" multiplier="-0.5" offset="0.08"/>
  </joint>
  <joint name="d" type="revolute">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0.15 0.02 0" rpy="0 0.1 0"/><axis xyz="1 0 0"/>
  </joint>
</robot>
