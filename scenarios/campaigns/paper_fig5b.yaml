# The paper's Fig. 5(b) case (the CCC as written under non-ideal conditions) as a Monte-Carlo campaign: the paper's
# ±10 % model errors drawn uniformly instead of fixed at one corner (fig5b sets base mass +10 %, inertia -10 %, CoM
# offset +10 % of |r0|, contact k_e +10 %, b_e -10 %), the true target mass ±10 % and a noise seed per run.
# docs/campaigns.md, "Measured campaigns".
base: ../paper/fig5b_ccc_nonideal.yaml
runs: 100
seed: 20260512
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
