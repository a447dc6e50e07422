<?xml version="1.0"?>
<!-- make_humanoid_urdf.py --seed 44: fixed-base humanoid, 44 dof, axes along x/y/z, rpy 1.5708 = pi/2 rounded -->
<robot name="humanoid44">
  <link name="pelvis">
    <inertial>
      <origin xyz="-0.0404719 -0.0832119 -0.0338703" rpy="0 0 0"/>
      <mass value="9.81707"/>
      <inertia ixx="0.0888484" ixy="-0.00219615" ixz="0.00331703" iyy="0.067246" iyz="-0.000992008" izz="0.119857"/>
    </inertial>
  </link>
  <link name="imu_link">
    <inertial>
      <origin xyz="0.003141 -0.00197334 -0.000513746" rpy="0 0 0"/>
      <mass value="0.0450881"/>
      <inertia ixx="3.05566e-06" ixy="-2.74946e-09" ixz="-2.6733e-08" iyy="3.08095e-06" iyz="2.48732e-07" izz="5.47378e-06"/>
    </inertial>
  </link>
  <link name="left_hip_yaw_link">
    <inertial>
      <origin xyz="0.0073023 -0.0241701 -0.026783" rpy="0 0 0"/>
      <mass value="1.55739"/>
      <inertia ixx="0.00279808" ixy="-1.35525e-20" ixz="-5.42101e-20" iyy="0.00279808" iyz="4.06576e-20" izz="0.00279808"/>
    </inertial>
  </link>
  <link name="left_hip_roll_link">
    <inertial>
      <origin xyz="0.0310678 -0.0256378 -0.00629213" rpy="0 0 0"/>
      <mass value="1.65407"/>
      <inertia ixx="0.00233566" ixy="-1.89705e-05" ixz="-5.96735e-05" iyy="0.00283931" iyz="-2.24449e-06" izz="0.00283296"/>
    </inertial>
  </link>
  <link name="left_hip_pitch_link">
    <inertial>
      <origin xyz="-0.0210748 -0.0376947 0.0394275" rpy="0 0 0"/>
      <mass value="5.97274"/>
      <inertia ixx="0.080255" ixy="-0.000734318" ixz="0.00616269" iyy="0.0800344" iyz="0.00715745" izz="0.0208191"/>
    </inertial>
  </link>
  <link name="left_knee_link">
    <inertial>
      <origin xyz="0.0181484 0.0117479 -0.0371689" rpy="0 0 0"/>
      <mass value="3.72169"/>
      <inertia ixx="0.0449009" ixy="5.03705e-05" ixz="0.00488885" iyy="0.045584" iyz="-0.000358526" izz="0.01079"/>
    </inertial>
  </link>
  <link name="left_ankle_pitch_link">
    <inertial>
      <origin xyz="-0.0136497 -0.00227347 0.0112859" rpy="0 0 0"/>
      <mass value="0.852877"/>
      <inertia ixx="0.00080796" ixy="-2.40993e-07" ixz="6.19989e-06" iyy="0.00080813" iyz="-8.77192e-06" izz="0.00103346"/>
    </inertial>
  </link>
  <link name="left_ankle_roll_link">
    <inertial>
      <origin xyz="-0.0624557 -0.0255835 -0.00861084" rpy="0 0 0"/>
      <mass value="1.34778"/>
      <inertia ixx="0.00213159" ixy="-0.000404021" ixz="0.00051832" iyy="0.00610717" iyz="0.000119316" izz="0.0075275"/>
    </inertial>
  </link>
  <link name="left_sole_link">
    <inertial>
      <origin xyz="0.00267985 -0.000776448 -0.00163041" rpy="0 0 0"/>
      <mass value="0.00902918"/>
      <inertia ixx="1.22685e-07" ixy="3.10193e-25" ixz="-1.65436e-24" iyy="1.22685e-07" iyz="3.30872e-24" izz="1.22685e-07"/>
    </inertial>
  </link>
  <link name="right_hip_yaw_link">
    <inertial>
      <origin xyz="-0.0243891 -0.0036947 -0.0250139" rpy="0 0 0"/>
      <mass value="1.38346"/>
      <inertia ixx="0.00196138" ixy="-1.86347e-20" ixz="2.71051e-20" iyy="0.00196138" iyz="0" izz="0.00196138"/>
    </inertial>
  </link>
  <link name="right_hip_roll_link">
    <inertial>
      <origin xyz="0.0247547 0.00735494 -0.0126828" rpy="0 0 0"/>
      <mass value="1.84431"/>
      <inertia ixx="0.00323489" ixy="-3.00232e-05" ixz="-6.77926e-05" iyy="0.00393573" iyz="-2.89885e-06" izz="0.00393046"/>
    </inertial>
  </link>
  <link name="right_hip_pitch_link">
    <inertial>
      <origin xyz="0.0162714 0.0109327 -0.0721174" rpy="0 0 0"/>
      <mass value="6.17438"/>
      <inertia ixx="0.0879858" ixy="0.000755225" ixz="0.00953656" iyy="0.0889441" iyz="-0.00524346" izz="0.0231479"/>
    </inertial>
  </link>
  <link name="right_knee_link">
    <inertial>
      <origin xyz="-0.01826 -0.0334632 0.00266587" rpy="0 0 0"/>
      <mass value="3.73844"/>
      <inertia ixx="0.0461102" ixy="-0.000198651" ixz="0.00184052" iyy="0.0457927" iyz="0.00382735" izz="0.010745"/>
    </inertial>
  </link>
  <link name="right_ankle_pitch_link">
    <inertial>
      <origin xyz="-0.0111176 -0.0103069 -0.00374354" rpy="0 0 0"/>
      <mass value="0.85839"/>
      <inertia ixx="0.0008236" ixy="-9.52232e-08" ixz="3.1771e-06" iyy="0.000823763" iyz="-6.90385e-06" izz="0.0010539"/>
    </inertial>
  </link>
  <link name="right_ankle_roll_link">
    <inertial>
      <origin xyz="0.0590918 0.0114325 -0.0128895" rpy="0 0 0"/>
      <mass value="1.31225"/>
      <inertia ixx="0.00199012" ixy="0.000298222" ixz="-0.000656437" iyy="0.00567088" iyz="-0.000124246" izz="0.00689099"/>
    </inertial>
  </link>
  <link name="right_sole_link">
    <inertial>
      <origin xyz="0.00238558 0.00160521 -0.00131292" rpy="0 0 0"/>
      <mass value="0.00988325"/>
      <inertia ixx="1.60897e-07" ixy="-2.06795e-25" ixz="-3.30872e-24" iyy="1.60897e-07" iyz="0" izz="1.60897e-07"/>
    </inertial>
  </link>
  <link name="torso_yaw_link">
    <inertial>
      <origin xyz="0.00544119 -0.0515812 -0.0137882" rpy="0 0 0"/>
      <mass value="3.02005"/>
      <inertia ixx="0.0127478" ixy="0.000322397" ixz="-0.000194013" iyy="0.00838463" iyz="-0.000753131" izz="0.0158492"/>
    </inertial>
  </link>
  <link name="torso_pitch_link">
    <inertial>
      <origin xyz="-0.0395331 0.0183313 0.00650139" rpy="0 0 0"/>
      <mass value="14.7373"/>
      <inertia ixx="0.308642" ixy="-0.00440308" ixz="-0.0156056" iyy="0.263377" iyz="-0.00610955" izz="0.198303"/>
    </inertial>
  </link>
  <link name="neck_yaw_link">
    <inertial>
      <origin xyz="-0.0146087 0.014297 0.0202634" rpy="0 0 0"/>
      <mass value="0.578293"/>
      <inertia ixx="0.000447664" ixy="4.83406e-08" ixz="9.31476e-07" iyy="0.000447335" iyz="-6.48733e-06" izz="0.000322667"/>
    </inertial>
  </link>
  <link name="head_link">
    <inertial>
      <origin xyz="0.0271401 0.0185835 -0.00634599" rpy="0 0 0"/>
      <mass value="2.59166"/>
      <inertia ixx="0.0152561" ixy="-0.000223043" ixz="1.90519e-05" iyy="0.0167437" iyz="0.000307223" izz="0.0134913"/>
    </inertial>
  </link>
  <link name="camera_link">
    <inertial>
      <origin xyz="-0.00427723 0.0024262 -0.00652883" rpy="0 0 0"/>
      <mass value="0.188827"/>
      <inertia ixx="0.000220294" ixy="-2.68748e-05" ixz="-1.55989e-06" iyy="4.96055e-05" iyz="-1.0147e-05" izz="0.000223837"/>
    </inertial>
  </link>
  <link name="camera_optical_frame">
    <inertial>
      <origin xyz="-0.00060343 7.96193e-06 0.000768071" rpy="0 0 0"/>
      <mass value="0.000925872"/>
      <inertia ixx="1.32282e-08" ixy="1.03398e-25" ixz="2.06795e-25" iyy="1.32282e-08" iyz="0" izz="1.32282e-08"/>
    </inertial>
  </link>
  <link name="left_shoulder_pitch_link">
    <inertial>
      <origin xyz="0.0103201 0.0109078 -0.0102799" rpy="0 0 0"/>
      <mass value="1.34628"/>
      <inertia ixx="0.00207489" ixy="-3.38813e-21" ixz="0" iyy="0.00207489" iyz="2.71051e-20" izz="0.00207489"/>
    </inertial>
  </link>
  <link name="left_shoulder_roll_link">
    <inertial>
      <origin xyz="-0.0295655 0.0180734 -0.0280817" rpy="0 0 0"/>
      <mass value="1.22249"/>
      <inertia ixx="0.00257903" ixy="-1.09852e-06" ixz="-1.87469e-05" iyy="0.0025782" iyz="-2.71223e-05" izz="0.00211693"/>
    </inertial>
  </link>
  <link name="left_shoulder_yaw_link">
    <inertial>
      <origin xyz="0.0184418 -0.0148408 -0.00846585" rpy="0 0 0"/>
      <mass value="1.44515"/>
      <inertia ixx="0.00538384" ixy="-2.56596e-06" ixz="-1.98291e-05" iyy="0.00531598" iyz="-0.000525161" izz="0.00132562"/>
    </inertial>
  </link>
  <link name="left_elbow_link">
    <inertial>
      <origin xyz="-0.0117724 -0.018335 -0.0339961" rpy="0 0 0"/>
      <mass value="1.19722"/>
      <inertia ixx="0.00643792" ixy="5.37444e-05" ixz="-0.000431975" iyy="0.00640132" iyz="0.000603428" izz="0.00162628"/>
    </inertial>
  </link>
  <link name="left_wrist_yaw_link">
    <inertial>
      <origin xyz="-0.0113454 -0.0017455 0.0183846" rpy="0 0 0"/>
      <mass value="0.588551"/>
      <inertia ixx="0.000471721" ixy="4.78027e-07" ixz="-5.10231e-06" iyy="0.000470772" iyz="1.22536e-05" izz="0.00034113"/>
    </inertial>
  </link>
  <link name="left_wrist_pitch_link">
    <inertial>
      <origin xyz="-0.000109567 -0.00364209 -0.00101176" rpy="0 0 0"/>
      <mass value="0.298342"/>
      <inertia ixx="0.000100905" ixy="-1.1601e-07" ixz="1.44861e-06" iyy="0.00010095" iyz="-1.75325e-06" izz="0.000122702"/>
    </inertial>
  </link>
  <link name="left_wrist_roll_link">
    <inertial>
      <origin xyz="-0.00100108 0.00360038 -0.0207317" rpy="0 0 0"/>
      <mass value="0.530204"/>
      <inertia ixx="0.000576742" ixy="-2.14121e-05" ixz="1.88896e-05" iyy="0.00081105" iyz="-2.57455e-05" izz="0.000400797"/>
    </inertial>
  </link>
  <link name="left_thumb_1_link">
    <inertial>
      <origin xyz="-0.00185571 0.0036216 -0.00102856" rpy="0 0 0"/>
      <mass value="0.0272484"/>
      <inertia ixx="2.10732e-06" ixy="1.00444e-09" ixz="1.18385e-08" iyy="2.0984e-06" iyz="-1.06508e-07" izz="8.52122e-07"/>
    </inertial>
  </link>
  <link name="left_thumb_2_link">
    <inertial>
      <origin xyz="0.0011185 0.00133454 -0.0028501" rpy="0 0 0"/>
      <mass value="0.0270273"/>
      <inertia ixx="2.05086e-06" ixy="-7.06024e-09" ixz="8.317e-08" iyy="2.04774e-06" iyz="1.03519e-07" izz="8.37073e-07"/>
    </inertial>
  </link>
  <link name="left_thumb_3_link">
    <inertial>
      <origin xyz="-0.00463819 0.000857418 -0.00389597" rpy="0 0 0"/>
      <mass value="0.0312628"/>
      <inertia ixx="3.17844e-06" ixy="-1.02735e-08" ixz="9.07416e-08" iyy="3.1587e-06" iyz="2.12983e-07" izz="1.30162e-06"/>
    </inertial>
  </link>
  <link name="left_index_1_link">
    <inertial>
      <origin xyz="0.00410537 -0.00306956 0.00551913" rpy="0 0 0"/>
      <mass value="0.0309144"/>
      <inertia ixx="3.07405e-06" ixy="-6.43314e-09" ixz="8.04328e-08" iyy="3.06587e-06" iyz="1.4647e-07" izz="1.24628e-06"/>
    </inertial>
  </link>
  <link name="left_index_2_link">
    <inertial>
      <origin xyz="-0.00302711 -0.00215915 0.00699078" rpy="0 0 0"/>
      <mass value="0.0298635"/>
      <inertia ixx="2.74564e-06" ixy="-2.79893e-08" ixz="2.14679e-07" iyy="2.74695e-06" iyz="2.09722e-07" izz="1.16571e-06"/>
    </inertial>
  </link>
  <link name="left_middle_1_link">
    <inertial>
      <origin xyz="-0.00436106 0.00242571 0.00104711" rpy="0 0 0"/>
      <mass value="0.0301849"/>
      <inertia ixx="2.8298e-06" ixy="-5.82426e-09" ixz="-2.42751e-07" iyy="2.86384e-06" iyz="-4.03774e-08" izz="1.18191e-06"/>
    </inertial>
  </link>
  <link name="left_middle_2_link">
    <inertial>
      <origin xyz="-0.00260197 0.00368329 0.000639208" rpy="0 0 0"/>
      <mass value="0.0319966"/>
      <inertia ixx="3.37619e-06" ixy="1.51272e-09" ixz="-2.69273e-07" iyy="3.41217e-06" iyz="1.12986e-08" izz="1.40101e-06"/>
    </inertial>
  </link>
  <link name="right_shoulder_pitch_link">
    <inertial>
      <origin xyz="0.00753823 -0.0210361 0.016121" rpy="0 0 0"/>
      <mass value="1.26842"/>
      <inertia ixx="0.00173531" ixy="-2.71051e-20" ixz="0" iyy="0.00173531" iyz="0" izz="0.00173531"/>
    </inertial>
  </link>
  <link name="right_shoulder_roll_link">
    <inertial>
      <origin xyz="0.0121861 -0.00704249 0.0324414" rpy="0 0 0"/>
      <mass value="1.26625"/>
      <inertia ixx="0.00286659" ixy="4.63977e-07" ixz="-1.16621e-05" iyy="0.00286604" iyz="2.05248e-05" izz="0.00235096"/>
    </inertial>
  </link>
  <link name="right_shoulder_yaw_link">
    <inertial>
      <origin xyz="0.00160775 -0.018929 0.00337439" rpy="0 0 0"/>
      <mass value="1.62905"/>
      <inertia ixx="0.00760678" ixy="2.59521e-05" ixz="-0.000780664" iyy="0.00770546" iyz="0.000192781" izz="0.00191281"/>
    </inertial>
  </link>
  <link name="right_elbow_link">
    <inertial>
      <origin xyz="-0.0139236 0.0162433 0.00510637" rpy="0 0 0"/>
      <mass value="1.19212"/>
      <inertia ixx="0.00637198" ixy="3.02848e-05" ixz="0.000326006" iyy="0.00635221" iyz="-0.000449318" izz="0.00155719"/>
    </inertial>
  </link>
  <link name="right_wrist_yaw_link">
    <inertial>
      <origin xyz="-0.0100288 -0.0160471 0.0086349" rpy="0 0 0"/>
      <mass value="0.550252"/>
      <inertia ixx="0.000385298" ixy="7.26916e-08" ixz="-6.22152e-06" iyy="0.000385643" iyz="1.2573e-06" izz="0.000278048"/>
    </inertial>
  </link>
  <link name="right_wrist_pitch_link">
    <inertial>
      <origin xyz="0.00202195 -0.00215298 -0.00186049" rpy="0 0 0"/>
      <mass value="0.294006"/>
      <inertia ixx="9.65579e-05" ixy="-1.96928e-07" ixz="-1.28104e-06" iyy="9.69654e-05" iyz="3.16851e-06" izz="0.00011709"/>
    </inertial>
  </link>
  <link name="right_wrist_roll_link">
    <inertial>
      <origin xyz="0.0017404 0.00203792 -0.0197532" rpy="0 0 0"/>
      <mass value="0.482946"/>
      <inertia ixx="0.000435297" ixy="-4.77392e-06" ixz="8.43862e-06" iyy="0.000609678" iyz="-4.26903e-05" izz="0.000306717"/>
    </inertial>
  </link>
  <link name="right_thumb_1_link">
    <inertial>
      <origin xyz="0.00378112 -0.00158234 0.00379081" rpy="0 0 0"/>
      <mass value="0.0272522"/>
      <inertia ixx="2.10254e-06" ixy="6.45122e-09" ixz="-8.49288e-08" iyy="2.10108e-06" iyz="9.5102e-08" izz="8.56306e-07"/>
    </inertial>
  </link>
  <link name="right_thumb_2_link">
    <inertial>
      <origin xyz="0.000990117 0.00420151 -0.000173814" rpy="0 0 0"/>
      <mass value="0.0287302"/>
      <inertia ixx="2.44849e-06" ixy="5.63013e-09" ixz="-1.78315e-07" iyy="2.46883e-06" iyz="4.60641e-08" izz="1.01136e-06"/>
    </inertial>
  </link>
  <link name="right_thumb_3_link">
    <inertial>
      <origin xyz="-0.00192072 -0.00407569 -0.00705885" rpy="0 0 0"/>
      <mass value="0.0284345"/>
      <inertia ixx="2.39193e-06" ixy="8.87195e-09" ixz="-6.34174e-08" iyy="2.36726e-06" iyz="1.96764e-07" izz="9.88301e-07"/>
    </inertial>
  </link>
  <link name="right_index_1_link">
    <inertial>
      <origin xyz="0.00336091 0.00203466 0.00739624" rpy="0 0 0"/>
      <mass value="0.032875"/>
      <inertia ixx="3.6862e-06" ixy="4.37395e-09" ixz="-1.80904e-07" iyy="3.69976e-06" iyz="5.3301e-08" izz="1.49655e-06"/>
    </inertial>
  </link>
  <link name="right_index_2_link">
    <inertial>
      <origin xyz="0.00366757 -0.00178318 0.00759884" rpy="0 0 0"/>
      <mass value="0.0299111"/>
      <inertia ixx="2.78748e-06" ixy="1.47551e-09" ixz="-1.15724e-08" iyy="2.76081e-06" iyz="2.09833e-07" izz="1.14186e-06"/>
    </inertial>
  </link>
  <link name="right_middle_1_link">
    <inertial>
      <origin xyz="-0.00383569 -0.00412832 -0.00755329" rpy="0 0 0"/>
      <mass value="0.030297"/>
      <inertia ixx="2.89679e-06" ixy="-3.64172e-10" ixz="-1.22424e-08" iyy="2.89534e-06" iyz="-5.16554e-08" izz="1.16037e-06"/>
    </inertial>
  </link>
  <link name="right_middle_2_link">
    <inertial>
      <origin xyz="0.00131148 0.00130504 0.00805197" rpy="0 0 0"/>
      <mass value="0.0324182"/>
      <inertia ixx="3.50647e-06" ixy="1.49292e-08" ixz="2.97199e-07" iyy="3.54364e-06" iyz="-1.04568e-07" izz="1.46724e-06"/>
    </inertial>
  </link>
  <joint name="imu_joint" type="fixed">
    <origin xyz="0.02 0 0.05" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="imu_link"/>
  </joint>
  <joint name="left_hip_yaw" type="revolute">
    <origin xyz="0 0.09 -0.08" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="left_hip_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="left_hip_roll" type="revolute">
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <parent link="left_hip_yaw_link"/>
    <child link="left_hip_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="left_hip_pitch" type="revolute">
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <parent link="left_hip_roll_link"/>
    <child link="left_hip_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="left_knee" type="revolute">
    <origin xyz="0.02 0 -0.38" rpy="0 0 0"/>
    <parent link="left_hip_pitch_link"/>
    <child link="left_knee_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="left_ankle_pitch" type="revolute">
    <origin xyz="-0.01 0 -0.34" rpy="0 0 0"/>
    <parent link="left_knee_link"/>
    <child link="left_ankle_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="left_ankle_roll" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="left_ankle_pitch_link"/>
    <child link="left_ankle_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="left_sole_joint" type="fixed">
    <origin xyz="0.03 0 -0.05" rpy="0 0 0"/>
    <parent link="left_ankle_roll_link"/>
    <child link="left_sole_link"/>
  </joint>
  <joint name="right_hip_yaw" type="revolute">
    <origin xyz="0 -0.09 -0.08" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="right_hip_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="right_hip_roll" type="revolute">
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <parent link="right_hip_yaw_link"/>
    <child link="right_hip_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="right_hip_pitch" type="revolute">
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <parent link="right_hip_roll_link"/>
    <child link="right_hip_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="right_knee" type="revolute">
    <origin xyz="0.02 0 -0.38" rpy="0 0 0"/>
    <parent link="right_hip_pitch_link"/>
    <child link="right_knee_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="right_ankle_pitch" type="revolute">
    <origin xyz="-0.01 0 -0.34" rpy="0 0 0"/>
    <parent link="right_knee_link"/>
    <child link="right_ankle_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="right_ankle_roll" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="right_ankle_pitch_link"/>
    <child link="right_ankle_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="right_sole_joint" type="fixed">
    <origin xyz="0.03 0 -0.05" rpy="0 0 0"/>
    <parent link="right_ankle_roll_link"/>
    <child link="right_sole_link"/>
  </joint>
  <joint name="torso_yaw" type="revolute">
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="torso_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="torso_pitch" type="revolute">
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <parent link="torso_yaw_link"/>
    <child link="torso_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="neck_yaw" type="revolute">
    <origin xyz="0 0 0.42" rpy="0 0 0"/>
    <parent link="torso_pitch_link"/>
    <child link="neck_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="neck_pitch" type="revolute">
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <parent link="neck_yaw_link"/>
    <child link="head_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="camera_joint" type="fixed">
    <origin xyz="0.08 0 0.06" rpy="0 0 0"/>
    <parent link="head_link"/>
    <child link="camera_link"/>
  </joint>
  <joint name="camera_optical_joint" type="fixed">
    <origin xyz="0 0 0" rpy="-1.5708 0 -1.5708"/>
    <parent link="camera_link"/>
    <child link="camera_optical_frame"/>
  </joint>
  <joint name="left_shoulder_pitch" type="revolute">
    <origin xyz="0 0.2 0.3" rpy="0 0 0"/>
    <parent link="torso_pitch_link"/>
    <child link="left_shoulder_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="left_shoulder_roll" type="revolute">
    <origin xyz="0 0.04 0" rpy="0 0 0"/>
    <parent link="left_shoulder_pitch_link"/>
    <child link="left_shoulder_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="left_shoulder_yaw" type="revolute">
    <origin xyz="0 0 -0.12" rpy="0 0 0"/>
    <parent link="left_shoulder_roll_link"/>
    <child link="left_shoulder_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="left_elbow" type="revolute">
    <origin xyz="0.02 0 -0.2" rpy="0 0 0"/>
    <parent link="left_shoulder_yaw_link"/>
    <child link="left_elbow_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="left_wrist_yaw" type="revolute">
    <origin xyz="-0.02 0 -0.22" rpy="0 0 0"/>
    <parent link="left_elbow_link"/>
    <child link="left_wrist_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="left_wrist_pitch" type="revolute">
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <parent link="left_wrist_yaw_link"/>
    <child link="left_wrist_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="left_wrist_roll" type="revolute">
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <parent link="left_wrist_pitch_link"/>
    <child link="left_wrist_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="left_thumb_1" type="revolute">
    <origin xyz="0.02 0.02 -0.04" rpy="0 0 1.5708"/>
    <parent link="left_wrist_roll_link"/>
    <child link="left_thumb_1_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_thumb_2" type="revolute">
    <origin xyz="0.02 0 0" rpy="0 0 0"/>
    <parent link="left_thumb_1_link"/>
    <child link="left_thumb_2_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_thumb_3" type="revolute">
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
    <parent link="left_thumb_2_link"/>
    <child link="left_thumb_3_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_index_1" type="revolute">
    <origin xyz="0.01 0.015 -0.09" rpy="0 0 0"/>
    <parent link="left_wrist_roll_link"/>
    <child link="left_index_1_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_index_2" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="left_index_1_link"/>
    <child link="left_index_2_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_middle_1" type="revolute">
    <origin xyz="0.01 -0.015 -0.09" rpy="0 0 0"/>
    <parent link="left_wrist_roll_link"/>
    <child link="left_middle_1_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_middle_2" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="left_middle_1_link"/>
    <child link="left_middle_2_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_shoulder_pitch" type="revolute">
    <origin xyz="0 -0.2 0.3" rpy="0 0 0"/>
    <parent link="torso_pitch_link"/>
    <child link="right_shoulder_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="right_shoulder_roll" type="revolute">
    <origin xyz="0 -0.04 0" rpy="0 0 0"/>
    <parent link="right_shoulder_pitch_link"/>
    <child link="right_shoulder_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="right_shoulder_yaw" type="revolute">
    <origin xyz="0 0 -0.12" rpy="0 0 0"/>
    <parent link="right_shoulder_roll_link"/>
    <child link="right_shoulder_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="right_elbow" type="revolute">
    <origin xyz="0.02 0 -0.2" rpy="0 0 0"/>
    <parent link="right_shoulder_yaw_link"/>
    <child link="right_elbow_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="right_wrist_yaw" type="revolute">
    <origin xyz="-0.02 0 -0.22" rpy="0 0 0"/>
    <parent link="right_elbow_link"/>
    <child link="right_wrist_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="right_wrist_pitch" type="revolute">
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <parent link="right_wrist_yaw_link"/>
    <child link="right_wrist_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="right_wrist_roll" type="revolute">
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <parent link="right_wrist_pitch_link"/>
    <child link="right_wrist_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <joint name="right_thumb_1" type="revolute">
    <origin xyz="0.02 -0.02 -0.04" rpy="0 0 -1.5708"/>
    <parent link="right_wrist_roll_link"/>
    <child link="right_thumb_1_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_thumb_2" type="revolute">
    <origin xyz="0.02 0 0" rpy="0 0 0"/>
    <parent link="right_thumb_1_link"/>
    <child link="right_thumb_2_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_thumb_3" type="revolute">
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
    <parent link="right_thumb_2_link"/>
    <child link="right_thumb_3_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_index_1" type="revolute">
    <origin xyz="0.01 0.015 -0.09" rpy="0 0 0"/>
    <parent link="right_wrist_roll_link"/>
    <child link="right_index_1_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_index_2" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="right_index_1_link"/>
    <child link="right_index_2_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_middle_1" type="revolute">
    <origin xyz="0.01 -0.015 -0.09" rpy="0 0 0"/>
    <parent link="right_wrist_roll_link"/>
    <child link="right_middle_1_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_middle_2" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="right_middle_1_link"/>
    <child link="right_middle_2_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.5" effort="100" velocity="5"/>
  </joint>
</robot>
