<?xml version="1.0"?>
<!-- Inertia as vendor files write it: a welded link with a tensor that is not positive
     definite (ignored: it cannot move), a point mass on a fixed child of a moving link
     (accepted), and two moving links whose tensors no rigid body can have (link2 breaks
     the triangle inequality, link3 is not positive definite): an error listing both,
     or two warnings with inertia lenient. All hinges are parallel (z), so M(q) stays
     positive definite whatever the x and y moments are. -->
<robot name="vendor_inertia">
  <link name="base_link">
    <inertial><mass value="2.0"/><inertia ixx="0.02" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="antenna">
    <inertial><mass value="0.01"/><inertia ixx="-3.5e-08" iyy="1e-06" izz="1e-06" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="antenna_fixed" type="fixed"><parent link="base_link"/><child link="antenna"/><origin xyz="0 0 0.1"/></joint>
  <link name="link1">
    <inertial><origin xyz="0.2 0 0"/><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="link1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <link name="tip">
    <inertial><mass value="0.2"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="tip_fixed" type="fixed"><parent link="link1"/><child link="tip"/><origin xyz="0.4 0 0"/></joint>
  <link name="link2">
    <inertial><origin xyz="0.2 0 0"/><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0.4 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <link name="link3">
    <inertial><origin xyz="0.2 0 0"/><mass value="1.0"/><inertia ixx="-0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="j3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0.4 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
</robot>
