# The paper's CCC with the target-acceleration feed-forward (scenarios/variants/ccc_nonideal_target_accel.yaml) under
# fig5b's conditions, with the same dispersions as paper_fig5b.yaml: the ±10 % model errors drawn uniformly, the
# true target mass ±10 % and a noise seed per run. docs/campaigns.md, "Measured campaigns".
base: ../variants/ccc_nonideal_target_accel.yaml
runs: 100
seed: 20260514
dispersions:
  conditions.uncertainty.base_mass_factor: {uniform: {min: 0.9, max: 1.1}}
  conditions.uncertainty.base_inertia_factor: {uniform: {min: 0.9, max: 1.1}}
  conditions.uncertainty.base_com_offset_m.1: {uniform: {min: -0.016, max: 0.016}}
  conditions.uncertainty.contact_stiffness_factor: {uniform: {min: 0.9, max: 1.1}}
  conditions.uncertainty.contact_damping_factor: {uniform: {min: 0.9, max: 1.1}}
  system.target.mass_kg: {uniform: {min: 0.9, max: 1.1}, relative: true}
  simulation.seed: per_run
criteria:
  - contact.held_capture_window == true
  - contact.losses == 0
  - attitude.max_error_deg < 1
