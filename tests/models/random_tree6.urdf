<?xml version="1.0"?>
<!-- random-urdf.py: seed 103, dof 6, 3D, prismatic fraction 0.34, branches 2, fixed fraction 0.2, shuffled -->
<robot name="random_s103_n6">
  <joint name="joint_1" type="continuous">
    <origin xyz="0.154669098 0.00792291447 0.260538216"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0.30694547 -0.881644855 0.358450593"/>
    <dynamics damping="1.66559489" friction="0.131163861"/>
  </joint>
  <joint name="joint_7" type="prismatic">
    <origin xyz="-0.172402316 0.344617423 -0.0313073194" rpy="1.66642612 -2.81287858 -1.38794067"/>
    <parent link="link_6"/>
    <child link="link_7"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.107002485" upper="0.0753817711" effort="100" velocity="1"/>
    <dynamics damping="0.581515899" friction="0.66264766"/>
  </joint>
  <link name="base_link">
    <inertial>
      <origin xyz="-0.109370024 0.0629005002 0.108544313" rpy="0.738709554 -2.60079222 -1.8688091"/>
      <mass value="9.62559103"/>
      <inertia ixx="0.0493081803" ixy="0.000952029844" ixz="-0.00926960731" iyy="0.0409860574" iyz="-0.00756428349" izz="0.057593503"/>
    </inertial>
  </link>
  <joint name="joint_6" type="continuous">
    <origin xyz="0.0342350311 0.0918692652 -0.29015165" rpy="-2.22993443 -0.93695461 1.89183722"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="0 0 -1"/>
    <dynamics damping="0.867422819" friction="0.767631092"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0.0907111752 0.191713855 0.177434219" rpy="-2.46838484 -1.33543656 0.709882332"/>
      <mass value="7.98355361"/>
      <inertia ixx="0.0566859032" ixy="0.00237292208" ixz="0.00355769557" iyy="0.0427397621" iyz="-0.00615914412" izz="0.0477972846"/>
    </inertial>
  </link>
  <joint name="joint_2" type="continuous">
    <parent link="base_link"/>
    <child link="link_2"/>
    <axis xyz="-0.618221235 -0.570239294 -0.540952541"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="-0.00520661966 -0.146527969 0.0589176912" rpy="1.56050979 2.16670732 0.764493269"/>
      <mass value="1.97455509"/>
      <inertia ixx="0.00940978735" ixy="-0.000999714979" ixz="-0.00110612194" iyy="0.00684766028" iyz="0.000981464512" izz="0.00755251871"/>
    </inertial>
  </link>
  <joint name="joint_5" type="prismatic">
    <origin xyz="-0.0686544224 -0.186463764 -0.37292187" rpy="1.93987097 -0.305870361 1.87683911"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="-0.747206081 0.419441656 0.515511173"/>
    <limit lower="-0.189035432" upper="0.294653912" effort="100" velocity="1"/>
  </joint>
  <link name="link_4">
  </link>
  <joint name="joint_3" type="revolute">
    <parent link="base_link"/>
    <child link="link_3"/>
    <axis xyz="0.493811906 0.309063826 0.812791088"/>
    <limit lower="-1.02751118" upper="0.847985903" effort="100" velocity="5"/>
    <dynamics damping="0.912027468" friction="0.39662116"/>
  </joint>
  <joint name="joint_4" type="fixed">
    <origin xyz="0.187175269 -0.0716807042 0.259741087" rpy="1.70522655 1.95980859 0.61027637"/>
    <parent link="link_3"/>
    <child link="link_4"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0.0671047836 -0.150306246 0.165213745" rpy="1.67220196 -2.54284361 -0.733110789"/>
      <mass value="5.22559387"/>
      <inertia ixx="0.0411296636" ixy="0.00260985868" ixz="-0.00106695126" iyy="0.0398569104" iyz="0.00742614916" izz="0.0189370543"/>
    </inertial>
  </link>
  <link name="link_7">
    <inertial>
      <origin xyz="0.15119711 0.151890192 0.0862896671" rpy="-1.41493998 0.384321378 2.32111704"/>
      <mass value="3.4221632"/>
      <inertia ixx="0.0227895847" ixy="-0.000428868668" ixz="0.00653051353" iyy="0.0248089973" iyz="0.0020534453" izz="0.00347781959"/>
    </inertial>
  </link>
  <link name="link_5">
    <inertial>
      <origin xyz="0.0830471774 -0.0493457858 -0.153063422" rpy="1.11384865 0.933242818 0.604505079"/>
      <mass value="6.67107012"/>
      <inertia ixx="0.0307487333" ixy="0.000251664995" ixz="0.00387942866" iyy="0.0433528191" iyz="0.0110087449" izz="0.027480687"/>
    </inertial>
  </link>
  <link name="link_2">
    <inertial>
      <origin xyz="-0.104892285 -0.11245926 0.173749853" rpy="-2.1736486 -2.61121923 1.06817889"/>
      <mass value="2.76575928"/>
      <inertia ixx="0.0276574393" ixy="0.000749369044" ixz="-0.00455687365" iyy="0.0152720045" iyz="-0.00204780991" izz="0.018755024"/>
    </inertial>
  </link>
</robot>
