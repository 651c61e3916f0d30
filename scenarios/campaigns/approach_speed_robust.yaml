# The approach speed against the contact and the grasp, for the robust capture law (scenarios/capture/
# robust_nonideal.yaml, fig5b's conditions): controller.ccc_robust.approach_speed_mps, the EE's speed at the touch,
# drawn from 0.1 to 5 mm/s (the shipped scenario: 0.5 mm/s); a noise seed per run. docs/campaigns.md, "Approach speed".
base: ../capture/robust_nonideal.yaml
runs: 40
seed: 20260516
dispersions:
  controller.ccc_robust.approach_speed_mps: {uniform: {min: 1.0e-4, max: 5.0e-3}}
  simulation.seed: per_run
criteria:
  - capture.grasped == true
  - contact.losses == 0
  - attitude.max_error_deg < 1
