<?xml version="1.0"?>
<!-- random-urdf.py: seed 5, dof 7, 3D, prismatic fraction 0, branches 0, fixed fraction 0 -->
<robot name="random_s5_n7">
  <link name="base_link">
  </link>
  <joint name="joint_1" type="revolute">
    <origin xyz="-0.389508648 -0.22661616 -0.176414107" rpy="2.61597512 1.66960225 -2.13876981"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0.643081277 0.765207597 0.0300633596"/>
    <limit lower="-0.692892883" upper="0.814184574" effort="100" velocity="5"/>
    <dynamics damping="1.96484222" friction="0.872407765"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0.157496671 -0.0804844409 -0.0555240261" rpy="-2.09885999 -2.22612056 -2.73230776"/>
      <mass value="3.03519064"/>
      <inertia ixx="0.0219172621" ixy="0.00496159213" ixz="-0.00308976737" iyy="0.0278047817" iyz="-0.000429244632" izz="0.0296444433"/>
    </inertial>
  </link>
  <joint name="joint_2" type="revolute">
    <origin xyz="0.0824879979 -0.397293505 0.1423474" rpy="-1.01852406 -1.19406953 2.00130809"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="-0.904359639 -0.171440951 0.390821754"/>
    <limit lower="-0.942996299" upper="0.585501394" effort="100" velocity="5"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="-0.181309153 -0.127632205 0.18207196" rpy="-1.90681058 1.60683927 2.69960399"/>
      <mass value="0.42408252"/>
      <inertia ixx="0.00232469387" ixy="0.000165984357" ixz="-6.16124866e-05" iyy="0.00240648184" iyz="-0.000926670037" izz="0.0037029772"/>
    </inertial>
  </link>
  <joint name="joint_3" type="revolute">
    <origin xyz="-0.12449455 -0.116165436 0.0197614566" rpy="1.73166481 -2.46267645 1.56073102"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0.351350244 -0.426374209 0.833521469"/>
    <limit lower="-1.4888892" upper="1.41624131" effort="100" velocity="5"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0.0756698349 0.198690726 -0.135388214" rpy="-2.83653041 3.05802069 0.210679861"/>
      <mass value="3.53160336"/>
      <inertia ixx="0.0207308195" ixy="-0.00944417139" ixz="-0.000776934308" iyy="0.0231617839" iyz="-0.00196139534" izz="0.0261942035"/>
    </inertial>
  </link>
  <joint name="joint_4" type="continuous">
    <origin xyz="-0.210130717 0.0751681766 0.261036409" rpy="-0.278564383 -0.491613497 -2.7915738"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="0.2238146 0.954105991 0.198969301"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0.137893559 -0.0820748295 -0.0187380346" rpy="3.1371941 2.21326881 2.99084377"/>
      <mass value="1.47960391"/>
      <inertia ixx="0.0130049338" ixy="0.00010481574" ixz="0.00254180863" iyy="0.0149248296" iyz="0.000359540617" izz="0.0142254748"/>
    </inertial>
  </link>
  <joint name="joint_5" type="continuous">
    <origin xyz="-0.00947280116 0.183604016 -0.0167660399" rpy="-1.31304362 -0.604508933 -2.22106603"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0.948791149 -0.0693490214 -0.3081981"/>
    <dynamics damping="0.178274833" friction="0.272310134"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="-0.0546272947 0.0817878296 -0.0876591777" rpy="-0.0899423913 1.69487336 1.19935299"/>
      <mass value="7.86378592"/>
      <inertia ixx="0.0613981993" ixy="-0.00841977758" ixz="-0.0128941352" iyy="0.0639911199" iyz="0.010588291" izz="0.0599649423"/>
    </inertial>
  </link>
  <joint name="joint_6" type="revolute">
    <origin xyz="0.356438043 0.119753719 0.0645286611"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="-0.61802768 -0.764938073 0.181415356"/>
    <limit lower="-1.02884458" upper="1.69643892" effort="100" velocity="5"/>
    <dynamics damping="1.28812615" friction="0.737827353"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0.0117360323 -0.133530953 0.134648113" rpy="2.74815022 -0.143012003 1.20276242"/>
      <mass value="8.31624895"/>
      <inertia ixx="0.0739763756" ixy="-0.014212303" ixz="0.010756069" iyy="0.0687737724" iyz="-0.0108287878" izz="0.0636841849"/>
    </inertial>
  </link>
  <joint name="joint_7" type="continuous">
    <origin xyz="0.18428274 -0.262538596 0.224297303" rpy="0.507966003 1.04022047 -0.49767835"/>
    <parent link="link_6"/>
    <child link="link_7"/>
    <axis xyz="0.154528937 -0.987510576 -0.0307192277"/>
    <dynamics damping="0.882136831" friction="0.650117063"/>
  </joint>
  <link name="link_7">
    <inertial>
      <origin xyz="-0.0730596633 -0.127381115 -0.122655959" rpy="-2.91754966 -0.217837006 -0.752104504"/>
      <mass value="2.34657401"/>
      <inertia ixx="0.0153241856" ixy="0.00188828567" ixz="0.00204896533" iyy="0.00911215393" iyz="-4.89424398e-05" izz="0.00866883689"/>
    </inertial>
  </link>
</robot>
