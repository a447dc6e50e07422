<?xml version="1.0"?>
<!-- floating_base.urdf with its floating joint written out by hand: three slides along
     the parent axes, then body-fixed rotations about x, y', z'', between massless links. -->
<robot name="floating_base_explicit">
  <link name="world"/>
  <link name="torso">
    <inertial><origin xyz="0.02 -0.01 0.05" rpy="0.1 0.2 0.3"/><mass value="8.0"/>
      <inertia ixx="0.30" iyy="0.25" izz="0.12" ixy="0.01" ixz="-0.02" iyz="0.015"/></inertial>
  </link>
  <link name="f1"/><link name="f2"/><link name="f3"/><link name="f4"/><link name="f5"/>
  <joint name="base_tx" type="prismatic"><parent link="world"/><child link="f1"/><origin xyz="0.1 0.2 1.0" rpy="0 0 0.4"/>
    <axis xyz="1 0 0"/><limit lower="-9" upper="9" effort="1" velocity="1"/></joint>
  <joint name="base_ty" type="prismatic"><parent link="f1"/><child link="f2"/><axis xyz="0 1 0"/>
    <limit lower="-9" upper="9" effort="1" velocity="1"/></joint>
  <joint name="base_tz" type="prismatic"><parent link="f2"/><child link="f3"/><axis xyz="0 0 1"/>
    <limit lower="-9" upper="9" effort="1" velocity="1"/></joint>
  <joint name="base_rx" type="continuous"><parent link="f3"/><child link="f4"/><axis xyz="1 0 0"/></joint>
  <joint name="base_ry" type="continuous"><parent link="f4"/><child link="f5"/><axis xyz="0 1 0"/></joint>
  <joint name="base_rz" type="continuous"><parent link="f5"/><child link="torso"/><axis xyz="0 0 1"/></joint>
  <link name="upper">
    <inertial><origin xyz="0 0 -0.15"/><mass value="2.0"/>
      <inertia ixx="0.02" iyy="0.021" izz="0.004" ixy="0" ixz="0" iyz="0.001"/></inertial>
  </link>
  <joint name="shoulder" type="revolute"><parent link="torso"/><child link="upper"/><origin xyz="0 0.2 0.3" rpy="0.3 0 0"/>
    <axis xyz="0.6 0.8 0"/><limit lower="-3" upper="3" effort="50" velocity="5"/></joint>
  <link name="lower">
    <inertial><origin xyz="0.01 0 -0.12"/><mass value="1.2"/>
      <inertia ixx="0.01" iyy="0.011" izz="0.002" ixy="0" ixz="0.0005" iyz="0"/></inertial>
  </link>
  <joint name="slide" type="prismatic"><parent link="upper"/><child link="lower"/><origin xyz="0 0 -0.3"/>
    <axis xyz="0 0 1"/><limit lower="-0.1" upper="0.1" effort="50" velocity="1"/></joint>
  <link name="tool">
    <inertial><mass value="0.3"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="tool_fixed" type="fixed"><parent link="lower"/><child link="tool"/><origin xyz="0 0 -0.25"/></joint>
</robot>
