<?xml version="1.0"?>
<!-- a planar joint's axis (the plane's normal) must be x, y or z -->
<robot name="bad">
  <link name="base"/>
  <link name="a">
    <inertial><mass value="1.0"/><inertia ixx="0.1" iyy="0.1" izz="0.1"/></inertial>
  </link>
  <joint name="j1" type="planar">  <!-- error -->
    <parent link="base"/><child link="a"/>
    <axis xyz="0 0.6 0.8"/>
  </joint>
</robot>
