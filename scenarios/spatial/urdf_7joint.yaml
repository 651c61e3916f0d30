# scenarios/tests/spatial_7joint.yaml's chaser read from a URDF (chaser_7joint.urdf, liburdfdom): the base is the
# URDF's root, the four continuous joints named below are the reaction wheels, the EE is on link7. `ccsim inspect`
# evaluates it; tests/scenario/urdf_test.cpp checks that it is the YAML description, number for number.
extends: ../demo/approach_joint_pd.yaml

system:
  dimension: spatial
  spatial:
    urdf:
      file: chaser_7joint.urdf
      wheels: [rw1, rw2, rw3, rw4]
      ee_link: link7
    ee_position_m: [0, 0, 0.25]

# joint_pd (the extended file's law) on this arm: one goal angle a joint (docs/control.md, "Spatial joint PD").
trajectory:
  joint_goal_deg: [30, 40, -20, 60, 10, -30, 20]
