<?xml version="1.0"?>
<!-- A vendor-like 7-dof arm. The dimensions follow the kinematic layout published for the KUKA
     LBR iiwa 14 R820 (DH offsets d1 = 0.36, d3 = 0.42, d5 = 0.40, d7 = 0.126 m: base to A2
     0.1575 + 0.2025, A2 to A4 0.2045 + 0.2155, A4 to A6 0.1845 + 0.2155, A6 to the flange
     0.081 + 0.045; the flange is not a link here). Every joint turns about the z axis of its own
     frame, consecutive frames differ by a twist of +-pi/2 about x, written 1.5708 as vendors'
     URDFs round it, and the zero pose is the arm straight up. Joint limits as quoted for that arm
     (+-170/120/175 deg, 320/176/110/40 N m; the dynamics do not use them). The masses (4.0 kg
     decreasing to 0.6 kg), CoM offsets and inertia tensors are made up: plausible, full, positive
     definite, triangle inequality met, not KUKA's. Written for bench/derivatives_bench.cpp, which
     also times it generated with SNAP_ANGLES 1e-4 (bench/CMakeLists.txt). -->
<robot name="arm7_iiwa">
  <link name="base_link">
  </link>
  <joint name="joint_a1" type="revolute">
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" effort="320" velocity="1.4835"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0 -0.03 0.12" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.0333" ixy="0.00012" ixz="-0.00021" iyy="0.033" iyz="0.0032" izz="0.0123"/>
    </inertial>
  </link>
  <joint name="joint_a2" type="revolute">
    <origin xyz="0 0 0.2025" rpy="1.5708 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" effort="320" velocity="1.4835"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0.0003 0.059 0.042" rpy="0 0 0"/>
      <mass value="3.9"/>
      <inertia ixx="0.0305" ixy="-0.00018" ixz="9e-05" iyy="0.011" iyz="0.0029" izz="0.0304"/>
    </inertial>
  </link>
  <joint name="joint_a3" type="revolute">
    <origin xyz="0 0.2045 0" rpy="-1.5708 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" effort="176" velocity="1.7453"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0 0.03 0.13" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.025" ixy="8e-05" ixz="0.00015" iyy="0.0238" iyz="-0.0021" izz="0.0076"/>
    </inertial>
  </link>
  <joint name="joint_a4" type="revolute">
    <origin xyz="0 0 0.2155" rpy="1.5708 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" effort="176" velocity="1.3090"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0 0.067 0.034" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.017" ixy="0.00011" ixz="-6e-05" iyy="0.0064" iyz="0.0019" izz="0.0164"/>
    </inertial>
  </link>
  <joint name="joint_a5" type="revolute">
    <origin xyz="0 0.1845 0" rpy="-1.5708 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" effort="110" velocity="2.2689"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0.0001 0.021 0.076" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.0101" ixy="-4e-05" ixz="7e-05" iyy="0.0087" iyz="-0.0011" izz="0.0045"/>
    </inertial>
  </link>
  <joint name="joint_a6" type="revolute">
    <origin xyz="0 0 0.2155" rpy="1.5708 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="2.3562"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0 0.0006 0.0004" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.0049" ixy="3e-05" ixz="-2e-05" iyy="0.0036" iyz="0.00021" izz="0.0047"/>
    </inertial>
  </link>
  <joint name="joint_a7" type="revolute">
    <origin xyz="0 0.081 0" rpy="-1.5708 0 0"/>
    <parent link="link_6"/>
    <child link="link_7"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543" upper="3.0543" effort="40" velocity="2.3562"/>
  </joint>
  <link name="link_7">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.001" ixy="4e-06" ixz="6e-06" iyy="0.001" iyz="-3e-06" izz="0.0006"/>
    </inertial>
  </link>
</robot>
