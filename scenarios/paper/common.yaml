# What the paper's four cases share: the system (Table I), the task, the gains of Sec. IV, rates,
# rendering. Each figN_*.yaml extends this file and sets the law and the conditions.
extends: system.yaml

simulation:
  step_s: 1.0e-4
  duration_s: 14
  seed: 1

controller:
  manipulator_rate_hz: 1000
  spacecraft_rate_hz: 1000
  attitude: {natural_frequency_radps: 0.6, damping_ratio: 1.0}       # zeta_b, omega_n,b (eqs. 53-54)
  mbpd: {natural_frequency_radps: 0.6, damping_ratio: 1.0}           # eqs. 83-84
  impedance: {natural_frequency_radps: 7.5, damping_ratio: 1.0, desired_mass_factor: 2}  # eqs. 87-90
  ccc:
    free_space: {natural_frequency_radps: 0.6, damping_ratio: 1.0, desired_mass_kg: 1.0}
    contact: {natural_frequency_radps: 7.5, damping_ratio: 1.0, desired_mass_factor: 2}
    desired_force_N: 1.0
    a1: 1.0e12
    a2: 1.0e-12
    force_compensation: cancel      # docs/control.md, point 16
    exact_force: false              # the law as written: the wall force is f_d / 2 (point 6)

trajectory:
  # The paper gives no duration: 10 s matches the 10 s free-space settling time of omega_n = 0.6 rad/s.
  start_s: 0
  duration_s: 10
  # The path ends 1 um beyond the target's face (contact point (0, 0.9) m), so the EE arrives with a small
  # speed (~6e-5 m/s) instead of exactly zero (paper-notes point 15; docs/results.md shows the dependence).
  ee_goal_m: [0, 0.900001]
  ee_goal_angle_deg: 90
  # How long contact must hold for the task (grasp closure); summary.json says whether it did.
  capture_window_s: 1.0

render:
  width: 1280
  height: 720
  fps: 30
  look: plain                       # boxes and cylinders in one colour each, as the paper's Fig. 8
  camera: {preset: top_down}
  panels:
    - {plot: force, rect: [0.66, 0.03, 0.32, 0.30]}
    - {plot: attitude_error, rect: [0.66, 0.36, 0.32, 0.25]}

outputs:
  telemetry_every_ticks: 10
  snapshot_every_frames: 90
  video: true
