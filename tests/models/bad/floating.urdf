<?xml version="1.0"?>
<!-- the floating joint j1 is written out with massless links j1_tx_frame, ...: a link of that name already exists -->
<robot name="bad">
  <link name="base"/>
  <link name="j1_tx_frame"/>
  <link name="a">
    <inertial><mass value="1.0"/><inertia ixx="0.1" iyy="0.1" izz="0.1"/></inertial>
  </link>
  <joint name="j1" type="floating">  <!-- error -->
    <parent link="base"/><child link="a"/>
  </joint>
  <joint name="hold" type="fixed"><parent link="base"/><child link="j1_tx_frame"/></joint>
</robot>
