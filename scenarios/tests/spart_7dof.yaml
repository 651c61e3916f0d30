# SPART's 7-DoF chaser (scenarios/spatial/spart_7dof.urdf: a 1579.2 kg base, seven joints, 4.3 m of arm) with
# ccsim's four pyramid wheels: the spatial plant's and the model's mass matrices are compared on it
# (tests/plant/spatial_dynamics_test.cpp), and scenarios/spatial/reach_7dof.yaml drives it.
extends: ../demo/approach_joint_pd.yaml

system:
  dimension: spatial
  spatial:
    urdf:
      file: ../spatial/spart_7dof.urdf
      wheels: [rw1, rw2, rw3, rw4]
      ee_link: Link_EE
    ee_position_m: [0, 0, 0]

# joint_pd (the extended file's law) on this arm: one goal angle a joint (docs/control.md, "Spatial joint PD").
trajectory:
  joint_goal_deg: [30, 40, -20, 60, 10, -30, 20]
