<?xml version="1.0"?>
<!-- random-urdf.py: seed 44, dof 44, 3D, prismatic fraction 0.1, branches 8, fixed fraction 0.1 -->
<robot name="random_s44_n44">
  <link name="base_link">
    <inertial>
      <origin xyz="-0.170255956 -0.023349877 0.06039883" rpy="2.58844036 -2.61237746 2.52768203"/>
      <mass value="3.13881729"/>
      <inertia ixx="0.0225655822" ixy="0.00493820799" ixz="0.00499026668" iyy="0.0195752248" iyz="-0.00443265993" izz="0.0249792348"/>
    </inertial>
  </link>
  <joint name="joint_1" type="revolute">
    <origin xyz="-0.177124257 0.0267311067 0.260340818" rpy="-1.61394745 1.26506823 0.377345206"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.962088945" upper="1.98376793" effort="100" velocity="5"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0.165932885 -0.0377110424 0.0539722344" rpy="1.19286957 -0.612674474 0.472376714"/>
      <mass value="1.49049224"/>
      <inertia ixx="0.0022553987" ixy="-0.000424362434" ixz="0.000576938869" iyy="0.0102289631" iyz="0.000591854195" izz="0.0112558501"/>
    </inertial>
  </link>
  <joint name="joint_2" type="continuous">
    <origin xyz="0.361744628 0.00609473258 -0.224227046" rpy="-2.15909178 -2.21423995 3.12478632"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0.953079604 0.0830059525 -0.291117295"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="-0.135325218 0.0476781389 -0.173369758" rpy="0.263268919 2.74630659 3.00242348"/>
      <mass value="0.956677009"/>
      <inertia ixx="0.000278588616" ixy="-9.63409875e-05" ixz="-0.000122175717" iyy="0.00242899969" iyz="-4.3257971e-05" izz="0.00240173652"/>
    </inertial>
  </link>
  <joint name="joint_3" type="revolute">
    <origin xyz="-0.169027597 -0.37264985 -0.235527944" rpy="-1.91747528 -2.0997449 -2.05183761"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.952999242" upper="0.909550293" effort="100" velocity="5"/>
    <dynamics damping="0.749275926" friction="0.585320557"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0.165457871 -0.00497743943 -0.0868402279" rpy="-1.2759397 0.488313482 -0.345673615"/>
      <mass value="9.63730472"/>
      <inertia ixx="0.0532331921" ixy="-0.000378984124" ixz="0.000567950993" iyy="0.0554269113" iyz="-0.00824996858" izz="0.0872855611"/>
    </inertial>
  </link>
  <joint name="joint_4" type="prismatic">
    <origin xyz="-0.0155961784 -0.310238023 0.152177502" rpy="0.526529224 -1.55967689 -1.72779162"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="0.109816286 0.154539148 -0.981864571"/>
    <limit lower="-0.209083029" upper="0.156144884" effort="100" velocity="1"/>
    <dynamics damping="1.99471304" friction="0.538919568"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0.0633669725 0.0545883175 0.170126004" rpy="-0.354080128 2.81015618 0.457600897"/>
      <mass value="7.07875217"/>
      <inertia ixx="0.0168625635" ixy="8.77380065e-05" ixz="-0.00433425276" iyy="0.0211870415" iyz="-0.00113948005" izz="0.00726582038"/>
    </inertial>
  </link>
  <joint name="joint_5" type="continuous">
    <parent link="link_3"/>
    <child link="link_5"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="1.3345198" friction="0.942660811"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0.156060577 0.0123239369 -0.056856489" rpy="2.90780382 -2.81159592 -3.02595141"/>
      <mass value="1.85644811"/>
      <inertia ixx="0.0153510612" ixy="-0.000170230455" ixz="-0.00387064853" iyy="0.0163012261" iyz="0.00119959996" izz="0.0189603798"/>
    </inertial>
  </link>
  <joint name="joint_6" type="continuous">
    <origin xyz="0.0462532243 0.266209863 -0.00300815039" rpy="2.78982581 -1.05617688 -1.70316739"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="-0.793771958 -0.168524975 0.584401756"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="-0.0444934652 0.170800501 0.0363079563" rpy="1.08639602 2.67464719 3.03658969"/>
      <mass value="6.45897306"/>
      <inertia ixx="0.0422415252" ixy="-0.00714058792" ixz="-0.0117518785" iyy="0.0388630801" iyz="0.00954799321" izz="0.0459666898"/>
    </inertial>
  </link>
  <joint name="joint_7" type="continuous">
    <origin xyz="-0.309858581 0.0200861977 0.334966261" rpy="-1.83634905 -1.53683515 -1.41288791"/>
    <parent link="link_6"/>
    <child link="link_7"/>
    <axis xyz="-1 0 0"/>
  </joint>
  <link name="link_7">
    <inertial>
      <origin xyz="-0.121318736 0.103218262 -0.0723698454" rpy="-1.03532705 2.18804235 2.37388391"/>
      <mass value="3.94013465"/>
      <inertia ixx="0.0131598901" ixy="0.00133007234" ixz="0.000886709677" iyy="0.0124778942" iyz="-0.00200353267" izz="0.0150524085"/>
    </inertial>
  </link>
  <joint name="joint_8" type="continuous">
    <origin xyz="-0.0253329537 0.0428454014 -0.191738316" rpy="-0.836919228 2.14546969 -0.11037388"/>
    <parent link="link_7"/>
    <child link="link_8"/>
    <axis xyz="0.848136755 -0.432071013 -0.306559431"/>
    <dynamics damping="0.483812686" friction="0.765969875"/>
  </joint>
  <link name="link_8">
    <inertial>
      <origin xyz="0.151316543 -0.109301861 -0.13697245" rpy="-3.09423095 0.230608605 -0.53955237"/>
      <mass value="5.76056569"/>
      <inertia ixx="0.0105637439" ixy="0.00286863744" ixz="0.00409697918" iyy="0.0125290042" iyz="-0.00489173296" izz="0.0108544169"/>
    </inertial>
  </link>
  <joint name="joint_9" type="prismatic">
    <origin xyz="0.342169641 0.0877078249 0.084687989" rpy="-1.67551277 0.208164998 -1.87170456"/>
    <parent link="link_8"/>
    <child link="link_9"/>
    <axis xyz="-0.208024371 0.628992273 0.749062468"/>
    <limit lower="-0.141456752" upper="0.268676384" effort="100" velocity="1"/>
  </joint>
  <link name="link_9">
    <inertial>
      <origin xyz="0.101386113 0.0202033598 0.196419345" rpy="2.47932795 -0.00682322077 1.12754802"/>
      <mass value="3.82781891"/>
      <inertia ixx="0.0302633116" ixy="0.0020655009" ixz="-0.00108373281" iyy="0.0169489685" iyz="0.0123749402" izz="0.0148230661"/>
    </inertial>
  </link>
  <joint name="joint_10" type="revolute">
    <origin xyz="0.316525275 -0.192874077 0.183895538"/>
    <parent link="link_9"/>
    <child link="link_10"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.591867853" upper="1.5517842" effort="100" velocity="5"/>
    <dynamics damping="0.204902539" friction="0.722338918"/>
  </joint>
  <link name="link_10">
    <inertial>
      <origin xyz="0.0105604025 0.133728201 -0.193778475" rpy="2.70745206 -1.89454253 2.91062184"/>
      <mass value="6.35359586"/>
      <inertia ixx="0.00591543469" ixy="-0.0016474572" ixz="-0.000880131396" iyy="0.00438206946" iyz="0.000176021978" izz="0.00514998175"/>
    </inertial>
  </link>
  <joint name="joint_11" type="revolute">
    <origin xyz="-0.0414869024 0.00756866145 -0.205835902" rpy="-1.1485576 1.85013187 -0.698097587"/>
    <parent link="link_10"/>
    <child link="link_11"/>
    <axis xyz="-0.36753588 0.534520338 0.761055441"/>
    <limit lower="-1.27784941" upper="1.28353182" effort="100" velocity="5"/>
    <dynamics damping="1.59133895" friction="0.595671109"/>
  </joint>
  <link name="link_11">
    <inertial>
      <origin xyz="0.0691911934 0.172136907 -0.151586325" rpy="2.62984467 -2.81953458 0.695826151"/>
      <mass value="4.37182725"/>
      <inertia ixx="0.00805417102" ixy="-0.000969267215" ixz="-0.00203439714" iyy="0.0102049955" iyz="0.00139740277" izz="0.0160936592"/>
    </inertial>
  </link>
  <joint name="joint_12" type="continuous">
    <parent link="link_11"/>
    <child link="link_12"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="1.25935788" friction="0.377953316"/>
  </joint>
  <link name="link_12">
    <inertial>
      <origin xyz="-0.131372085 -0.0177572209 -0.0132985478" rpy="0.233949762 1.45101109 1.48693232"/>
      <mass value="9.15932561"/>
      <inertia ixx="0.0341912425" ixy="-0.00370747143" ixz="-0.00170912441" iyy="0.0651154987" iyz="-0.00246508527" izz="0.0409107225"/>
    </inertial>
  </link>
  <joint name="joint_13" type="continuous">
    <origin xyz="-0.295870335 0.16355158 0.320177984" rpy="0.91962921 -0.033147943 -2.83993439"/>
    <parent link="link_1"/>
    <child link="link_13"/>
    <axis xyz="0 0 -1"/>
    <dynamics damping="0.705954011" friction="0.779938872"/>
  </joint>
  <link name="link_13">
    <inertial>
      <origin xyz="0.0912850858 -0.11614033 0.0222839316" rpy="1.31673734 -2.9772756 2.0137884"/>
      <mass value="7.422668"/>
      <inertia ixx="0.0192376825" ixy="-0.00172988903" ixz="0.00783504487" iyy="0.0199031589" iyz="-0.00250626148" izz="0.0271420306"/>
    </inertial>
  </link>
  <joint name="joint_14" type="continuous">
    <origin xyz="-0.0749836219 -0.0525610448 -0.369242088"/>
    <parent link="link_5"/>
    <child link="link_14"/>
    <axis xyz="-0.387837943 -0.538017479 0.748410932"/>
    <dynamics damping="0.316773746" friction="0.372617633"/>
  </joint>
  <link name="link_14">
    <inertial>
      <origin xyz="0.0579226176 0.130416681 0.159511069" rpy="3.04877442 -2.23801088 -1.33184588"/>
      <mass value="6.13778096"/>
      <inertia ixx="0.050612897" ixy="0.00274281215" ixz="0.0152586168" iyy="0.0419392403" iyz="0.00490991131" izz="0.0495691098"/>
    </inertial>
  </link>
  <joint name="joint_15" type="revolute">
    <origin xyz="0.353371323 -0.273141753 0.18384751" rpy="0.794559835 -1.18681029 1.4566302"/>
    <parent link="link_14"/>
    <child link="link_15"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.58016936" upper="1.28626513" effort="100" velocity="5"/>
  </joint>
  <link name="link_15">
    <inertial>
      <origin xyz="-0.0406515786 0.032577192 -0.0569526559" rpy="-1.96259602 1.7606787 -1.15793769"/>
      <mass value="8.65424979"/>
      <inertia ixx="0.0590668167" ixy="0.0108672609" ixz="-0.00374993226" iyy="0.0621620242" iyz="-0.0129158737" izz="0.0706737164"/>
    </inertial>
  </link>
  <joint name="joint_16" type="prismatic">
    <origin xyz="-0.352808096 -0.196546359 -0.251142988" rpy="-1.76255812 -0.176485505 -2.80563183"/>
    <parent link="link_15"/>
    <child link="link_16"/>
    <axis xyz="0.954844027 0.255536967 0.151570916"/>
    <limit lower="-0.173884303" upper="0.277024284" effort="100" velocity="1"/>
  </joint>
  <link name="link_16">
    <inertial>
      <origin xyz="0.0533747403 0.0289469296 0.00630246225" rpy="-2.92315151 -0.45559627 2.12317116"/>
      <mass value="0.237150965"/>
      <inertia ixx="0.00104347291" ixy="0.000533899771" ixz="-9.00134896e-05" iyy="0.00178370708" iyz="4.32041259e-05" izz="0.00206349587"/>
    </inertial>
  </link>
  <joint name="joint_17" type="fixed">
    <origin xyz="0.106624028 0.198990124 0.233240166" rpy="-0.543723655 -0.572209558 1.41325127"/>
    <parent link="link_16"/>
    <child link="link_17"/>
  </joint>
  <link name="link_17">
    <inertial>
      <origin xyz="0.0106550441 -0.0194089778 0.0547755411" rpy="-2.68774683 -0.0322095243 -2.88243821"/>
      <mass value="8.62400828"/>
      <inertia ixx="0.0898283684" ixy="0.00376707238" ixz="-0.00105512746" iyy="0.0925131667" iyz="0.000849151454" izz="0.0948092631"/>
    </inertial>
  </link>
  <joint name="joint_18" type="prismatic">
    <origin xyz="0.298873496 0.370864955 0.392648899" rpy="-1.52589281 -0.141452627 -0.703009201"/>
    <parent link="link_17"/>
    <child link="link_18"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.245567947" upper="0.20862358" effort="100" velocity="1"/>
  </joint>
  <link name="link_18">
    <inertial>
      <origin xyz="0.178490284 -0.132312439 0.0797608817" rpy="-1.37297687 0.750353664 0.295026871"/>
      <mass value="2.01310287"/>
      <inertia ixx="0.0105874227" ixy="-0.00370501051" ixz="0.00159075532" iyy="0.00927491973" iyz="0.00179970967" izz="0.0126588624"/>
    </inertial>
  </link>
  <joint name="joint_19" type="continuous">
    <origin xyz="0.140179827 -0.244189949 -0.218235277" rpy="-0.872555998 1.64442901 -0.508640564"/>
    <parent link="link_8"/>
    <child link="link_19"/>
    <axis xyz="0.198118639 -0.8072866 -0.555911279"/>
    <dynamics damping="1.01239823" friction="0.727021581"/>
  </joint>
  <link name="link_19">
    <inertial>
      <origin xyz="0.0362510763 0.137594163 0.100291879" rpy="2.57937009 0.890627189 -1.86898377"/>
      <mass value="6.80529503"/>
      <inertia ixx="0.0347102722" ixy="-0.00131586341" ixz="0.00184243854" iyy="0.0382924848" iyz="0.00159450242" izz="0.0371593429"/>
    </inertial>
  </link>
  <joint name="joint_20" type="revolute">
    <origin xyz="-0.149085896 0.350584159 -0.229943961" rpy="-0.572623712 -1.8115069 1.62009887"/>
    <parent link="link_19"/>
    <child link="link_20"/>
    <axis xyz="0.777799473 -0.464844311 0.423022159"/>
    <limit lower="-1.76117158" upper="1.83166351" effort="100" velocity="5"/>
  </joint>
  <link name="link_20">
    <inertial>
      <origin xyz="0.152098144 -0.105512845 -0.169856984" rpy="0.762625574 3.0466383 -1.68009262"/>
      <mass value="0.393248515"/>
      <inertia ixx="0.00285934328" ixy="-0.000320929645" ixz="-0.000418231836" iyy="0.00277063359" iyz="0.000200667297" izz="0.00269471059"/>
    </inertial>
  </link>
  <joint name="joint_21" type="fixed">
    <origin xyz="-0.253687457 0.383820409 0.152985237" rpy="1.02189559 -2.87170833 -1.86873266"/>
    <parent link="link_20"/>
    <child link="link_21"/>
  </joint>
  <link name="link_21">
    <inertial>
      <origin xyz="-0.194604371 0.169335924 -0.145499814" rpy="1.56067955 -2.72290551 1.77811202"/>
      <mass value="6.16630222"/>
      <inertia ixx="0.0148877385" ixy="0.00218957431" ixz="0.00142228736" iyy="0.0169202242" iyz="0.00312119749" izz="0.0105463936"/>
    </inertial>
  </link>
  <joint name="joint_22" type="revolute">
    <origin xyz="-0.192937524 -0.389842606 -0.306958383" rpy="-0.502629706 -2.97314044 -1.47691621"/>
    <parent link="link_21"/>
    <child link="link_22"/>
    <axis xyz="-0.297607816 0.14697024 -0.943307658"/>
    <limit lower="-1.51611956" upper="1.68103453" effort="100" velocity="5"/>
  </joint>
  <link name="link_22">
    <inertial>
      <origin xyz="-0.110426798 0.113579637 0.191935931" rpy="-3.09851393 0.437318476 2.35223275"/>
      <mass value="8.25607494"/>
      <inertia ixx="0.073074582" ixy="0.0125545" ixz="-0.00125233513" iyy="0.0491581777" iyz="0.000452626211" izz="0.0746137215"/>
    </inertial>
  </link>
  <joint name="joint_23" type="revolute">
    <parent link="link_22"/>
    <child link="link_23"/>
    <axis xyz="0.34986753 -0.417489837 0.838626823"/>
    <limit lower="-1.08822101" upper="1.25492795" effort="100" velocity="5"/>
    <dynamics damping="0.344887791" friction="0.293147135"/>
  </joint>
  <link name="link_23">
    <inertial>
      <origin xyz="0.030022268 -0.0360485476 -0.143277839" rpy="-1.85581121 1.72725448 -2.45871021"/>
      <mass value="7.50624579"/>
      <inertia ixx="0.0497691756" ixy="-0.000522204165" ixz="-0.00283945112" iyy="0.0333026426" iyz="-0.000250739255" izz="0.0342353163"/>
    </inertial>
  </link>
  <joint name="joint_24" type="revolute">
    <origin xyz="0.291487121 0.0598739533 -0.158598813" rpy="-2.74842866 1.77888513 0.611769651"/>
    <parent link="link_23"/>
    <child link="link_24"/>
    <axis xyz="-0.948123211 -0.317742151 0.0101145063"/>
    <limit lower="-1.80929043" upper="0.860658362" effort="100" velocity="5"/>
    <dynamics damping="0.51889519" friction="0.473616464"/>
  </joint>
  <link name="link_24">
    <inertial>
      <origin xyz="-0.0157699527 -0.0705594003 0.018199584" rpy="1.24512211 1.71506792 0.120357096"/>
      <mass value="1.53471802"/>
      <inertia ixx="0.00912268537" ixy="0.00197489679" ixz="-0.00190729115" iyy="0.0120521002" iyz="-0.00122250821" izz="0.0109832709"/>
    </inertial>
  </link>
  <joint name="joint_25" type="continuous">
    <origin xyz="0.0081475751 -0.314588941 0.108186633"/>
    <parent link="link_24"/>
    <child link="link_25"/>
    <axis xyz="0.638584307 0.589516876 -0.494651327"/>
    <dynamics damping="0.138345793" friction="0.39594206"/>
  </joint>
  <link name="link_25">
    <inertial>
      <origin xyz="0.0566212084 0.010232242 0.122967389" rpy="-2.94999655 -1.56611046 3.13853046"/>
      <mass value="9.30446758"/>
      <inertia ixx="0.0572579596" ixy="-0.0199494037" ixz="-0.0143351211" iyy="0.064445512" iyz="0.00736505257" izz="0.0787309459"/>
    </inertial>
  </link>
  <joint name="joint_26" type="continuous">
    <origin xyz="-0.146024591 -0.356456177 -0.354152271" rpy="-1.56247833 -1.02535321 -2.05623302"/>
    <parent link="link_25"/>
    <child link="link_26"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="0.99793991" friction="0.0836045804"/>
  </joint>
  <link name="link_26">
    <inertial>
      <origin xyz="-0.188833441 0.115005442 0.130493506" rpy="-0.259474466 -0.197282857 0.334912806"/>
      <mass value="2.952833"/>
      <inertia ixx="0.00997041064" ixy="-0.00167006701" ixz="0.0035342808" iyy="0.0138158369" iyz="-0.0032023552" izz="0.015596564"/>
    </inertial>
  </link>
  <joint name="joint_27" type="revolute">
    <origin xyz="-0.303470033 -0.310945249 -0.0699765361" rpy="0.330890938 -1.88514211 -1.80231901"/>
    <parent link="link_26"/>
    <child link="link_27"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.05759401" upper="1.85501118" effort="100" velocity="5"/>
    <dynamics damping="0.932756228" friction="0.494528824"/>
  </joint>
  <link name="link_27">
    <inertial>
      <origin xyz="0.10048241 0.168300692 0.158080073" rpy="2.45286586 2.99877786 2.63741821"/>
      <mass value="5.3809837"/>
      <inertia ixx="0.0441381013" ixy="-0.00338443542" ixz="-0.00992297618" iyy="0.0532117635" iyz="-0.00449109972" izz="0.0312288891"/>
    </inertial>
  </link>
  <joint name="joint_28" type="continuous">
    <origin xyz="0.0125011218 -0.367235011 0.350611851" rpy="-0.152969527 -1.223531 -0.873343722"/>
    <parent link="link_27"/>
    <child link="link_28"/>
    <axis xyz="0.106209704 -0.828618583 0.549646016"/>
    <dynamics damping="1.21331647" friction="0.855336206"/>
  </joint>
  <link name="link_28">
    <inertial>
      <origin xyz="-0.152600872 -0.0792441498 0.150668063" rpy="2.98392282 -1.60542839 1.22995929"/>
      <mass value="4.15844216"/>
      <inertia ixx="0.0147344292" ixy="-0.0130417647" ixz="0.000701783975" iyy="0.0174428156" iyz="0.000515336188" izz="0.0295074655"/>
    </inertial>
  </link>
  <joint name="joint_29" type="revolute">
    <origin xyz="0.261964852 -0.390308863 -0.3751781" rpy="-2.61074134 0.407892981 -1.87268349"/>
    <parent link="link_15"/>
    <child link="link_29"/>
    <axis xyz="-0.610946535 0.0144871548 0.791539294"/>
    <limit lower="-1.7973723" upper="1.85238016" effort="100" velocity="5"/>
    <dynamics damping="0.544738123" friction="0.300979965"/>
  </joint>
  <link name="link_29">
    <inertial>
      <origin xyz="0.167110984 -0.188756175 0.181062348" rpy="-2.34705561 -0.888599039 2.62632609"/>
      <mass value="2.18857491"/>
      <inertia ixx="0.00987065568" ixy="0.00286387766" ixz="0.00209423755" iyy="0.00527113101" iyz="-0.00435323655" izz="0.00804116876"/>
    </inertial>
  </link>
  <joint name="joint_30" type="continuous">
    <origin xyz="0.325215273 -0.25821506 -0.279892639" rpy="-0.932205964 -1.0496848 0.604420138"/>
    <parent link="link_29"/>
    <child link="link_30"/>
    <axis xyz="-1 0 0"/>
  </joint>
  <link name="link_30">
    <inertial>
      <origin xyz="0.187051454 0.0391183347 -0.0578466051" rpy="-1.93964119 -2.53271783 0.620984688"/>
      <mass value="7.92766209"/>
      <inertia ixx="0.0222864959" ixy="0.000569003044" ixz="0.00431606742" iyy="0.0235889739" iyz="0.00407651825" izz="0.0153017868"/>
    </inertial>
  </link>
  <joint name="joint_31" type="continuous">
    <origin xyz="0.0795865045 -0.0103326203 0.110110256" rpy="2.54619258 -1.87449936 2.4667133"/>
    <parent link="link_30"/>
    <child link="link_31"/>
    <axis xyz="-0.721462857 0.177867762 -0.669219251"/>
  </joint>
  <link name="link_31">
    <inertial>
      <origin xyz="-0.0951286888 -0.0829506772 -0.0116071748" rpy="2.27002575 -2.50125201 1.79699032"/>
      <mass value="3.09052243"/>
      <inertia ixx="0.0283204174" ixy="-0.00514939571" ixz="0.00181944981" iyy="0.0296653914" iyz="0.000684537427" izz="0.024961668"/>
    </inertial>
  </link>
  <joint name="joint_32" type="revolute">
    <origin xyz="0.0661480597 -0.116251338 0.0984019037" rpy="-1.39644977 0.820922031 -1.34281862"/>
    <parent link="link_31"/>
    <child link="link_32"/>
    <axis xyz="0.894594865 0.420575095 -0.151051702"/>
    <limit lower="-0.508515648" upper="1.71846836" effort="100" velocity="5"/>
  </joint>
  <link name="link_32">
    <inertial>
      <origin xyz="0.129929287 -0.0653106063 -0.186603942" rpy="-0.391899683 2.91101136 -1.01114437"/>
      <mass value="1.91666391"/>
      <inertia ixx="0.00415788536" ixy="-0.0021729444" ixz="0.000602021564" iyy="0.00575754451" iyz="0.000519986743" izz="0.00495443909"/>
    </inertial>
  </link>
  <joint name="joint_33" type="revolute">
    <origin xyz="-0.394178132 0.2782725 0.280506251" rpy="1.9032236 -1.51085685 -0.899176899"/>
    <parent link="link_32"/>
    <child link="link_33"/>
    <axis xyz="0.936108069 0.291838321 0.196295891"/>
    <limit lower="-0.754578338" upper="1.8141862" effort="100" velocity="5"/>
  </joint>
  <link name="link_33">
    <inertial>
      <origin xyz="-0.00856261307 0.134187671 0.111201796" rpy="-0.919952902 -2.22090321 -2.97250904"/>
      <mass value="8.41384853"/>
      <inertia ixx="0.00983944245" ixy="-0.00279177164" ixz="0.00186552223" iyy="0.00903786845" iyz="-0.00116876863" izz="0.00812415784"/>
    </inertial>
  </link>
  <joint name="joint_34" type="revolute">
    <origin xyz="-0.377026496 -0.143925033 0.198934735" rpy="2.66407266 2.47361764 2.1299793"/>
    <parent link="link_33"/>
    <child link="link_34"/>
    <axis xyz="-0.0718821638 0.436883545 0.896641357"/>
    <limit lower="-0.84572283" upper="1.90075841" effort="100" velocity="5"/>
  </joint>
  <link name="link_34">
    <inertial>
      <origin xyz="-0.0722227441 -0.11079963 0.0733662565" rpy="-2.80577687 2.85457989 0.396158777"/>
      <mass value="6.41449858"/>
      <inertia ixx="0.0493824951" ixy="0.00783048068" ixz="-0.000831655765" iyy="0.0481821744" iyz="0.000306461644" izz="0.0500626967"/>
    </inertial>
  </link>
  <joint name="joint_35" type="continuous">
    <origin xyz="-0.210590109 -0.137845572 -0.399709521" rpy="-2.68772805 1.05561448 -2.41177146"/>
    <parent link="link_32"/>
    <child link="link_35"/>
    <axis xyz="0 0 -1"/>
  </joint>
  <link name="link_35">
    <inertial>
      <origin xyz="0.0776980017 -0.172994924 0.00997876361" rpy="1.87736937 2.16409436 -0.88118705"/>
      <mass value="2.14469978"/>
      <inertia ixx="0.0126268227" ixy="0.00379880874" ixz="-2.73224335e-05" iyy="0.0110218561" iyz="-2.11908692e-06" izz="0.0161091846"/>
    </inertial>
  </link>
  <joint name="joint_36" type="fixed">
    <origin xyz="0.0763907039 0.206221946 0.208478038" rpy="-1.27268786 -0.636982653 1.92746198"/>
    <parent link="link_35"/>
    <child link="link_36"/>
  </joint>
  <link name="link_36">
    <inertial>
      <origin xyz="0.0608694393 -0.165635507 0.158582302" rpy="2.42900209 1.38975055 -1.13499251"/>
      <mass value="7.37918337"/>
      <inertia ixx="0.0482002089" ixy="0.00778758112" ixz="0.00658106071" iyy="0.0653707799" iyz="0.0193341058" izz="0.0606877679"/>
    </inertial>
  </link>
  <joint name="joint_37" type="revolute">
    <origin xyz="-0.114902818 0.0520394782 0.241977129" rpy="-0.200025241 -2.89328399 2.73785116"/>
    <parent link="link_36"/>
    <child link="link_37"/>
    <axis xyz="-0.129712558 -0.290487755 0.948046158"/>
    <limit lower="-1.46547591" upper="0.960596665" effort="100" velocity="5"/>
    <dynamics damping="0.316000589" friction="0.25123953"/>
  </joint>
  <link name="link_37">
    <inertial>
      <origin xyz="-0.126328291 0.0125027486 0.170046652" rpy="-0.463974989 -0.936341525 -2.06081775"/>
      <mass value="3.15320227"/>
      <inertia ixx="0.013965184" ixy="-0.00177127299" ixz="-0.00175057285" iyy="0.0146482572" iyz="0.00456217858" izz="0.0233905026"/>
    </inertial>
  </link>
  <joint name="joint_38" type="continuous">
    <parent link="link_37"/>
    <child link="link_38"/>
    <axis xyz="0.448291784 -0.809766094 -0.378567497"/>
  </joint>
  <link name="link_38">
    <inertial>
      <origin xyz="-0.122831211 0.012568247 0.0985766351" rpy="3.03084682 1.67419858 1.60459305"/>
      <mass value="6.26874425"/>
      <inertia ixx="0.0472327321" ixy="0.00605412502" ixz="-0.00310662208" iyy="0.0480220555" iyz="-0.00422278321" izz="0.0362343468"/>
    </inertial>
  </link>
  <joint name="joint_39" type="fixed">
    <origin xyz="-0.362184551 -0.226576924 0.310967744" rpy="-2.42200266 -0.827059929 -2.21271453"/>
    <parent link="link_38"/>
    <child link="link_39"/>
  </joint>
  <link name="link_39">
    <inertial>
      <origin xyz="0.0015576312 -0.0348478941 0.134119903" rpy="1.48524658 0.342210228 -0.515276877"/>
      <mass value="6.82562223"/>
      <inertia ixx="0.0479908939" ixy="0.0026157544" ixz="-0.000752209473" iyy="0.0576310987" iyz="0.00741770116" izz="0.0532107732"/>
    </inertial>
  </link>
  <joint name="joint_40" type="revolute">
    <origin xyz="0.235109549 -0.225547963 -0.0133453079"/>
    <parent link="link_39"/>
    <child link="link_40"/>
    <axis xyz="-0.770854363 0.547411513 0.325767073"/>
    <limit lower="-1.3948017" upper="0.535748554" effort="100" velocity="5"/>
    <dynamics damping="0.323563154" friction="0.926411315"/>
  </joint>
  <link name="link_40">
    <inertial>
      <origin xyz="0.0286247922 0.1662402 -0.0311848902" rpy="-1.55741694 -0.145120777 1.53715508"/>
      <mass value="7.7650033"/>
      <inertia ixx="0.0677283547" ixy="0.0060510909" ixz="0.00269722383" iyy="0.0632631417" iyz="0.00621475079" izz="0.0890250282"/>
    </inertial>
  </link>
  <joint name="joint_41" type="revolute">
    <origin xyz="0.314902214 0.145027888 0.179307894" rpy="1.81008545 -0.519996688 2.12226346"/>
    <parent link="link_40"/>
    <child link="link_41"/>
    <axis xyz="0.53641548 -0.688125443 -0.488612124"/>
    <limit lower="-1.01893759" upper="0.987982938" effort="100" velocity="5"/>
  </joint>
  <link name="link_41">
    <inertial>
      <origin xyz="-0.0337764553 0.0816774785 0.0676499022" rpy="1.71355085 -1.3562328 1.67056133"/>
      <mass value="4.03318066"/>
      <inertia ixx="0.0351668092" ixy="-0.000978330995" ixz="1.50434615e-05" iyy="0.0356617572" iyz="-0.00112165718" izz="0.0398921004"/>
    </inertial>
  </link>
  <joint name="joint_42" type="revolute">
    <origin xyz="0.350038687 0.365957314 -0.314015177" rpy="-2.78482326 1.89951646 1.59045058"/>
    <parent link="link_38"/>
    <child link="link_42"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.00773701" upper="1.47670129" effort="100" velocity="5"/>
    <dynamics damping="1.0030811" friction="0.400024581"/>
  </joint>
  <link name="link_42">
    <inertial>
      <origin xyz="-0.105849314 0.064387573 0.1740381" rpy="0.187287272 0.396124788 -0.166988888"/>
      <mass value="7.23415103"/>
      <inertia ixx="0.0185421133" ixy="0.000572360042" ixz="-0.00640547763" iyy="0.0221194655" iyz="0.00603513162" izz="0.0178472581"/>
    </inertial>
  </link>
  <joint name="joint_43" type="revolute">
    <origin xyz="-0.364698633 0.0516934802 -0.0541637066" rpy="1.06878595 -1.88013993 -1.3248472"/>
    <parent link="link_42"/>
    <child link="link_43"/>
    <axis xyz="-0.946006382 0.320694728 -0.0471891481"/>
    <limit lower="-0.871787184" upper="1.30225101" effort="100" velocity="5"/>
  </joint>
  <link name="link_43">
    <inertial>
      <origin xyz="0.177737854 -0.0987278131 0.172738136" rpy="-0.260772618 -2.568453 0.435570017"/>
      <mass value="5.64713419"/>
      <inertia ixx="0.0488959897" ixy="-0.0018907157" ixz="-0.00450949893" iyy="0.0364088235" iyz="0.00593102008" izz="0.0425583777"/>
    </inertial>
  </link>
  <joint name="joint_44" type="continuous">
    <parent link="link_43"/>
    <child link="link_44"/>
    <axis xyz="0.424339155 0.796069273 -0.43152056"/>
  </joint>
  <link name="link_44">
    <inertial>
      <origin xyz="-0.11138951 0.157813136 0.0709812915" rpy="2.19426996 2.55165708 1.04597872"/>
      <mass value="7.45856163"/>
      <inertia ixx="0.0329571214" ixy="0.00989044962" ixz="-0.0118508826" iyy="0.0274505619" iyz="0.0150867644" izz="0.0280067889"/>
    </inertial>
  </link>
  <joint name="joint_45" type="revolute">
    <origin xyz="-0.168373916 -0.288980764 0.102667823" rpy="-2.27746721 0.963984176 1.34513781"/>
    <parent link="link_44"/>
    <child link="link_45"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.52089311" upper="1.10778941" effort="100" velocity="5"/>
  </joint>
  <link name="link_45">
    <inertial>
      <origin xyz="0.19978945 0.0931210037 0.0790882941" rpy="1.72653439 -2.46328617 1.68075862"/>
      <mass value="0.66985175"/>
      <inertia ixx="0.00222734418" ixy="-0.00108912979" ixz="7.30381061e-07" iyy="0.00334589297" iyz="-0.000148203865" izz="0.00319840726"/>
    </inertial>
  </link>
  <joint name="joint_46" type="continuous">
    <origin xyz="0.0430232249 -0.010295244 -0.318046993"/>
    <parent link="link_45"/>
    <child link="link_46"/>
    <axis xyz="0.199995846 0.175942713 0.963870232"/>
  </joint>
  <link name="link_46">
    <inertial>
      <origin xyz="-0.154912391 0.0610012424 0.0819455321" rpy="1.0606347 -0.574874289 0.217733691"/>
      <mass value="7.40502042"/>
      <inertia ixx="0.0672851663" ixy="0.0180313852" ixz="0.015364013" iyy="0.0736496082" iyz="0.00597633406" izz="0.0581342029"/>
    </inertial>
  </link>
  <joint name="joint_47" type="revolute">
    <parent link="link_4"/>
    <child link="link_47"/>
    <axis xyz="0.6473128 -0.32013395 -0.691737228"/>
    <limit lower="-0.973695763" upper="1.89168286" effort="100" velocity="5"/>
    <dynamics damping="0.70472771" friction="0.238848872"/>
  </joint>
  <link name="link_47">
    <inertial>
      <origin xyz="0.102870493 -0.136796641 0.149219066" rpy="2.55542696 -0.241952177 -1.948296"/>
      <mass value="3.09691156"/>
      <inertia ixx="0.0178199297" ixy="0.0056836718" ixz="0.00544863631" iyy="0.0183168897" iyz="-0.00180679174" izz="0.0159120447"/>
    </inertial>
  </link>
  <joint name="joint_48" type="revolute">
    <origin xyz="0.134614938 0.222993285 -0.343370641" rpy="2.45029976 -2.13350824 -0.603142042"/>
    <parent link="link_47"/>
    <child link="link_48"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.71643612" upper="0.711501056" effort="100" velocity="5"/>
    <dynamics damping="0.251037558" friction="0.770365253"/>
  </joint>
  <link name="link_48">
    <inertial>
      <origin xyz="0.00650173702 0.00341890003 -0.0843803977" rpy="-2.15493599 -0.913175602 2.87673145"/>
      <mass value="1.27488433"/>
      <inertia ixx="0.00937861481" ixy="-0.000302248525" ixz="0.000908782139" iyy="0.00951786179" iyz="-0.00109901425" izz="0.0121206483"/>
    </inertial>
  </link>
</robot>
