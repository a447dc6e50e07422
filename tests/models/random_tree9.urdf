<?xml version="1.0"?>
<!-- random-urdf.py: seed 103, dof 9, 3D, prismatic fraction 0.25, branches 3, fixed fraction 0.2, shuffled -->
<robot name="random_s103_n9">
  <link name="link_8">
    <inertial>
      <origin xyz="0.0671058451 -0.121078442 -0.0793070423" rpy="2.86674041 -1.80082535 -1.30364424"/>
      <mass value="5.53571209"/>
      <inertia ixx="0.0063435005" ixy="0.00113425052" ixz="-0.00145403423" iyy="0.00557241377" iyz="0.000932441192" izz="0.0102323002"/>
    </inertial>
  </link>
  <link name="link_7">
    <inertial>
      <origin xyz="-0.187181498 -0.143223898 0.100367818" rpy="-0.55320755 2.98865958 0.852720853"/>
      <mass value="3.11945892"/>
      <inertia ixx="0.0310004538" ixy="-0.00382389826" ixz="-0.00121311849" iyy="0.0185741966" iyz="0.00216583159" izz="0.0286506657"/>
    </inertial>
  </link>
  <link name="link_1">
    <inertial>
      <origin xyz="-0.160009314 0.167777632 -0.16132665" rpy="1.9662049 1.25399216 -2.57576415"/>
      <mass value="8.96670798"/>
      <inertia ixx="0.0408561564" ixy="0.00520859642" ixz="0.0116244788" iyy="0.0478500945" iyz="0.00356047042" izz="0.0405816558"/>
    </inertial>
  </link>
  <joint name="joint_7" type="revolute">
    <origin xyz="-0.313679748 0.119759017 -0.148929454"/>
    <parent link="link_6"/>
    <child link="link_7"/>
    <axis xyz="0.270874665 -0.429357711 0.861556076"/>
    <limit lower="-1.00053619" upper="0.647770746" effort="100" velocity="5"/>
    <dynamics damping="0.219596972" friction="0.669938423"/>
  </joint>
  <joint name="joint_10" type="prismatic">
    <origin xyz="-0.211195932 0.0298073839 -0.0431168039"/>
    <parent link="link_6"/>
    <child link="link_10"/>
    <axis xyz="-0.0662369566 0.756461054 0.650676064"/>
    <limit lower="-0.122263298" upper="0.108367507" effort="100" velocity="1"/>
    <dynamics damping="0.896049673" friction="0.59360425"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0.205958714 0.0636282312 -0.0186048073" rpy="-1.92108134 1.04705723 0.965257297"/>
    <parent link="link_4"/>
    <child link="link_6"/>
    <axis xyz="-0.143557579 -0.976895553 0.1583234"/>
    <limit lower="-1.56881199" upper="1.41947192" effort="100" velocity="5"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="-0.0318790789 -0.14554276 0.109812523" rpy="2.48204421 1.13828516 0.292288395"/>
      <mass value="7.48909349"/>
      <inertia ixx="0.0147368965" ixy="0.00226635477" ixz="0.00403594452" iyy="0.0223003687" iyz="4.44061378e-05" izz="0.0224622984"/>
    </inertial>
  </link>
  <joint name="joint_3" type="prismatic">
    <origin xyz="0.0628149038 0.117025707 -0.095950049" rpy="-0.142139393 -1.0631865 0.341165189"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0.0671749373 -0.468353333 0.880983929"/>
    <limit lower="-0.0877564612" upper="0.18410951" effort="100" velocity="1"/>
  </joint>
  <joint name="joint_8" type="revolute">
    <origin xyz="0.196160751 0.370482192 0.126236" rpy="2.75004443 -0.466871458 -1.46145819"/>
    <parent link="link_7"/>
    <child link="link_8"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.658627422" upper="1.48717773" effort="100" velocity="5"/>
    <dynamics damping="0.0556980794" friction="0.460544482"/>
  </joint>
  <link name="link_10">
    <inertial>
      <origin xyz="-0.142848382 -0.0646186317 -0.0652583719" rpy="2.03683802 2.73427492 3.10257604"/>
      <mass value="7.3266547"/>
      <inertia ixx="0.0303256355" ixy="-0.00172827581" ixz="0.00449233162" iyy="0.0176033692" iyz="-0.00268059729" izz="0.0192315972"/>
    </inertial>
  </link>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="-0.436665747 -0.447225892 -0.780584414"/>
    <limit lower="-0.696068822" upper="0.929361421" effort="100" velocity="5"/>
  </joint>
  <joint name="joint_9" type="fixed">
    <origin xyz="0.294620478 0.149838744 0.072711705"/>
    <parent link="link_8"/>
    <child link="link_9"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0.10044218 0.122100432 -0.0986482898" rpy="-1.59517836 -0.416503498 1.68157574"/>
      <mass value="7.86477909"/>
      <inertia ixx="0.0192235494" ixy="-0.0059091016" ixz="-0.00131155614" iyy="0.00598962795" iyz="-0.00436152231" izz="0.0195638498"/>
    </inertial>
  </link>
  <link name="link_6">
    <inertial>
      <origin xyz="0.00876018039 0.181124401 0.042710597" rpy="-1.099467 -0.901050818 -0.785385836"/>
      <mass value="2.98807163"/>
      <inertia ixx="0.023002935" ixy="-0.00220547283" ixz="0.00332667577" iyy="0.0324522413" iyz="-0.00115307858" izz="0.0221537762"/>
    </inertial>
  </link>
  <joint name="joint_1" type="revolute">
    <origin xyz="0.228907863 0.0580060111 0.261568121" rpy="-1.57782175 -0.822320802 0.504759647"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="-0.736062186 -0.676900182 -0.00431288093"/>
    <limit lower="-1.67631996" upper="1.97954675" effort="100" velocity="5"/>
  </joint>
  <link name="link_11">
    <inertial>
      <origin xyz="-0.0523493256 0.0522440597 -0.0388619417" rpy="1.89551014 -1.41472875 1.43598666"/>
      <mass value="1.55557181"/>
      <inertia ixx="0.00348779334" ixy="-0.0032484832" ixz="-0.000636943214" iyy="0.0110456731" iyz="-0.00025419459" izz="0.0101585844"/>
    </inertial>
  </link>
  <link name="link_3">
    <inertial>
      <origin xyz="0.177597912 0.0728729352 -0.0617760446" rpy="-1.05373223 0.823992599 -2.72236313"/>
      <mass value="3.23309917"/>
      <inertia ixx="0.00654908508" ixy="0.00177136092" ixz="0.00429318807" iyy="0.0219537432" iyz="-9.55798713e-05" izz="0.0236854251"/>
    </inertial>
  </link>
  <joint name="joint_11" type="revolute">
    <origin xyz="-0.391010725 -0.209591037 0.399169545" rpy="1.23074009 2.24847706 -1.88678299"/>
    <parent link="link_2"/>
    <child link="link_11"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.21272222" upper="1.04866327" effort="100" velocity="5"/>
  </joint>
  <link name="link_9">
  </link>
  <joint name="joint_2" type="fixed">
    <origin xyz="0.396691442 0.389489883 0.0506404386" rpy="1.7078293 1.31114215 -1.30832972"/>
    <parent link="link_1"/>
    <child link="link_2"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0.0587341973 0.14906328 0.0173843033" rpy="0.410870033 0.769630257 -1.70242183"/>
      <mass value="6.05001025"/>
      <inertia ixx="0.0325256753" ixy="-0.00646419985" ixz="-0.00773005851" iyy="0.0345394814" iyz="-0.00753786826" izz="0.0337615727"/>
    </inertial>
  </link>
  <joint name="joint_5" type="revolute">
    <origin xyz="0.347035882 -0.392589795 -0.00984394598" rpy="-3.02232228 -1.04599878 -1.62210456"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0.619836366 -0.346124537 -0.704273161"/>
    <limit lower="-1.60875686" upper="0.517603792" effort="100" velocity="5"/>
  </joint>
  <link name="base_link">
  </link>
</robot>
