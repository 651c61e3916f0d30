# The spatial system of scenarios/tests/spatial_7joint.yaml (a 100 kg base with a product of inertia, four pyramid
# wheels, a 7-joint arm) floating free with no control: the base drifting and tumbling, every wheel and joint moving.
# Nothing acts from outside, so the total momentum is constant: the spatial plant's conservation test
# (tests/plant/spatial_plant_test.cpp). `ccsim run scenarios/spatial/torque_free.yaml` runs it with the actuators off
# (controller.law: none) and writes its state to telemetry.csv and the drift of its momentum and energy to
# summary.json (docs/outputs.md, "Spatial runs"); it is not filmed (render.enabled: false) and not logged
# (outputs.log: false).
extends: ../tests/spatial_7joint.yaml

controller:
  law: none

render:
  enabled: false

outputs:
  log: false

simulation:
  step_s: 0.001
  duration_s: 10

system:
  spatial:
    initial:
      base_position_m: [0.2, -0.1, 0.3]
      base_rpy_deg: [10, -20, 35]
      base_velocity_mps: [0.01, -0.02, 0.005]
      base_angular_velocity_dps: [1.2, 0.6, -1.7]
      wheel_rates_dps: [1146, -859, 573, 286]          # 20, -15, 10, 5 rad/s
      joint_angles_deg: [17, -34, 23, 52, -11, 29, 6]
      joint_rates_dps: [5.7, -2.9, 4.6, 1.1, -5.7, 3.4, 11.5]
    target:                                             # a free, tumbling target beside it
      enabled: true
      mass_kg: 16.7
      inertia_kgm2: [0.35, 0.42, 0.28, 0.02, -0.01, 0.03]
      size_m: [0.3, 0.3, 0.3]
      position_m: [0.4, 1.6, 0.1]
      rpy_deg: [5, 10, -30]
      velocity_mps: [0.001, -0.002, 0.0005]
      angular_velocity_dps: [1.5, -2.0, 2.5]
