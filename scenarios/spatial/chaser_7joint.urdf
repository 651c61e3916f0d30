<?xml version="1.0"?>
<!-- scenarios/tests/spatial_7joint.yaml's chaser as a URDF: a 100 kg base with a product of inertia, four reaction
     wheels in a pyramid (spin axes 54.74 deg from +z) and a 7-joint arm. scenarios/spatial/urdf_7joint.yaml reads it;
     tests/scenario/urdf_test.cpp checks that it gives the YAML description's numbers. Each wheel's inertia is the
     rotor's (spin 0.02, transverse 0.011 kg m^2) written in the base's axes: 0.011 + 0.009/3 on the diagonal,
     0.009 a_i a_j off it. -->
<robot name="chaser_7joint">
  <link name="base">
    <inertial><mass value="100"/><inertia ixx="10" iyy="12" izz="8" ixy="0.1" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="rw1_rotor">
    <inertial><mass value="1"/><inertia ixx="0.014" iyy="0.014" izz="0.014" ixy="0.003" ixz="0.003" iyz="0.003"/></inertial>
  </link>
  <joint name="rw1" type="continuous"><parent link="base"/><child link="rw1_rotor"/><origin xyz="0.212132 0.212132 -0.2"/><axis xyz="0.57735027 0.57735027 0.57735027"/></joint>
  <link name="rw2_rotor">
    <inertial><mass value="1"/><inertia ixx="0.014" iyy="0.014" izz="0.014" ixy="-0.003" ixz="-0.003" iyz="0.003"/></inertial>
  </link>
  <joint name="rw2" type="continuous"><parent link="base"/><child link="rw2_rotor"/><origin xyz="-0.212132 0.212132 -0.2"/><axis xyz="-0.57735027 0.57735027 0.57735027"/></joint>
  <link name="rw3_rotor">
    <inertial><mass value="1"/><inertia ixx="0.014" iyy="0.014" izz="0.014" ixy="0.003" ixz="-0.003" iyz="-0.003"/></inertial>
  </link>
  <joint name="rw3" type="continuous"><parent link="base"/><child link="rw3_rotor"/><origin xyz="-0.212132 -0.212132 -0.2"/><axis xyz="-0.57735027 -0.57735027 0.57735027"/></joint>
  <link name="rw4_rotor">
    <inertial><mass value="1"/><inertia ixx="0.014" iyy="0.014" izz="0.014" ixy="-0.003" ixz="0.003" iyz="-0.003"/></inertial>
  </link>
  <joint name="rw4" type="continuous"><parent link="base"/><child link="rw4_rotor"/><origin xyz="0.212132 -0.212132 -0.2"/><axis xyz="0.57735027 -0.57735027 0.57735027"/></joint>
  <link name="link1">
    <inertial><origin xyz="0.0 0.0 0.15"/><mass value="2.0"/><inertia ixx="0.05" iyy="0.05" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="joint1" type="revolute"><parent link="base"/><child link="link1"/><origin xyz="0.1 0.05 0.6" rpy="0 0 0"/><axis xyz="0.0 0.0 1.0"/><limit lower="-3.1" upper="3.1" effort="20" velocity="1.5"/></joint>
  <link name="link2">
    <inertial><origin xyz="0.0 0.0 0.15"/><mass value="2.0"/><inertia ixx="0.05" iyy="0.05" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="joint2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0.0 0.0 0.3" rpy="0.17453292519943295 0 0"/><axis xyz="0.0 1.0 0.0"/><limit lower="-3.1" upper="3.1" effort="20" velocity="1.5"/></joint>
  <link name="link3">
    <inertial><origin xyz="0.0 0.0 0.15"/><mass value="1.8"/><inertia ixx="0.04" iyy="0.04" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="joint3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0.0 0.0 0.3" rpy="0 0 0"/><axis xyz="0.0 0.0 1.0"/><limit lower="-3.1" upper="3.1" effort="20" velocity="1.5"/></joint>
  <link name="link4">
    <inertial><origin xyz="0.0 0.0 0.15"/><mass value="1.6"/><inertia ixx="0.04" iyy="0.04" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="joint4" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="0.0 0.0 0.3" rpy="0 -0.2617993877991494 0"/><axis xyz="0.0 1.0 0.0"/><limit lower="-3.1" upper="3.1" effort="20" velocity="1.5"/></joint>
  <link name="link5">
    <inertial><origin xyz="0.0 0.0 0.15"/><mass value="1.4"/><inertia ixx="0.03" iyy="0.03" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="joint5" type="revolute"><parent link="link4"/><child link="link5"/><origin xyz="0.0 0.0 0.3" rpy="0 0 0"/><axis xyz="0.0 0.0 1.0"/><limit lower="-3.1" upper="3.1" effort="20" velocity="1.5"/></joint>
  <link name="link6">
    <inertial><origin xyz="0.0 0.0 0.15"/><mass value="1.2"/><inertia ixx="0.02" iyy="0.02" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="joint6" type="revolute"><parent link="link5"/><child link="link6"/><origin xyz="0.0 0.0 0.3" rpy="0 0 0.3490658503988659"/><axis xyz="0.0 1.0 0.0"/><limit lower="-3.1" upper="3.1" effort="20" velocity="1.5"/></joint>
  <link name="link7">
    <inertial><origin xyz="0.0 0.0 0.1"/><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="joint7" type="revolute"><parent link="link6"/><child link="link7"/><origin xyz="0.0 0.0 0.3" rpy="0 0 0"/><axis xyz="1.0 0.0 0.0"/><limit lower="-3.1" upper="3.1" effort="20" velocity="1.5"/></joint>
</robot>
