<?xml version="1.0"?>
<!-- random-urdf.py: seed 102, dof 7, 3D, prismatic fraction 0.3, branches 2, fixed fraction 0.3, shuffled -->
<robot name="random_s102_n7">
  <!-- add_mimics.py --every 2 --seed 3: 2 mimic joints -->
  <joint name="joint_9" type="revolute">
    <origin xyz="-0.0484890664 0.337197711 0.175216029" rpy="-1.60189578 0.536019584 -2.07012708" />
    <parent link="link_8" />
    <child link="link_9" />
    <axis xyz="0.0517433973 -0.123824105 -0.990954193" />
    <limit lower="-1.57550602" upper="0.597004648" effort="100" velocity="5" />
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0.10186883 0.183528904 -0.187617251" rpy="0.0418498253 0.354177035 0.617451009" />
      <mass value="5.91038588" />
      <inertia ixx="0.0286101907" ixy="0.00676614304" ixz="-0.0121241838" iyy="0.0403995762" iyz="0.00302066115" izz="0.047595374" />
    </inertial>
  </link>
  <joint name="joint_6" type="prismatic">
    <origin xyz="-0.181666803 0.322258852 0.302374916" rpy="1.26451564 2.88525833 0.335823116" />
    <parent link="link_5" />
    <child link="link_6" />
    <axis xyz="1 0 0" />
    <limit lower="-0.112281818" upper="0.212158453" effort="100" velocity="1" />
    <dynamics damping="0.304835182" friction="0.0674835198" />
    <mimic joint="joint_5" multiplier="-0.395" offset="0.05" />
  </joint>
  <joint name="joint_4" type="continuous">
    <origin xyz="0.113895403 -0.218520872 -0.325697273" rpy="-2.07317045 1.82298228 -0.693323847" />
    <parent link="base_link" />
    <child link="link_4" />
    <axis xyz="0.327162242 0.925308207 -0.191753982" />
  </joint>
  <joint name="joint_5" type="prismatic">
    <origin xyz="-0.351681008 -0.249205353 0.359821355" rpy="-2.24881948 -0.306481164 0.639279256" />
    <parent link="link_4" />
    <child link="link_5" />
    <axis xyz="0.720905064 -0.683237076 -0.116116268" />
    <limit lower="-0.0713736803" upper="0.163398026" effort="100" velocity="1" />
    <dynamics damping="0.276522826" friction="0.00903818951" />
  </joint>
  <link name="base_link">
  </link>
  <link name="link_2">
    <inertial>
      <origin xyz="-0.131193238 -0.171032146 0.143224408" rpy="2.4047769 -0.725893269 -1.54112079" />
      <mass value="9.1669376" />
      <inertia ixx="0.079730383" ixy="-0.0118135219" ixz="0.0156960017" iyy="0.0839628058" iyz="0.010004492" izz="0.0688550119" />
    </inertial>
  </link>
  <link name="link_1">
    <inertial>
      <origin xyz="0.163029691 -0.133196749 -0.117055321" rpy="0.558015577 0.82559734 -0.422001723" />
      <mass value="2.61510928" />
      <inertia ixx="0.00649909167" ixy="0.00128385616" ixz="-0.00391915201" iyy="0.00992377658" iyz="0.00177088123" izz="0.00976639269" />
    </inertial>
  </link>
  <link name="link_4">
    <inertial>
      <origin xyz="0.0552346859 -0.0100789842 0.134710566" rpy="-1.41976346 1.74973678 1.42941291" />
      <mass value="0.27461906" />
      <inertia ixx="0.000378054013" ixy="-3.19757872e-05" ixz="-7.69224436e-05" iyy="0.00112694095" iyz="-3.37426582e-05" izz="0.00109420022" />
    </inertial>
  </link>
  <link name="link_9">
    <inertial>
      <origin xyz="-0.0533617736 0.142941216 0.157143428" rpy="1.49055109 -1.29292545 -1.10262477" />
      <mass value="3.46890049" />
      <inertia ixx="0.0104656175" ixy="-0.00243539226" ixz="0.00316077094" iyy="0.0119645875" iyz="0.00418257936" izz="0.0145453827" />
    </inertial>
  </link>
  <link name="link_6">
    <inertial>
      <origin xyz="0.185742472 -0.10394079 -0.00655928054" rpy="-1.85262989 -2.45601929 1.19671454" />
      <mass value="1.93324556" />
      <inertia ixx="0.0247120474" ixy="-0.00147479971" ixz="-0.00253507415" iyy="0.0151278548" iyz="-0.000193508086" izz="0.0133066116" />
    </inertial>
  </link>
  <joint name="joint_7" type="fixed">
    <origin xyz="-0.0103686539 0.15421953 -0.32892495" rpy="-2.79922035 1.17825919 3.10235285" />
    <parent link="link_6" />
    <child link="link_7" />
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0.0973250499 -0.119388345 -0.0138962144" rpy="1.92692582 2.07181692 -0.23655378" />
      <mass value="1.67592952" />
      <inertia ixx="0.00626162808" ixy="-0.00199791462" ixz="0.000887674938" iyy="0.00706603433" iyz="0.00098411309" izz="0.00923583372" />
    </inertial>
  </link>
  <link name="link_7">
    <inertial>
      <origin xyz="0.139135849 -0.0437470792 -0.0237427735" rpy="-0.320058494 -0.755527343 1.96632729" />
      <mass value="4.63183055" />
      <inertia ixx="0.0596578845" ixy="-0.00240366017" ixz="-0.000417791442" iyy="0.0672575972" iyz="0.00206519539" izz="0.0594879716" />
    </inertial>
  </link>
  <joint name="joint_2" type="revolute">
    <origin xyz="-0.0475331607 0.13494312 0.311054404" rpy="2.04238556 0.874840307 -0.187654347" />
    <parent link="base_link" />
    <child link="link_2" />
    <axis xyz="-0.762456 0.263005048 0.59117611" />
    <limit lower="-1.41390131" upper="1.614522" effort="100" velocity="5" />
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0.352088739 -0.229527555 -0.0417343486" rpy="1.0221551 -1.7541849 -0.534975793" />
    <parent link="link_2" />
    <child link="link_3" />
    <axis xyz="0 0 -1" />
    <limit lower="-1.65512968" upper="0.620975017" effort="100" velocity="5" />
    <dynamics damping="0.300398471" friction="0.118858164" />
    <mimic joint="joint_2" multiplier="0.586" offset="0.05" />
  </joint>
  <joint name="joint_1" type="fixed">
    <origin xyz="0.000832765326 -0.222380235 0.0243273766" rpy="-2.22831876 0.760903878 0.817863123" />
    <parent link="base_link" />
    <child link="link_1" />
  </joint>
  <link name="link_8">
    <inertial>
      <origin xyz="-0.112460651 0.0720006424 0.128531627" rpy="2.0029148 1.18812977 3.00583827" />
      <mass value="8.60897844" />
      <inertia ixx="0.0675951579" ixy="-0.0127441847" ixz="0.00622284917" iyy="0.0760729862" iyz="-0.0110197914" izz="0.0471513296" />
    </inertial>
  </link>
  <joint name="joint_8" type="continuous">
    <origin xyz="-0.215403484 -0.142022299 0.243066873" rpy="1.53266753 1.97485274 1.14254861" />
    <parent link="link_7" />
    <child link="link_8" />
    <axis xyz="0.26481548 0.541539878 -0.797876759" />
    <dynamics damping="0.170254456" friction="0.860015568" />
  </joint>
</robot>
