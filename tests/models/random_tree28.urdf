<?xml version="1.0"?>
<!-- random-urdf.py: seed 11, dof 28, 3D, prismatic fraction 0.2, branches 2, fixed fraction 0.1, shuffled -->
<robot name="random_s11_n28">
  <joint name="joint_24" type="continuous">
    <origin xyz="0.129678623 -0.334632857 -0.156955811"/>
    <parent link="link_23"/>
    <child link="link_24"/>
    <axis xyz="0 0 -1"/>
  </joint>
  <joint name="joint_20" type="prismatic">
    <origin xyz="-0.184195354 0.343580289 0.130874221" rpy="1.55665051 -2.97281806 1.71209241"/>
    <parent link="link_19"/>
    <child link="link_20"/>
    <axis xyz="-0.665223571 -0.735632302 -0.127760388"/>
    <limit lower="-0.221213991" upper="0.149442773" effort="100" velocity="1"/>
  </joint>
  <link name="link_18">
    <inertial>
      <origin xyz="-0.0225414085 0.00190451458 0.104522101" rpy="0.929971657 -3.07385847 -1.51702726"/>
      <mass value="5.07643095"/>
      <inertia ixx="0.00730380962" ixy="0.000794869231" ixz="0.00254217551" iyy="0.00788796899" iyz="-0.00159856123" izz="0.00705765063"/>
    </inertial>
  </link>
  <link name="link_28">
    <inertial>
      <origin xyz="-0.0460093797 0.0110344821 0.00632732443" rpy="-1.41654349 3.08030435 0.989936297"/>
      <mass value="3.55233481"/>
      <inertia ixx="0.0298598207" ixy="-0.00388035395" ixz="0.00318108207" iyy="0.0237964332" iyz="0.00758254663" izz="0.0274602608"/>
    </inertial>
  </link>
  <link name="link_27">
    <inertial>
      <origin xyz="0.0336265727 0.163717973 -0.185450142" rpy="-2.4587618 -1.98209308 -1.77585224"/>
      <mass value="0.780228779"/>
      <inertia ixx="0.00296288754" ixy="-0.000353698219" ixz="0.00057587758" iyy="0.00168455347" iyz="0.000891177698" izz="0.00245376256"/>
    </inertial>
  </link>
  <link name="link_23">
    <inertial>
      <origin xyz="0.025686522 -0.00605725701 0.074130769" rpy="-1.26373283 1.73103749 -2.66357234"/>
      <mass value="7.51182665"/>
      <inertia ixx="0.0548236485" ixy="-0.0100128757" ixz="-0.00341086105" iyy="0.0271069043" iyz="-0.00811976583" izz="0.0582199933"/>
    </inertial>
  </link>
  <joint name="joint_18" type="continuous">
    <origin xyz="-0.15864847 -0.319309449 0.310438534" rpy="3.08239932 2.53026777 -2.83013635"/>
    <parent link="link_17"/>
    <child link="link_18"/>
    <axis xyz="0.94033339 -0.232486244 0.248441668"/>
    <dynamics damping="0.153667933" friction="0.514698118"/>
  </joint>
  <joint name="joint_25" type="revolute">
    <origin xyz="-0.110644634 -0.107548612 -0.109350576"/>
    <parent link="link_24"/>
    <child link="link_25"/>
    <axis xyz="-0.407097816 0.266282644 -0.873707572"/>
    <limit lower="-0.745435462" upper="1.34416881" effort="100" velocity="5"/>
    <dynamics damping="1.51789471" friction="0.880898244"/>
  </joint>
  <joint name="joint_2" type="prismatic">
    <origin xyz="-0.0910640355 -0.340575206 -0.233013352" rpy="0.85820398 -3.04414627 -0.825138023"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="-0.0266848516 0.696921928 0.716650365"/>
    <limit lower="-0.0919101928" upper="0.0839344886" effort="100" velocity="1"/>
    <dynamics damping="1.25448975" friction="0.310811288"/>
  </joint>
  <link name="link_10">
    <inertial>
      <origin xyz="0.115162366 -0.14379992 -0.140529779" rpy="0.10382912 1.40470904 2.13613499"/>
      <mass value="7.72868825"/>
      <inertia ixx="0.0345220176" ixy="0.0025470978" ixz="-0.0154675832" iyy="0.0386938694" iyz="0.011335742" izz="0.0376400198"/>
    </inertial>
  </link>
  <link name="link_9">
    <inertial>
      <origin xyz="0.0870647822 -0.114681368 0.159993495" rpy="3.01902751 2.99933205 0.23220517"/>
      <mass value="8.00831896"/>
      <inertia ixx="0.0738530121" ixy="-0.00651526472" ixz="0.00257103068" iyy="0.0755132886" iyz="0.00415345645" izz="0.0432126401"/>
    </inertial>
  </link>
  <joint name="joint_1" type="revolute">
    <origin xyz="0.338278163 -0.292322825 0.165612823" rpy="-3.07276027 -0.220289444 -0.0827916987"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0.216304148 0.53053384 0.819601343"/>
    <limit lower="-1.37115426" upper="1.07562768" effort="100" velocity="5"/>
    <dynamics damping="1.98010449" friction="0.000470908506"/>
  </joint>
  <link name="link_14">
  </link>
  <joint name="joint_8" type="continuous">
    <parent link="link_7"/>
    <child link="link_8"/>
    <axis xyz="0 -1 0"/>
    <dynamics damping="0.0215333366" friction="0.472199504"/>
  </joint>
  <joint name="joint_21" type="continuous">
    <origin xyz="-0.359680202 -0.0662736269 -0.305628084" rpy="2.26904123 -0.900398854 -2.16943228"/>
    <parent link="link_20"/>
    <child link="link_21"/>
    <axis xyz="-0.281529553 0.612671338 0.738495052"/>
  </joint>
  <joint name="joint_9" type="revolute">
    <parent link="link_8"/>
    <child link="link_9"/>
    <axis xyz="-0.450318555 -0.629174688 -0.633523804"/>
    <limit lower="-1.43479585" upper="1.35322107" effort="100" velocity="5"/>
  </joint>
  <link name="link_24">
    <inertial>
      <origin xyz="0.121219772 -0.078094183 -0.0729523026" rpy="-0.630883962 2.73108725 2.48014548"/>
      <mass value="3.79066563"/>
      <inertia ixx="0.0138601757" ixy="-0.00431023897" ixz="0.00118848217" iyy="0.0186804087" iyz="-0.00471649613" izz="0.019747095"/>
    </inertial>
  </link>
  <link name="link_17">
    <inertial>
      <origin xyz="0.0155495545 -0.0520527638 -0.027342499" rpy="-2.00088322 -1.84204916 -1.98035052"/>
      <mass value="7.6714687"/>
      <inertia ixx="0.0232787099" ixy="0.011608032" ixz="0.00685096206" iyy="0.0238491666" iyz="-0.00795797085" izz="0.0352348606"/>
    </inertial>
  </link>
  <joint name="joint_26" type="continuous">
    <origin xyz="-0.332240075 0.107302413 -0.284897649" rpy="1.54435378 0.936215909 -1.5993833"/>
    <parent link="link_25"/>
    <child link="link_26"/>
    <axis xyz="0 -1 0"/>
    <dynamics damping="0.675627169" friction="0.968271481"/>
  </joint>
  <link name="link_26">
    <inertial>
      <origin xyz="0.0666945706 0.141401616 0.122362904" rpy="2.09750147 2.4419407 2.87635903"/>
      <mass value="6.78939615"/>
      <inertia ixx="0.0411197337" ixy="-0.00195221057" ixz="-0.0025469928" iyy="0.0379406194" iyz="-0.00632479178" izz="0.0378450082"/>
    </inertial>
  </link>
  <link name="link_8">
    <inertial>
      <origin xyz="-0.0425935154 0.116772895 0.162494794" rpy="-2.5936382 2.71813001 1.39723701"/>
      <mass value="7.19887536"/>
      <inertia ixx="0.00939288466" ixy="-0.000409248755" ixz="-0.00118708408" iyy="0.0129445802" iyz="-0.00145316217" izz="0.0110538649"/>
    </inertial>
  </link>
  <joint name="joint_16" type="revolute">
    <origin xyz="0.242274982 -0.0143411272 -0.380556232" rpy="1.64617694 0.712283602 2.54532558"/>
    <parent link="link_15"/>
    <child link="link_16"/>
    <axis xyz="0.324005555 0.811945539 0.485556219"/>
    <limit lower="-1.57535832" upper="1.50940677" effort="100" velocity="5"/>
  </joint>
  <link name="link_19">
    <inertial>
      <origin xyz="-0.0281686755 -0.00218675011 -0.0862256481" rpy="-0.637317822 -1.17875978 0.191059081"/>
      <mass value="9.5623709"/>
      <inertia ixx="0.068435868" ixy="-0.0187428617" ixz="0.00183391913" iyy="0.0349584802" iyz="0.00412110999" izz="0.0763992922"/>
    </inertial>
  </link>
  <link name="link_22">
    <inertial>
      <origin xyz="-0.0646978577 -0.0022376992 -0.146655" rpy="2.32231766 1.89910895 -0.331063801"/>
      <mass value="2.92722612"/>
      <inertia ixx="0.026059848" ixy="0.00420839785" ixz="0.00436498512" iyy="0.0181440442" iyz="0.00523588589" izz="0.0210918972"/>
    </inertial>
  </link>
  <link name="link_25">
    <inertial>
      <origin xyz="-0.17437741 0.0187264362 0.11522515" rpy="-2.61351502 -2.62842855 1.48949142"/>
      <mass value="2.95825843"/>
      <inertia ixx="0.00785738596" ixy="0.00219792168" ixz="-0.000713218112" iyy="0.0129423449" iyz="-0.00101922623" izz="0.00750941195"/>
    </inertial>
  </link>
  <link name="link_11">
    <inertial>
      <origin xyz="0.0420910996 -0.188897793 0.187761945" rpy="0.100642627 -0.624649563 1.89166959"/>
      <mass value="2.24074781"/>
      <inertia ixx="0.0260102933" ixy="0.000739620284" ixz="0.00340251035" iyy="0.018995853" iyz="0.00223690883" izz="0.0219429917"/>
    </inertial>
  </link>
  <joint name="joint_17" type="revolute">
    <origin xyz="0.337490023 0.0838978122 -0.324158677" rpy="1.83688385 -1.1077462 -2.60862076"/>
    <parent link="link_16"/>
    <child link="link_17"/>
    <axis xyz="0.241178815 0.688932767 -0.683523534"/>
    <limit lower="-0.590620148" upper="1.35452594" effort="100" velocity="5"/>
    <dynamics damping="1.16922972" friction="0.340974546"/>
  </joint>
  <joint name="joint_28" type="prismatic">
    <origin xyz="0.173794988 0.0758288414 -0.220832542"/>
    <parent link="link_27"/>
    <child link="link_28"/>
    <axis xyz="0.318138496 -0.358559391 0.87762353"/>
    <limit lower="-0.0957179015" upper="0.169872782" effort="100" velocity="1"/>
    <dynamics damping="1.77483801" friction="0.914253004"/>
  </joint>
  <joint name="joint_12" type="continuous">
    <origin xyz="-0.00716764275 0.152789409 -0.347279817" rpy="0.243256287 -0.541773387 2.87056795"/>
    <parent link="link_11"/>
    <child link="link_12"/>
    <axis xyz="-0.227561731 -0.117271111 0.966676339"/>
    <dynamics damping="0.867355181" friction="0.815717056"/>
  </joint>
  <link name="base_link">
    <inertial>
      <origin xyz="0.0264966983 -0.120603947 0.0699636676" rpy="-1.02483253 -1.18620489 -3.04640547"/>
      <mass value="0.365526631"/>
      <inertia ixx="0.00307336667" ixy="-0.000107034665" ixz="0.0010007943" iyy="0.00258588526" iyz="-4.8066509e-05" izz="0.00222225741"/>
    </inertial>
  </link>
  <joint name="joint_10" type="fixed">
    <origin xyz="-0.143684219 0.327991776 0.28462677" rpy="-0.951858322 -2.62151718 -0.371328758"/>
    <parent link="link_9"/>
    <child link="link_10"/>
  </joint>
  <link name="link_21">
    <inertial>
      <origin xyz="-0.0075584587 0.00117938189 -0.0765591419" rpy="0.0461939732 2.17751107 -1.4152547"/>
      <mass value="6.46801295"/>
      <inertia ixx="0.0324961621" ixy="0.00251942759" ixz="0.00181116505" iyy="0.0456444964" iyz="0.00753189497" izz="0.0420390261"/>
    </inertial>
  </link>
  <joint name="joint_30" type="prismatic">
    <origin xyz="0.154953494 -0.333712864 0.198876539" rpy="0.272746487 0.0375027735 -3.02201514"/>
    <parent link="link_29"/>
    <child link="link_30"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.277263671" upper="0.256581534" effort="100" velocity="1"/>
    <dynamics damping="1.08674271" friction="0.525672775"/>
  </joint>
  <link name="link_15">
    <inertial>
      <origin xyz="0.128389615 -0.055470654 0.0818846598" rpy="0.846103682 -0.983337978 3.13271238"/>
      <mass value="5.52411228"/>
      <inertia ixx="0.0317130882" ixy="0.00571980097" ixz="0.00736217249" iyy="0.0251123401" iyz="0.00163004222" izz="0.0273244639"/>
    </inertial>
  </link>
  <link name="link_12">
    <inertial>
      <origin xyz="-0.190885624 -0.122357359 -0.109096271" rpy="1.1751695 -1.1178902 -0.908881031"/>
      <mass value="9.02544359"/>
      <inertia ixx="0.0256392723" ixy="0.00345617324" ixz="-0.000394960683" iyy="0.0139275156" iyz="3.85589214e-05" izz="0.0218065831"/>
    </inertial>
  </link>
  <joint name="joint_5" type="continuous">
    <origin xyz="-0.0966588641 -0.39004226 -0.342200726" rpy="-2.57203176 -2.41537994 -1.52553683"/>
    <parent link="link_3"/>
    <child link="link_5"/>
    <axis xyz="-0.47629373 0.864445793 -0.160865638"/>
  </joint>
  <joint name="joint_7" type="prismatic">
    <origin xyz="0.340585495 0.264716914 -0.0939615153" rpy="0.12550861 1.08163338 1.35890586"/>
    <parent link="link_6"/>
    <child link="link_7"/>
    <axis xyz="-0.649060535 -0.647238883 0.399752737"/>
    <limit lower="-0.148111363" upper="0.219563678" effort="100" velocity="1"/>
    <dynamics damping="0.708429431" friction="0.649286365"/>
  </joint>
  <joint name="joint_31" type="revolute">
    <origin xyz="0.123149171 -0.390121449 -0.0982985991" rpy="1.31950784 -1.64947472 0.402852113"/>
    <parent link="link_30"/>
    <child link="link_31"/>
    <axis xyz="0.995585825 0.0655965208 0.0671264561"/>
    <limit lower="-1.07589985" upper="0.935590505" effort="100" velocity="5"/>
    <dynamics damping="1.0795352" friction="0.298205904"/>
  </joint>
  <link name="link_16">
    <inertial>
      <origin xyz="-0.050738424 0.0536025247 -0.183648941" rpy="-1.88325306 -0.578330444 -0.882359543"/>
      <mass value="1.51761259"/>
      <inertia ixx="0.00562784556" ixy="0.00105312733" ixz="2.79248456e-05" iyy="0.000716977497" iyz="-2.02825371e-05" izz="0.0058820462"/>
    </inertial>
  </link>
  <link name="link_30">
    <inertial>
      <origin xyz="-0.0561162023 0.0748377357 -0.157699193" rpy="-0.664532823 -0.240276372 2.93367144"/>
      <mass value="1.74400489"/>
      <inertia ixx="0.00866067083" ixy="-0.000938659161" ixz="0.00337737947" iyy="0.0105819222" iyz="0.00137831364" izz="0.00602559946"/>
    </inertial>
  </link>
  <joint name="joint_11" type="revolute">
    <origin xyz="0.356597918 -0.00593496216 0.3593235" rpy="-2.60109101 -1.75040641 0.167531111"/>
    <parent link="link_10"/>
    <child link="link_11"/>
    <axis xyz="-0.0794260428 -0.593969814 -0.800556908"/>
    <limit lower="-1.16004337" upper="0.967546344" effort="100" velocity="5"/>
    <dynamics damping="1.69052113" friction="0.900525038"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="-0.00699351548 -0.168600877 -0.181039372" rpy="-2.45642849 0.0776339476 -1.53825788"/>
      <mass value="2.43815701"/>
      <inertia ixx="0.0160237433" ixy="-0.00236920693" ixz="0.002229494" iyy="0.0115285216" iyz="0.000173740463" izz="0.00917203957"/>
    </inertial>
  </link>
  <link name="link_13">
    <inertial>
      <origin xyz="0.0118476069 0.140503268 0.0446844565" rpy="2.24161566 -1.67975686 1.51281242"/>
      <mass value="4.48040492"/>
      <inertia ixx="0.0146927433" ixy="0.0023050254" ixz="9.25593295e-05" iyy="0.0154475193" iyz="0.000182313882" izz="0.0164577509"/>
    </inertial>
  </link>
  <joint name="joint_14" type="fixed">
    <origin xyz="0.322142024 -0.147300961 -0.148009253" rpy="2.65632321 -1.77095152 3.13124943"/>
    <parent link="link_4"/>
    <child link="link_14"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0.071900505 0.338869894 -0.0201656824" rpy="-0.895529506 -1.18246592 -2.93084299"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="-0.812654223 0.519506876 0.264018407"/>
    <limit lower="-1.53340542" upper="0.70490871" effort="100" velocity="5"/>
    <dynamics damping="0.906181522" friction="0.3677759"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0.111978458 0.0640526352 -0.00548107846" rpy="2.4907706 -0.829686133 -2.24171248"/>
      <mass value="5.50426795"/>
      <inertia ixx="0.0177014013" ixy="-3.35300215e-05" ixz="-0.000331189501" iyy="0.0185813686" iyz="0.00240394241" izz="0.0239353242"/>
    </inertial>
  </link>
  <joint name="joint_27" type="revolute">
    <origin xyz="0.0190849207 0.168069124 0.241802735" rpy="-0.492533109 -0.499785766 -2.22305732"/>
    <parent link="link_26"/>
    <child link="link_27"/>
    <axis xyz="0.943916995 -0.053372458 0.325840585"/>
    <limit lower="-1.36258224" upper="0.938036564" effort="100" velocity="5"/>
  </joint>
  <link name="link_7">
    <inertial>
      <origin xyz="0.193605046 -0.153878065 -0.15639192" rpy="0.222371865 0.879117134 -0.82508842"/>
      <mass value="5.72758198"/>
      <inertia ixx="0.0266538581" ixy="-0.00258692275" ixz="-0.00151325919" iyy="0.0195081272" iyz="-0.00443037995" izz="0.0139348982"/>
    </inertial>
  </link>
  <link name="link_31">
    <inertial>
      <origin xyz="0.0251233264 0.0895168175 -0.0673366146" rpy="2.05387919 -2.56181982 -2.256779"/>
      <mass value="3.50641846"/>
      <inertia ixx="0.0162209524" ixy="0.00115115871" ixz="0.000445786595" iyy="0.0154421376" iyz="0.00234810251" izz="0.00807284593"/>
    </inertial>
  </link>
  <joint name="joint_3" type="prismatic">
    <origin xyz="-0.0867112264 -0.0633477579 0.323859248" rpy="-0.0565517647 0.126129996 2.6969705"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0.576874861 0.587115394 -0.567900439"/>
    <limit lower="-0.281464982" upper="0.103100062" effort="100" velocity="1"/>
  </joint>
  <link name="link_29">
    <inertial>
      <origin xyz="0.166490843 -0.140389935 -0.148633978" rpy="-0.931622313 0.721706723 0.175601996"/>
      <mass value="1.48494111"/>
      <inertia ixx="0.00959806487" ixy="-0.00107030818" ixz="0.000655535427" iyy="0.00871686901" iyz="-0.00016954825" izz="0.0104700224"/>
    </inertial>
  </link>
  <joint name="joint_19" type="continuous">
    <origin xyz="-0.127321782 0.0323900134 -0.0674501957"/>
    <parent link="link_18"/>
    <child link="link_19"/>
    <axis xyz="0.343554179 -0.577209659 -0.740810053"/>
  </joint>
  <joint name="joint_15" type="continuous">
    <parent link="link_14"/>
    <child link="link_15"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.869594467" friction="0.941190291"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0.0307839337 -0.183156872 -0.141456559" rpy="-0.36730445 -3.08142965 0.693243702"/>
      <mass value="8.67047263"/>
      <inertia ixx="0.090214934" ixy="-0.00875499508" ixz="-0.00126879212" iyy="0.124689524" iyz="-0.000523599174" izz="0.0886452948"/>
    </inertial>
  </link>
  <joint name="joint_13" type="fixed">
    <origin xyz="-0.316091594 0.184715 -0.301773323" rpy="0.0657790054 -1.56731768 -1.89922566"/>
    <parent link="link_12"/>
    <child link="link_13"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0.158261165 -0.183771024 -0.174344394" rpy="3.01819101 2.0222911 -2.43266478"/>
      <mass value="7.59537099"/>
      <inertia ixx="0.00789215219" ixy="-6.80560044e-05" ixz="9.26133108e-05" iyy="0.00777107904" iyz="-0.000151513647" izz="0.00816518814"/>
    </inertial>
  </link>
  <joint name="joint_29" type="revolute">
    <origin xyz="-0.391298277 -0.0218831962 -0.102751556"/>
    <parent link="link_28"/>
    <child link="link_29"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.78289154" upper="1.86215811" effort="100" velocity="5"/>
  </joint>
  <joint name="joint_6" type="continuous">
    <origin xyz="0.0147156964 0.203017032 -0.125980582" rpy="2.70366363 -0.0106120362 -1.62430578"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="-0.0909102626 -0.0037499354 0.995852028"/>
  </joint>
  <joint name="joint_23" type="continuous">
    <origin xyz="0.270391481 0.215150423 -0.0445290957" rpy="1.55396239 -0.690361069 -2.19481017"/>
    <parent link="link_22"/>
    <child link="link_23"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <link name="link_20">
    <inertial>
      <origin xyz="-0.160610819 0.124067368 0.163789166" rpy="-2.23452343 2.88996877 -1.60105619"/>
      <mass value="7.28604791"/>
      <inertia ixx="0.0382439509" ixy="-0.00934794442" ixz="-0.00256455129" iyy="0.0150697426" iyz="-0.00256324626" izz="0.0414071915"/>
    </inertial>
  </link>
  <joint name="joint_22" type="revolute">
    <origin xyz="0.180060396 0.15923172 -0.247980287" rpy="-1.39084169 -1.6371717 2.83934443"/>
    <parent link="link_21"/>
    <child link="link_22"/>
    <axis xyz="-0.432431417 -0.618903123 -0.655714872"/>
    <limit lower="-1.98578632" upper="0.889278342" effort="100" velocity="5"/>
    <dynamics damping="0.076090397" friction="0.222561252"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="-0.168932277 0.142918233 0.177695739" rpy="-2.95140278 -0.000467030263 -3.05028205"/>
      <mass value="0.635756388"/>
      <inertia ixx="0.00558891779" ixy="0.00136156609" ixz="-0.000184581393" iyy="0.00552522276" iyz="0.000519911039" izz="0.00308790495"/>
    </inertial>
  </link>
  <link name="link_3">
    <inertial>
      <origin xyz="-0.163123151 -0.144636676 -0.0198617012" rpy="-1.06207854 1.46338592 0.137846608"/>
      <mass value="7.5400541"/>
      <inertia ixx="0.0112392073" ixy="-0.00450596304" ixz="-0.000430519679" iyy="0.0114147078" iyz="-0.00268533218" izz="0.0123837687"/>
    </inertial>
  </link>
</robot>
