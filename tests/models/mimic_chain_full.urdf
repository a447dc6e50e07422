<?xml version="1.0"?>
<!-- mimic_chain.urdf without its <mimic> elements: the full model that mimic_joint_test
     projects with the mimic Jacobian. -->
<robot name="mimic_chain_full">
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
  </joint>
  <joint name="c" type="prismatic">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0.25 0 0" rpy="0 0 0.3"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="d" type="revolute">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0.15 0.02 0" rpy="0 0.1 0"/><axis xyz="1 0 0"/>
  </joint>
</robot>
