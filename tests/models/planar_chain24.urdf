<?xml version="1.0"?>
<!-- bench/make_chain_urdf 24: the planar chain of the scaling benchmarks -->
<robot name="chain24">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.155 0 0"/>
      <mass value="1.05"/>
      <inertia ixx="0.0010500000000000002" ixy="0" ixz="0" iyy="0.0094587500000000019" iyz="0" izz="0.0094587500000000019"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.16 0 0"/>
      <mass value="1.1000000000000001"/>
      <inertia ixx="0.0011000000000000001" ixy="0" ixz="0" iyy="0.010486666666666668" iyz="0" izz="0.010486666666666668"/>
    </inertial>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="0.16499999999999998 0 0"/>
      <mass value="1.1499999999999999"/>
      <inertia ixx="0.00115" ixy="0" ixz="0" iyy="0.011586249999999996" iyz="0" izz="0.011586249999999996"/>
    </inertial>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0.16999999999999998 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0011999999999999999" ixy="0" ixz="0" iyy="0.012759999999999999" iyz="0" izz="0.012759999999999999"/>
    </inertial>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0.17499999999999999 0 0"/>
      <mass value="1.25"/>
      <inertia ixx="0.00125" ixy="0" ixz="0" iyy="0.014010416666666664" iyz="0" izz="0.014010416666666664"/>
    </inertial>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0.17999999999999999 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.0013000000000000002" ixy="0" ixz="0" iyy="0.015339999999999999" iyz="0" izz="0.015339999999999999"/>
    </inertial>
  </link>
  <link name="link7">
    <inertial>
      <origin xyz="0.185 0 0"/>
      <mass value="1.3500000000000001"/>
      <inertia ixx="0.0013500000000000001" ixy="0" ixz="0" iyy="0.016751249999999999" iyz="0" izz="0.016751249999999999"/>
    </inertial>
  </link>
  <link name="link8">
    <inertial>
      <origin xyz="0.19 0 0"/>
      <mass value="1.3999999999999999"/>
      <inertia ixx="0.0014" ixy="0" ixz="0" iyy="0.018246666666666665" iyz="0" izz="0.018246666666666665"/>
    </inertial>
  </link>
  <link name="link9">
    <inertial>
      <origin xyz="0.19500000000000001 0 0"/>
      <mass value="1.45"/>
      <inertia ixx="0.0014499999999999999" ixy="0" ixz="0" iyy="0.019828750000000003" iyz="0" izz="0.019828750000000003"/>
    </inertial>
  </link>
  <link name="link10">
    <inertial>
      <origin xyz="0.20000000000000001 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.021500000000000005" iyz="0" izz="0.021500000000000005"/>
    </inertial>
  </link>
  <link name="link11">
    <inertial>
      <origin xyz="0.20499999999999999 0 0"/>
      <mass value="1.55"/>
      <inertia ixx="0.0015500000000000002" ixy="0" ixz="0" iyy="0.023262916666666664" iyz="0" izz="0.023262916666666664"/>
    </inertial>
  </link>
  <link name="link12">
    <inertial>
      <origin xyz="0.20999999999999999 0 0"/>
      <mass value="1.6000000000000001"/>
      <inertia ixx="0.0016000000000000001" ixy="0" ixz="0" iyy="0.02512" iyz="0" izz="0.02512"/>
    </inertial>
  </link>
  <link name="link13">
    <inertial>
      <origin xyz="0.215 0 0"/>
      <mass value="1.6499999999999999"/>
      <inertia ixx="0.00165" ixy="0" ixz="0" iyy="0.027073749999999994" iyz="0" izz="0.027073749999999994"/>
    </inertial>
  </link>
  <link name="link14">
    <inertial>
      <origin xyz="0.22 0 0"/>
      <mass value="1.7000000000000002"/>
      <inertia ixx="0.0017000000000000001" ixy="0" ixz="0" iyy="0.029126666666666669" iyz="0" izz="0.029126666666666669"/>
    </inertial>
  </link>
  <link name="link15">
    <inertial>
      <origin xyz="0.22499999999999998 0 0"/>
      <mass value="1.75"/>
      <inertia ixx="0.00175" ixy="0" ixz="0" iyy="0.03128124999999999" iyz="0" izz="0.03128124999999999"/>
    </inertial>
  </link>
  <link name="link16">
    <inertial>
      <origin xyz="0.22999999999999998 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.0018000000000000002" ixy="0" ixz="0" iyy="0.03354" iyz="0" izz="0.03354"/>
    </inertial>
  </link>
  <link name="link17">
    <inertial>
      <origin xyz="0.23499999999999999 0 0"/>
      <mass value="1.8500000000000001"/>
      <inertia ixx="0.0018500000000000001" ixy="0" ixz="0" iyy="0.035905416666666662" iyz="0" izz="0.035905416666666662"/>
    </inertial>
  </link>
  <link name="link18">
    <inertial>
      <origin xyz="0.23999999999999999 0 0"/>
      <mass value="1.8999999999999999"/>
      <inertia ixx="0.0019" ixy="0" ixz="0" iyy="0.038379999999999991" iyz="0" izz="0.038379999999999991"/>
    </inertial>
  </link>
  <link name="link19">
    <inertial>
      <origin xyz="0.245 0 0"/>
      <mass value="1.9500000000000002"/>
      <inertia ixx="0.0019500000000000001" ixy="0" ixz="0" iyy="0.040966249999999996" iyz="0" izz="0.040966249999999996"/>
    </inertial>
  </link>
  <link name="link20">
    <inertial>
      <origin xyz="0.25 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.043666666666666666" iyz="0" izz="0.043666666666666666"/>
    </inertial>
  </link>
  <link name="link21">
    <inertial>
      <origin xyz="0.255 0 0"/>
      <mass value="2.0499999999999998"/>
      <inertia ixx="0.0020499999999999997" ixy="0" ixz="0" iyy="0.04648374999999999" iyz="0" izz="0.04648374999999999"/>
    </inertial>
  </link>
  <link name="link22">
    <inertial>
      <origin xyz="0.26000000000000001 0 0"/>
      <mass value="2.1000000000000001"/>
      <inertia ixx="0.0021000000000000003" ixy="0" ixz="0" iyy="0.049419999999999999" iyz="0" izz="0.049419999999999999"/>
    </inertial>
  </link>
  <link name="link23">
    <inertial>
      <origin xyz="0.26500000000000001 0 0"/>
      <mass value="2.1500000000000004"/>
      <inertia ixx="0.0021500000000000004" ixy="0" ixz="0" iyy="0.052477916666666673" iyz="0" izz="0.052477916666666673"/>
    </inertial>
  </link>
  <link name="link24">
    <inertial>
      <origin xyz="0.27000000000000002 0 0"/>
      <mass value="2.2000000000000002"/>
      <inertia ixx="0.0022000000000000001" ixy="0" ixz="0" iyy="0.055660000000000008" iyz="0" izz="0.055660000000000008"/>
    </inertial>
  </link>
  <joint name="q1" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base"/>
    <child link="link1"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q2" type="continuous">
    <origin xyz="0.31 0 0" rpy="0 0 0"/>
    <parent link="link1"/>
    <child link="link2"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q3" type="continuous">
    <origin xyz="0.32000000000000001 0 0" rpy="0 0 0"/>
    <parent link="link2"/>
    <child link="link3"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q4" type="continuous">
    <origin xyz="0.32999999999999996 0 0" rpy="0 0 0"/>
    <parent link="link3"/>
    <child link="link4"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q5" type="continuous">
    <origin xyz="0.33999999999999997 0 0" rpy="0 0 0"/>
    <parent link="link4"/>
    <child link="link5"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q6" type="continuous">
    <origin xyz="0.34999999999999998 0 0" rpy="0 0 0"/>
    <parent link="link5"/>
    <child link="link6"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q7" type="continuous">
    <origin xyz="0.35999999999999999 0 0" rpy="0 0 0"/>
    <parent link="link6"/>
    <child link="link7"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q8" type="continuous">
    <origin xyz="0.37 0 0" rpy="0 0 0"/>
    <parent link="link7"/>
    <child link="link8"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q9" type="continuous">
    <origin xyz="0.38 0 0" rpy="0 0 0"/>
    <parent link="link8"/>
    <child link="link9"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q10" type="continuous">
    <origin xyz="0.39000000000000001 0 0" rpy="0 0 0"/>
    <parent link="link9"/>
    <child link="link10"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q11" type="continuous">
    <origin xyz="0.40000000000000002 0 0" rpy="0 0 0"/>
    <parent link="link10"/>
    <child link="link11"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q12" type="continuous">
    <origin xyz="0.40999999999999998 0 0" rpy="0 0 0"/>
    <parent link="link11"/>
    <child link="link12"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q13" type="continuous">
    <origin xyz="0.41999999999999998 0 0" rpy="0 0 0"/>
    <parent link="link12"/>
    <child link="link13"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q14" type="continuous">
    <origin xyz="0.42999999999999999 0 0" rpy="0 0 0"/>
    <parent link="link13"/>
    <child link="link14"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q15" type="continuous">
    <origin xyz="0.44 0 0" rpy="0 0 0"/>
    <parent link="link14"/>
    <child link="link15"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q16" type="continuous">
    <origin xyz="0.44999999999999996 0 0" rpy="0 0 0"/>
    <parent link="link15"/>
    <child link="link16"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q17" type="continuous">
    <origin xyz="0.45999999999999996 0 0" rpy="0 0 0"/>
    <parent link="link16"/>
    <child link="link17"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q18" type="continuous">
    <origin xyz="0.46999999999999997 0 0" rpy="0 0 0"/>
    <parent link="link17"/>
    <child link="link18"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q19" type="continuous">
    <origin xyz="0.47999999999999998 0 0" rpy="0 0 0"/>
    <parent link="link18"/>
    <child link="link19"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q20" type="continuous">
    <origin xyz="0.48999999999999999 0 0" rpy="0 0 0"/>
    <parent link="link19"/>
    <child link="link20"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q21" type="continuous">
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <parent link="link20"/>
    <child link="link21"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q22" type="continuous">
    <origin xyz="0.51000000000000001 0 0" rpy="0 0 0"/>
    <parent link="link21"/>
    <child link="link22"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q23" type="continuous">
    <origin xyz="0.52000000000000002 0 0" rpy="0 0 0"/>
    <parent link="link22"/>
    <child link="link23"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="q24" type="continuous">
    <origin xyz="0.53000000000000003 0 0" rpy="0 0 0"/>
    <parent link="link23"/>
    <child link="link24"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
