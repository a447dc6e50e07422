<?xml version="1.0"?>
<robot name="mimic_of_fixed">
  <link name="base"/>
  <link name="a"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial></link>
  <link name="c"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial></link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="a"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="a"/><child link="b"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="b"/><child link="c"/>
    <axis xyz="0 0 1"/>
    <mimic joint="j2" multiplier="1"/> <!-- error -->
  </joint>
</robot>
