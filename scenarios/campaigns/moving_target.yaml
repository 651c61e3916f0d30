# The capture of a moving target (scenarios/capture/moving_nonideal.yaml: fig5b's conditions, the rendezvous and the
# supervisor, actuator limits and brakes) as a Monte-Carlo campaign (issue 18 §6): the target's drift 0-3 mm/s in any
# direction (uniform over the disc), its rotation -3...+3 deg/s, its true mass ±10 %, the paper's ±10 % model errors
# drawn uniformly, a noise seed per run. 150 s a run: a target the arm cannot meet on the fixture's first pass (turning
# above ~2.4 deg/s, the approach as short as the 0.1 N m wheel allows: docs/control.md) is met on the next, ~120 s
# later, unless its drift has carried it out of reach. docs/results.md, "A moving target".
base: ../capture/moving_nonideal.yaml
runs: 100
seed: 20261223
dispersions:
  system.target.velocity_mps: {polar: {radius: {min: 0, max: 0.003}, angle_deg: {min: 0, max: 360}}}
  system.target.angular_velocity_dps: {uniform: {min: -3, max: 3}}
  system.target.mass_kg: {uniform: {min: 0.9, max: 1.1}, relative: true}
  conditions.uncertainty.base_mass_factor: {uniform: {min: 0.9, max: 1.1}}
  conditions.uncertainty.base_inertia_factor: {uniform: {min: 0.9, max: 1.1}}
  conditions.uncertainty.base_com_offset_m.1: {uniform: {min: -0.016, max: 0.016}}
  conditions.uncertainty.contact_stiffness_factor: {uniform: {min: 0.9, max: 1.1}}
  conditions.uncertainty.contact_damping_factor: {uniform: {min: 0.9, max: 1.1}}
  simulation.seed: per_run
  simulation.duration_s: {choice: [150]}   # every run: long enough for a second pass
criteria:
  - capture.grasped == true
  - contact.losses == 0
  - contact.peak_force_N <= 3
  - attitude.max_error_deg <= 0.82
