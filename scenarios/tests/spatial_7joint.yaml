# A spatial system for `ccsim inspect`: a 100 kg base with four reaction wheels in a pyramid (spin axes
# 54.74 deg from +z, 90 deg apart in azimuth) and a 7-joint redundant arm with alternating z / y joint axes.
# The planar keys come from the extended files and are not used by the spatial model.
extends: ../demo/approach_joint_pd.yaml

system:
  dimension: spatial
  base:
    mass_kg: 100
  spatial:
    base_inertia_kgm2: [10, 12, 8, 0.1, 0, 0]
    wheels:
      - {axis: [0.57735027, 0.57735027, 0.57735027], position_m: [0.212132, 0.212132, -0.2], mass_kg: 1,
         spin_inertia_kgm2: 0.02, transverse_inertia_kgm2: 0.011}
      - {axis: [-0.57735027, 0.57735027, 0.57735027], position_m: [-0.212132, 0.212132, -0.2], mass_kg: 1,
         spin_inertia_kgm2: 0.02, transverse_inertia_kgm2: 0.011}
      - {axis: [-0.57735027, -0.57735027, 0.57735027], position_m: [-0.212132, -0.212132, -0.2], mass_kg: 1,
         spin_inertia_kgm2: 0.02, transverse_inertia_kgm2: 0.011}
      - {axis: [0.57735027, -0.57735027, 0.57735027], position_m: [0.212132, -0.212132, -0.2], mass_kg: 1,
         spin_inertia_kgm2: 0.02, transverse_inertia_kgm2: 0.011}
    links:
      - {joint_position_m: [0.1, 0.05, 0.6], axis: [0, 0, 1], com_m: [0, 0, 0.15], mass_kg: 2.0, inertia_kgm2: [0.05, 0.05, 0.02, 0, 0, 0]}
      - {joint_position_m: [0, 0, 0.3], joint_rpy_deg: [10, 0, 0], axis: [0, 1, 0], com_m: [0, 0, 0.15], mass_kg: 2.0, inertia_kgm2: [0.05, 0.05, 0.02, 0, 0, 0]}
      - {joint_position_m: [0, 0, 0.3], axis: [0, 0, 1], com_m: [0, 0, 0.15], mass_kg: 1.8, inertia_kgm2: [0.04, 0.04, 0.02, 0, 0, 0]}
      - {joint_position_m: [0, 0, 0.3], joint_rpy_deg: [0, -15, 0], axis: [0, 1, 0], com_m: [0, 0, 0.15], mass_kg: 1.6, inertia_kgm2: [0.04, 0.04, 0.02, 0, 0, 0]}
      - {joint_position_m: [0, 0, 0.3], axis: [0, 0, 1], com_m: [0, 0, 0.15], mass_kg: 1.4, inertia_kgm2: [0.03, 0.03, 0.01, 0, 0, 0]}
      - {joint_position_m: [0, 0, 0.3], joint_rpy_deg: [0, 0, 20], axis: [0, 1, 0], com_m: [0, 0, 0.15], mass_kg: 1.2, inertia_kgm2: [0.02, 0.02, 0.01, 0, 0, 0]}
      - {joint_position_m: [0, 0, 0.3], axis: [1, 0, 0], com_m: [0, 0, 0.1], mass_kg: 1.0, inertia_kgm2: [0.01, 0.01, 0.01, 0, 0, 0]}
    ee_position_m: [0, 0, 0.25]

# joint_pd (the extended file's law) on this arm: one goal angle a joint (docs/control.md, "Spatial joint PD").
trajectory:
  joint_goal_deg: [30, 40, -20, 60, 10, -30, 20]
