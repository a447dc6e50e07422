<?xml version="1.0"?>
<!-- A hinge whose link has its centre of mass on the axis and a negative moment about
     it: M(q) = izz < 0, so even inertia lenient must refuse it. -->
<robot name="indefinite_inertia">
  <link name="base"/>
  <link name="wheel">
    <inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="-0.005" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="spin" type="continuous"><parent link="base"/><child link="wheel"/><axis xyz="0 0 1"/></joint>
</robot>
