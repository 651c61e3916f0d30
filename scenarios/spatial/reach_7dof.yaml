# SPART's 7-DoF chaser (scenarios/spatial/spart_7dof.urdf: 1579.2 kg base, 4.3 m arm, ccsim's four pyramid wheels)
# moving its end effector to a 6-D pose by the model-based PD (eqs. 81–84) while the wheels hold the base's
# attitude: the spatial plant, the spatial sensors (Table III, noisy) and the spatial law end to end
# (docs/control.md, "Spatial MBPD"). The EE starts at (3.624, −0.027, 3.006) m, roll −1.6°, pitch −30.3°,
# yaw −174.2°, and goes 0.4 m back, 0.5 m aside and 0.3 m down while turning by 10°, −10° and 15°.
extends: ../tests/spart_7dof.yaml

simulation:
  step_s: 1.0e-3
  duration_s: 20

controller:
  law: mbpd
  manipulator_rate_hz: 500
  spacecraft_rate_hz: 100
  mbpd: {natural_frequency_radps: 1.0, damping_ratio: 1.0}

# Table III's sensors in 3-D (docs/sensors.md, "Spatial sensors"), but for the encoders: Table III's 500-count
# encoders (0.003 rad) were sized for a 1 m emulator arm and are a 1.3 cm quantum at the end of SPART's 4.3 m arm
# (their first-difference rates, 0.024 rad/s of noise, put tens of N m of noise into the torques); a space arm of this
# size carries 17-bit absolute encoders, 2π / 2^17 = 4.7937e-5 rad.
sensors:
  noise: true
  encoder_resolution_rad: 4.7937e-5

trajectory:
  start_s: 1
  duration_s: 10
  ee_goal_xyz_m: [3.224, 0.473, 2.706]
  ee_goal_rpy_deg: [8.4, -40.25, -159.18]

system:
  spatial:
    initial:
      joint_angles_deg: [10, 30, -10, -60, 10, 30, 0]

render:
  enabled: true
  camera: {preset: oblique}    # follows the stack (docs/render.md, "Spatial films")

outputs:
  plots: false                 # plots/ reads the planar telemetry's columns (docs/render.md, "Spatial films")
  telemetry_every_ticks: 5
