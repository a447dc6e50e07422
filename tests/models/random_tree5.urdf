<?xml version="1.0"?>
<!-- random-urdf.py: seed 101, dof 5, 3D, prismatic fraction 0.4, branches 1, fixed fraction 0.2, shuffled -->
<robot name="random_s101_n5">
  <link name="link_1">
    <inertial>
      <origin xyz="0.0720587979 0.0659164454 0.152978627" rpy="-0.661977978 -0.7585166 -0.484012412"/>
      <mass value="3.39507702"/>
      <inertia ixx="0.0105920266" ixy="-0.00176305781" ixz="0.00297269219" iyy="0.0155911041" iyz="0.000751750684" izz="0.00960121706"/>
    </inertial>
  </link>
  <joint name="joint_6" type="prismatic">
    <origin xyz="-0.132516086 0.349579424 -0.169478861" rpy="1.12397042 2.47658106 -0.623312475"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.283427036" upper="0.0870315363" effort="100" velocity="1"/>
    <dynamics damping="0.684996488" friction="0.369933337"/>
  </joint>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.845162095" upper="1.04977246" effort="100" velocity="5"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0.0194147126 0.075682196 -0.0598501549" rpy="-2.7803514 -1.3906542 2.03890368"/>
      <mass value="8.94600425"/>
      <inertia ixx="0.0480825254" ixy="-0.00718525935" ixz="-0.0143494889" iyy="0.058153846" iyz="-0.0188830244" izz="0.038268603"/>
    </inertial>
  </link>
  <link name="link_3">
    <inertial>
      <origin xyz="0.0733826157 -0.197620911 -0.166375464" rpy="-2.94057514 -0.96908452 2.80291905"/>
      <mass value="3.75528683"/>
      <inertia ixx="0.0193077469" ixy="0.000185569331" ixz="0.00232476458" iyy="0.0203463073" iyz="0.000238169447" izz="0.0166480924"/>
    </inertial>
  </link>
  <joint name="joint_5" type="continuous">
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0.42640871 -0.000103551144 0.904530597"/>
    <dynamics damping="1.96206274" friction="0.901050374"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0.0183366732 -0.0726604453 0.0703612992" rpy="1.47513287 -1.62908915 -0.407619573"/>
      <mass value="4.58435764"/>
      <inertia ixx="0.0337691329" ixy="-0.00024141249" ixz="-0.0001919453" iyy="0.0331151268" iyz="0.000184120868" izz="0.0336166246"/>
    </inertial>
  </link>
  <joint name="joint_3" type="prismatic">
    <parent link="link_1"/>
    <child link="link_3"/>
    <axis xyz="0.49242682 0.70882646 0.505055321"/>
    <limit lower="-0.262310315" upper="0.221216927" effort="100" velocity="1"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0.0277500243 0.121707461 -0.104590777" rpy="-1.42473515 1.00787379 0.328843601"/>
      <mass value="3.32772106"/>
      <inertia ixx="0.0186920249" ixy="0.000311001298" ixz="-0.00497421211" iyy="0.0242451657" iyz="0.00786134115" izz="0.0211051526"/>
    </inertial>
  </link>
  <joint name="joint_2" type="fixed">
    <origin xyz="0.135148134 -0.394785119 -0.0287156748" rpy="0.220436573 -0.970663008 -3.00420352"/>
    <parent link="link_1"/>
    <child link="link_2"/>
  </joint>
  <link name="base_link">
  </link>
  <link name="link_2">
  </link>
  <joint name="joint_4" type="continuous">
    <origin xyz="0.27086051 -0.304902347 0.16457961" rpy="1.72460124 1.94311803 1.83616146"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="1 0 0"/>
  </joint>
</robot>
