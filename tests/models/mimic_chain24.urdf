<?xml version="1.0"?>
<!-- A planar chain of 22 revolute joints with two fingers at its end: j5 = -j4 + 0.3 and
     finger_r = finger_l, so 22 of 24 coordinates, past the size at which forward
     dynamics and the derivatives are emitted as loops. mimic_chain24_full.urdf is the
     same file without the <mimic> elements. mimic_joint_test. -->
<robot name="mimic_chain24">
  <link name="base"/>
  <link name="l1"><inertial><origin xyz="0 0 0.05"/><mass value="0.98"/><inertia ixx="0.0105" iyy="0.0124" izz="0.002"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0 0 0.05"/><mass value="0.96"/><inertia ixx="0.0110" iyy="0.0128" izz="0.002"/></inertial></link>
  <link name="l3"><inertial><origin xyz="0 0 0.05"/><mass value="0.94"/><inertia ixx="0.0115" iyy="0.0132" izz="0.002"/></inertial></link>
  <link name="l4"><inertial><origin xyz="0 0 0.05"/><mass value="0.92"/><inertia ixx="0.0120" iyy="0.0136" izz="0.002"/></inertial></link>
  <link name="l5"><inertial><origin xyz="0 0 0.05"/><mass value="0.90"/><inertia ixx="0.0125" iyy="0.0140" izz="0.002"/></inertial></link>
  <link name="l6"><inertial><origin xyz="0 0 0.05"/><mass value="0.88"/><inertia ixx="0.0130" iyy="0.0144" izz="0.002"/></inertial></link>
  <link name="l7"><inertial><origin xyz="0 0 0.05"/><mass value="0.86"/><inertia ixx="0.0135" iyy="0.0148" izz="0.002"/></inertial></link>
  <link name="l8"><inertial><origin xyz="0 0 0.05"/><mass value="0.84"/><inertia ixx="0.0140" iyy="0.0152" izz="0.002"/></inertial></link>
  <link name="l9"><inertial><origin xyz="0 0 0.05"/><mass value="0.82"/><inertia ixx="0.0145" iyy="0.0156" izz="0.002"/></inertial></link>
  <link name="l10"><inertial><origin xyz="0 0 0.05"/><mass value="0.80"/><inertia ixx="0.0150" iyy="0.0160" izz="0.002"/></inertial></link>
  <link name="l11"><inertial><origin xyz="0 0 0.05"/><mass value="0.78"/><inertia ixx="0.0155" iyy="0.0164" izz="0.002"/></inertial></link>
  <link name="l12"><inertial><origin xyz="0 0 0.05"/><mass value="0.76"/><inertia ixx="0.0160" iyy="0.0168" izz="0.002"/></inertial></link>
  <link name="l13"><inertial><origin xyz="0 0 0.05"/><mass value="0.74"/><inertia ixx="0.0165" iyy="0.0172" izz="0.002"/></inertial></link>
  <link name="l14"><inertial><origin xyz="0 0 0.05"/><mass value="0.72"/><inertia ixx="0.0170" iyy="0.0176" izz="0.002"/></inertial></link>
  <link name="l15"><inertial><origin xyz="0 0 0.05"/><mass value="0.70"/><inertia ixx="0.0175" iyy="0.0180" izz="0.002"/></inertial></link>
  <link name="l16"><inertial><origin xyz="0 0 0.05"/><mass value="0.68"/><inertia ixx="0.0180" iyy="0.0184" izz="0.002"/></inertial></link>
  <link name="l17"><inertial><origin xyz="0 0 0.05"/><mass value="0.66"/><inertia ixx="0.0185" iyy="0.0188" izz="0.002"/></inertial></link>
  <link name="l18"><inertial><origin xyz="0 0 0.05"/><mass value="0.64"/><inertia ixx="0.0190" iyy="0.0192" izz="0.002"/></inertial></link>
  <link name="l19"><inertial><origin xyz="0 0 0.05"/><mass value="0.62"/><inertia ixx="0.0195" iyy="0.0196" izz="0.002"/></inertial></link>
  <link name="l20"><inertial><origin xyz="0 0 0.05"/><mass value="0.60"/><inertia ixx="0.0200" iyy="0.0200" izz="0.002"/></inertial></link>
  <link name="l21"><inertial><origin xyz="0 0 0.05"/><mass value="0.58"/><inertia ixx="0.0205" iyy="0.0204" izz="0.002"/></inertial></link>
  <link name="l22"><inertial><origin xyz="0 0 0.05"/><mass value="0.56"/><inertia ixx="0.0210" iyy="0.0208" izz="0.002"/></inertial></link>
  <link name="finger_l_link"><inertial><origin xyz="0 0 0.02"/><mass value="0.05"/><inertia ixx="0.00002" iyy="0.00002" izz="0.00001"/></inertial></link>
  <link name="finger_r_link"><inertial><origin xyz="0 0 0.02"/><mass value="0.05"/><inertia ixx="0.00002" iyy="0.00002" izz="0.00001"/></inertial></link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="l4"/><child link="l5"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
    <mimic joint="j4" multiplier="-1" offset="0.3"/>
  </joint>
  <joint name="j6" type="revolute">
    <parent link="l5"/><child link="l6"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j7" type="revolute">
    <parent link="l6"/><child link="l7"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j8" type="revolute">
    <parent link="l7"/><child link="l8"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j9" type="revolute">
    <parent link="l8"/><child link="l9"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j10" type="revolute">
    <parent link="l9"/><child link="l10"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j11" type="revolute">
    <parent link="l10"/><child link="l11"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j12" type="revolute">
    <parent link="l11"/><child link="l12"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j13" type="revolute">
    <parent link="l12"/><child link="l13"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j14" type="revolute">
    <parent link="l13"/><child link="l14"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j15" type="revolute">
    <parent link="l14"/><child link="l15"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j16" type="revolute">
    <parent link="l15"/><child link="l16"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j17" type="revolute">
    <parent link="l16"/><child link="l17"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j18" type="revolute">
    <parent link="l17"/><child link="l18"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j19" type="revolute">
    <parent link="l18"/><child link="l19"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j20" type="revolute">
    <parent link="l19"/><child link="l20"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j21" type="revolute">
    <parent link="l20"/><child link="l21"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="j22" type="revolute">
    <parent link="l21"/><child link="l22"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="finger_l" type="prismatic">
    <parent link="l22"/><child link="finger_l_link"/>
    <origin xyz="0 0 0.1"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="finger_r" type="prismatic">
    <parent link="l22"/><child link="finger_r_link"/>
    <origin xyz="0 0 0.1"/><axis xyz="-1 0 0"/>
    <mimic joint="finger_l"/>
  </joint>
</robot>
