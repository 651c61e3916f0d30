# The paper's Table I system described with the spatial keys (dimension: spatial): the same bodies as
# scenarios/paper/system.yaml, every axis along z. `ccsim inspect` must give the planar rows and columns of
# its spatial M_q equal to the planar M_q (tests/app/inspect_test.cpp). The planar keys come from the
# extended files and are not used by the spatial model.
extends: ../demo/approach_joint_pd.yaml

system:
  dimension: spatial
  spatial:
    base_inertia_kgm2: [0.616, 0.616, 0.616, 0, 0, 0]
    wheels:
      - {axis: [0, 0, 1], position_m: [0, 0, 0], mass_kg: 0, spin_inertia_kgm2: 0.01, transverse_inertia_kgm2: 0.005}
    links:   # link i's frame at joint i, +y along the link (Table I: r_i to the CoM, r_i + l_i to the next joint)
      - {joint_position_m: [0, 0.16, 0], axis: [0, 0, 1], com_m: [0, 0.185, 0], mass_kg: 0.23,
         inertia_kgm2: [0.028, 0.028, 0.028, 0, 0, 0]}
      - {joint_position_m: [0, 0.37, 0], axis: [0, 0, 1], com_m: [0, 0.143, 0], mass_kg: 0.38,
         inertia_kgm2: [0.018, 0.018, 0.018, 0, 0, 0]}
      - {joint_position_m: [0, 0.286, 0], axis: [0, 0, 1], com_m: [0, 0.129, 0], mass_kg: 1.15,
         inertia_kgm2: [0.007, 0.007, 0.007, 0, 0, 0]}
    ee_position_m: [0, 0.273, 0]
    ee_rpy_deg: [0, 0, 90]    # the EE's x axis along the last link

# One wheel, about z (the planar system's): it cannot hold a 3-D attitude, so no joint_pd; the actuators off.
controller:
  law: none
