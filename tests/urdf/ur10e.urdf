<?xml version="1.0"?>
<!-- ur10e.urdf: written by tests/urdf/make_ur10e_urdf.py from the UR10e's public DH parameters, link masses, centres of mass and inertias as cases/robots.yaml gives them (UR's DH page via UniversalRobots/Universal_Robots_ROS2_Description config/ur10e/*.yaml). Test data: do not edit by hand. -->
<robot name="ur10e_test">
  <link name="base_link"/>
  <link name="base_link_inertia">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0061" iyy="0.0061" izz="0.0112" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="base_link-base_link_inertia" type="fixed">
    <parent link="base_link"/>
    <child link="base_link_inertia"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.021 -0.027 0.1807" rpy="0 0 0"/>
      <mass value="7.369"/>
      <inertia ixx="0.03408" iyy="0.02156" izz="0.03529" ixy="0.00425" ixz="1.999999999999974e-05" iyz="-7.999999999999917e-05"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.09"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="-0.23270000000000002 0 0.158" rpy="0 0 0"/>
      <mass value="13.051"/>
      <inertia ixx="0.02814" iyy="0.77068" izz="0.76943" ixy="5e-05" ixz="-0.01561" iyz="2e-05"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.1807" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.09"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="-0.33155 0 0.068" rpy="0 0 0"/>
      <mass value="3.989"/>
      <inertia ixx="0.01014" iyy="0.30928" izz="0.30646" ixy="8e-05" ixz="0.00916" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="-0.6127 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.09"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 -0.018 0.18115" rpy="0 0 0"/>
      <mass value="2.1"/>
      <inertia ixx="0.00296" iyy="0.00258" izz="0.00222" ixy="-6.123233995736766e-22" ixz="-1e-05" iyz="0.00023999999999999998"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="-0.57155 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.09"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0.018 0.11285" rpy="0 0 0"/>
      <mass value="1.98"/>
      <inertia ixx="0.00296" iyy="0.00258" izz="0.00222" ixy="-6.123233995736766e-22" ixz="1e-05" iyz="0.00024000000000000003"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.17415" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.09"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.09055" rpy="0 0 0"/>
      <mass value="0.615"/>
      <inertia ixx="0.0004" iyy="0.00041" izz="0.00034" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.11985" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="330" velocity="2.09"/>
  </joint>
  <link name="flange"/>
  <link name="tool0"/>
  <joint name="link6-flange" type="fixed">
    <parent link="link6"/>
    <child link="flange"/>
    <origin xyz="0 0 0.11655" rpy="0 0 0"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <parent link="flange"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.01" rpy="0.3 -0.19999999999999998 1.1"/>
  </joint>
</robot>
