<?xml version="1.0"?>
<!-- ur10e_split.urdf: written by tests/urdf/make_ur10e_urdf.py from the UR10e's public DH parameters, link masses, centres of mass and inertias as cases/robots.yaml gives them (UR's DH page via UniversalRobots/Universal_Robots_ROS2_Description config/ur10e/*.yaml). Test data: do not edit by hand. -->
<robot name="ur10e_split_test">
  <link name="base_link"/>
  <link name="link1">
    <inertial>
      <origin xyz="-0.09134276368113181 0.056434500155438 0.14931221221085292" rpy="0 0 0"/>
      <mass value="7.369"/>
      <inertia ixx="0.02645989593998356" iyy="0.03516392745434162" izz="0.029306176605674812" ixy="-0.0013676709749531515" ixz="-0.007276503552444083" iyz="-0.0011590448436358501"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0.3 0.7 -1.2"/>
    <axis xyz="-0.644217687237691 0.22602632124962302 0.7306816499355124"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.09"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="-0.1441397667942744 0.20118642633055783 -0.12841192235123383" rpy="0 0 0"/>
      <mass value="5.220400000000001"/>
      <inertia ixx="0.06731432370890365" iyy="0.28810590054056995" izz="0.27187977575052635" ixy="0.06907996903866767" ixz="-0.09355570776572356" iyz="0.026978118756745502"/>
    </inertial>
  </link>
  <link name="link2_part">
    <inertial>
      <origin xyz="-0.09847263479653283 0.27486562199101866 -0.36829158775703436" rpy="0 0 0"/>
      <mass value="7.8306"/>
      <inertia ixx="0.4041425422680071" iyy="0.22654670960061885" izz="0.31013458846470715" ixy="0.1168045234626153" ixz="-0.09351094495181345" iyz="0.189320315136291"/>
    </inertial>
  </link>
  <joint name="link2_split" type="fixed">
    <parent link="link2"/>
    <child link="link2_part"/>
    <origin xyz="0.2 0.01 0.12" rpy="0.4 -0.3 1.0"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="-0.11641013608385077 0.040842956249806876 0.1320341741433471" rpy="2.79639099267705 -0.39498655293543644 1.1486941594774924"/>
    <axis xyz="0.3894183423086505 0.8716000993903873 -0.2977694098060606"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.09"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-0.16537967902217765 -0.08579999520010448 0.28255499480664564" rpy="0.2 0.9 -0.6000000000000001"/>
      <mass value="3.989"/>
      <inertia ixx="0.10860837349984104" iyy="0.28506731027585214" izz="0.2322043162243069" ixy="-0.06719119123686876" ixz="0.1236925363827519" iyz="0.04022125974752942"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="-0.5467902914112098 0.16975926614132927 -0.21818216878929772" rpy="1.7092625189427646 -0.08982155459149249 -1.5616358040917373"/>
    <axis xyz="-0.8912073600614354 -0.27146464334680387 -0.36339563671695296"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.09"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="-0.10867333582921569 0.06791786136931038 0.1285474856922173" rpy="0 0 0"/>
      <mass value="0.8400000000000001"/>
      <inertia ixx="0.001009173637214878" iyy="0.0010847963934772417" izz="0.0010100299693078807" ixy="-1.0676344855795701e-05" ixz="0.00016942440825981178" iyz="-2.0923513589393903e-05"/>
    </inertial>
  </link>
  <link name="link4_part">
    <inertial>
      <origin xyz="-0.15872548339017406 -0.021104393887744 0.0724769859193632" rpy="0 0 0"/>
      <mass value="1.26"/>
      <inertia ixx="0.001291559802923917" iyy="0.0017293088879848915" izz="0.001614831309091192" ixy="-0.00011811228041255962" ixz="7.52952152989094e-05" iyz="-3.277889751666306e-05"/>
    </inertial>
  </link>
  <joint name="link4_split" type="fixed">
    <parent link="link4"/>
    <child link="link4_part"/>
    <origin xyz="0 0.02 0" rpy="-1.0 0.5 0"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="-0.18062320920945232 -0.11608627750592324 0.5296872992338935" rpy="-3.0697623757537693 0.48982695694268263 -0.16712214713813264"/>
    <axis xyz="-0.5646424733950354 0.4660195429836132 0.6811788772383368"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.09"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="-0.036238659405914794 -0.011188979428871945 -0.10779929871665393" rpy="0 0 0"/>
      <mass value="1.98"/>
      <inertia ixx="0.002777616595330912" iyy="0.0028131683979916865" izz="0.0021692150066774016" ixy="-0.00015014775676923888" ixz="6.874787878813525e-05" iyz="0.00019064971713505973"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="-0.09833248674174541 0.08115730341059624 0.11862730147105635" rpy="-1.7531639181693424 0.13511600556063838 -0.3184877365815106"/>
    <axis xyz="-0.19866933079506122 1.2002353975045769e-16 -0.9800665778412416"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.09"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0.08925019368952683 -0.01660425301657251 0.020026021940363813" rpy="0 0 0"/>
      <mass value="0.246"/>
      <inertia ixx="0.000137904428996357" iyy="0.00015929799274734955" izz="0.00016279757825629355" ixy="4.029915170349481e-06" ixz="-5.574752268948985e-06" iyz="6.443312266920512e-07"/>
    </inertial>
  </link>
  <link name="link6_finger">
    <inertial>
      <origin xyz="-0.050246035901074 -0.07149160390111793 0.029526021940363814" rpy="0 0 0"/>
      <mass value="0.1845"/>
      <inertia ixx="0.00011200307404651586" iyy="0.00010563024226126402" izz="0.00012070418369222013" ixy="-7.686029077668506e-06" ixz="9.727524215609877e-07" iyz="3.4765922188643715e-06"/>
    </inertial>
  </link>
  <joint name="link6_finger_joint" type="prismatic">
    <parent link="link6"/>
    <child link="link6_finger"/>
    <origin xyz="0 0 -0.01" rpy="0 0 2.0"/>
    <axis xyz="0 1.0 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.09"/>
  </joint>
  <joint name="link6_finger2_joint" type="prismatic">
    <parent link="link6"/>
    <child link="link6_finger2"/>
    <origin xyz="0 0 -0.01" rpy="0 0 2.0"/>
    <axis xyz="0 -1.0 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.09"/>
    <mimic joint="link6_finger_joint"/>
  </joint>
  <link name="link6_finger2"/>
  <link name="link6_part">
    <inertial>
      <origin xyz="-0.04842744104742264 -0.07232389757421222 0.02552602194036381" rpy="0 0 0"/>
      <mass value="0.1845"/>
      <inertia ixx="0.00011354297679846655" iyy="0.00010741133950931334" izz="0.00012107318369222014" ixy="-7.546399017284205e-06" ixz="1.643813922558341e-06" iyz="3.1694758534925804e-06"/>
    </inertial>
  </link>
  <joint name="link6_split" type="fixed">
    <parent link="link6"/>
    <child link="link6_part"/>
    <origin xyz="0 0 -0.01" rpy="0 0 2.0"/>
  </joint>
  <joint name="joint6" type="continuous">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="-0.023810519295788087 1.4384821239092352e-17 -0.11746097935427281" rpy="2.9836658577591813 -0.39126013400038656 -2.60113719874536"/>
    <axis xyz="0.963558185417193 -0.1723274767153231 0.20459438918126793"/>
  </joint>
  <link name="flange"/>
  <joint name="link6-flange" type="fixed">
    <parent link="link6"/>
    <child link="flange"/>
    <origin xyz="0.11230270651037384 -0.02008476741117091 0.02384547605907678" rpy="-1.3639488301071776 0.08725070428280988 -1.729485993390066"/>
  </joint>
</robot>
