<?xml version="1.0"?>
<!-- A free-flying body (floating joint from the world) carrying a two-link arm with a
     fixed tool; its explicit equivalent, floating_base_explicit.urdf, writes the six
     coordinates out as joints between massless links. -->
<robot name="floating_base">
  <link name="world"/>
  <link name="torso">
    <inertial><origin xyz="0.02 -0.01 0.05" rpy="0.1 0.2 0.3"/><mass value="8.0"/>
      <inertia ixx="0.30" iyy="0.25" izz="0.12" ixy="0.01" ixz="-0.02" iyz="0.015"/></inertial>
  </link>
  <joint name="base" type="floating"><parent link="world"/><child link="torso"/><origin xyz="0.1 0.2 1.0" rpy="0 0 0.4"/></joint>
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
