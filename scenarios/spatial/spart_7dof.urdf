<?xml version="1.0"?>
<!-- The 7-DoF space manipulator of SPART's floating_7dof_manipulator.urdf (github.com/Matteodambr/SPART,
     URDF_models/; the SPART-2.0 example chaser), rebuilt here from its published values: the base (1579.2 kg,
     inertia diag(699.98, 1621.45, 1621.45) kg m^2), seven continuous joints, links of 10, 17, 10, 16, 10, 10 and 7 kg
     (booms of 1.774 and 1.604 m), and a 2 kg end-effector body fixed 0.294 m beyond joint 7 (merged into link 7 by
     ccsim's reader). Every mass, inertia, joint origin (including SPART's rounded 1.5708 and 3.1416) and axis is
     SPART's. The visuals are simplified (one primitive per link).
     SPART's chaser has no reaction wheels: the four below are ccsim's addition (scenarios/spatial/reach_7dof.yaml
     names them), a pyramid about the base's +z (spin axes 54.74 deg from it, 90 deg apart in azimuth, on a 0.4 m
     circle, so the chaser's CoM does not move), each rotor 8 kg, spin inertia 0.1 kg m^2 and transverse 0.05 kg m^2
     (a disk: twice the transverse), written in the base's axes: 0.05 + 0.05/3 on the diagonal, 0.05 a_i a_j off it. -->
<robot name="spart_7dof">
  <material name="bus"><color rgba="0.75 0.72 0.62 1"/></material>
  <material name="arm"><color rgba="0.85 0.86 0.88 1"/></material>
  <link name="Chaser_Base">
    <inertial><origin xyz="0 0 0"/><mass value="1579.20"/><inertia ixx="699.98" iyy="1621.45" izz="1621.45" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><box size="3.1083 1.6308 1.6308"/></geometry><material name="bus"/></visual>
  </link>
  <link name="rw1_rotor">
    <inertial><mass value="8"/><inertia ixx="0.066666666667" iyy="0.066666666667" izz="0.066666666667" ixy="0.016666666667" ixz="0.016666666667" iyz="0.016666666667"/></inertial>
  </link>
  <joint name="rw1" type="continuous"><parent link="Chaser_Base"/><child link="rw1_rotor"/><origin xyz="0.282842712475 0.282842712475 0"/><axis xyz="0.57735026919 0.57735026919 0.57735026919"/></joint>
  <link name="rw2_rotor">
    <inertial><mass value="8"/><inertia ixx="0.066666666667" iyy="0.066666666667" izz="0.066666666667" ixy="-0.016666666667" ixz="-0.016666666667" iyz="0.016666666667"/></inertial>
  </link>
  <joint name="rw2" type="continuous"><parent link="Chaser_Base"/><child link="rw2_rotor"/><origin xyz="-0.282842712475 0.282842712475 0"/><axis xyz="-0.57735026919 0.57735026919 0.57735026919"/></joint>
  <link name="rw3_rotor">
    <inertial><mass value="8"/><inertia ixx="0.066666666667" iyy="0.066666666667" izz="0.066666666667" ixy="0.016666666667" ixz="-0.016666666667" iyz="-0.016666666667"/></inertial>
  </link>
  <joint name="rw3" type="continuous"><parent link="Chaser_Base"/><child link="rw3_rotor"/><origin xyz="-0.282842712475 -0.282842712475 0"/><axis xyz="-0.57735026919 -0.57735026919 0.57735026919"/></joint>
  <link name="rw4_rotor">
    <inertial><mass value="8"/><inertia ixx="0.066666666667" iyy="0.066666666667" izz="0.066666666667" ixy="-0.016666666667" ixz="0.016666666667" iyz="-0.016666666667"/></inertial>
  </link>
  <joint name="rw4" type="continuous"><parent link="Chaser_Base"/><child link="rw4_rotor"/><origin xyz="0.282842712475 -0.282842712475 0"/><axis xyz="0.57735026919 -0.57735026919 0.57735026919"/></joint>
  <link name="Link_1">
    <inertial><origin xyz="0 0.042 0.128"/><mass value="10"/><inertia ixx="0.0645" iyy="0.0645" izz="0.0198" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.128" rpy="0 0 0"/><geometry><cylinder radius="0.063" length="0.256"/></geometry><material name="arm"/></visual>
  </link>
  <joint name="Joint_1" type="continuous"><parent link="Chaser_Base"/><child link="Link_1"/><origin xyz="1.5 0 0" rpy="3.1416 -1.570796 0"/><axis xyz="0 0 1"/></joint>
  <link name="Link_2">
    <inertial><origin xyz="0 -0.887 0.042"/><mass value="17"/><inertia ixx="4.4752" iyy="0.0337" izz="4.4752" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 -0.887 0.084" rpy="1.570796 0 0"/><geometry><cylinder radius="0.063" length="1.774"/></geometry><material name="arm"/></visual>
  </link>
  <joint name="Joint_2" type="continuous"><parent link="Link_1"/><child link="Link_2"/><origin xyz="0 0.084 0.256" rpy="-1.570796 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="Link_3">
    <inertial><origin xyz="0 0.042 0.063"/><mass value="10"/><inertia ixx="0.0232" iyy="0.0232" izz="0.0198" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.063" rpy="0 0 0"/><geometry><cylinder radius="0.063" length="0.126"/></geometry><material name="arm"/></visual>
  </link>
  <joint name="Joint_3" type="continuous"><parent link="Link_2"/><child link="Link_3"/><origin xyz="0 -1.774 0.084" rpy="1.5708 3.1416 0"/><axis xyz="0 0 1"/></joint>
  <link name="Link_4">
    <inertial><origin xyz="0 -0.802 0.042"/><mass value="16"/><inertia ixx="3.4463" iyy="0.0318" izz="3.4463" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 -0.802 0.084" rpy="1.5708 0 0"/><geometry><cylinder radius="0.063" length="1.604"/></geometry><material name="arm"/></visual>
  </link>
  <joint name="Joint_4" type="continuous"><parent link="Link_3"/><child link="Link_4"/><origin xyz="0 0.084 0.126" rpy="-1.5708 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="Link_5">
    <inertial><origin xyz="0 -0.042 0.063"/><mass value="10"/><inertia ixx="0.0232" iyy="0.0232" izz="0.0198" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.063" rpy="0 0 0"/><geometry><cylinder radius="0.063" length="0.126"/></geometry><material name="arm"/></visual>
  </link>
  <joint name="Joint_5" type="continuous"><parent link="Link_4"/><child link="Link_5"/><origin xyz="0 -1.604 0.084" rpy="1.5708 3.1416 0"/><axis xyz="0 0 1"/></joint>
  <link name="Link_6">
    <inertial><origin xyz="0 0.063 0.042"/><mass value="10"/><inertia ixx="0.0232" iyy="0.0198" izz="0.0232" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0.063 0.084" rpy="-1.5708 0 0"/><geometry><cylinder radius="0.063" length="0.126"/></geometry><material name="arm"/></visual>
  </link>
  <joint name="Joint_6" type="continuous"><parent link="Link_5"/><child link="Link_6"/><origin xyz="0 -0.084 0.126" rpy="1.5708 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="Link_7">
    <inertial><origin xyz="0 0 0.24275"/><mass value="7"/><inertia ixx="0.0574" iyy="0.0574" izz="0.0139" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.147" rpy="0 0 0"/><geometry><cylinder radius="0.063" length="0.294"/></geometry><material name="arm"/></visual>
  </link>
  <joint name="Joint_7" type="continuous"><parent link="Link_6"/><child link="Link_7"/><origin xyz="0 0.126 0.084" rpy="-1.5708 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="Link_EE">
    <inertial><origin xyz="0 0 0"/><mass value="2"/><inertia ixx="0.0032" iyy="0.0032" izz="0.0032" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><sphere radius="0.063"/></geometry><material name="arm"/></visual>
  </link>
  <joint name="Joint_EE" type="fixed"><parent link="Link_7"/><child link="Link_EE"/><origin xyz="0 0 0.294"/></joint>
</robot>
