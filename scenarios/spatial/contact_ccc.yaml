# The paper's CCC as written touching a free target in 3-D: the counterpart of scenarios/paper/fig5a_ccc_ideal.yaml
# on the 7-joint spatial chaser (scenarios/tests/spatial_7joint.yaml: 100 kg base, four pyramid wheels). Ideal
# conditions, the paper's gains (common.yaml: ω_n = 0.6 rad/s in free space, 7.5 rad/s in contact, f_d = 1 N,
# k_e = 1e6 N/m, b_e = 100 N s/m). The EE starts bent out of every plane (joints 20, 60, −10, 100, 15, 40, 10°, its
# approach axis +z along (−0.142, 0.214, −0.967)) and follows a 10 s quintic 0.137 m along that axis and 3.4 cm across
# it to the centre of the target's −z face, 1 µm beyond it (fig5a's arrival): the target (fig5a's 16.7 kg, 0.379 m
# cube, I = 0.4 kg m²) is turned with the EE's orientation, so the face meets the approach axis square. As in fig5a
# the touch of a free target without its acceleration rebounds (docs/control.md, "Spatial task-space laws"). The
# first configuration tried, bent less (q4 = 50°), stretched the arm through a wrist singularity on the way.
extends: ../tests/spatial_7joint.yaml

simulation:
  step_s: 1.0e-4
  duration_s: 14

conditions:
  ideal: true

controller:
  law: ccc
  manipulator_rate_hz: 1000
  spacecraft_rate_hz: 1000
  attitude: {natural_frequency_radps: 0.6, damping_ratio: 1.0}
  ccc:
    free_space: {natural_frequency_radps: 0.6, damping_ratio: 1.0, desired_mass_kg: 1.0}
    contact: {natural_frequency_radps: 7.5, damping_ratio: 1.0, desired_mass_factor: 2}
    desired_force_N: 1.0
    a1: 1.0e12
    a2: 1.0e-12
    force_compensation: cancel
    exact_force: false
    target_acceleration: none

trajectory:
  start_s: 0
  duration_s: 10
  ee_goal_xyz_m: [0.844298, 0.506161, 0.058264]

system:
  contact:
    stiffness_Npm: 1.0e6
    damping_Nspm: 100
  spatial:
    initial:
      joint_angles_deg: [20, 60, -10, 100, 15, 40, 10]
    target:
      enabled: true
      mass_kg: 16.7
      inertia_kgm2: [0.4, 0.4, 0.4, 0, 0, 0]
      size_m: [0.379, 0.379, 0.379]
      position_m: [0.817354, 0.546619, -0.124894]
      rpy_deg: [169.537, -10.616, 168.731]
      fixture_point_m: [0, 0, -0.1895]
      fixture_normal: [0, 0, 1]

render:
  enabled: true
  camera: {preset: oblique}    # follows the stack (docs/render.md, "Spatial films")

outputs:
  plots: false                 # plots/ reads the planar telemetry's columns (docs/render.md, "Spatial films")
  telemetry_every_ticks: 1
