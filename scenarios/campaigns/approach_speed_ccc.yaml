# The approach speed against the contact, for the paper's CCC as written under fig5b's conditions: the path's end
# beyond the target's face (trajectory.ee_goal_m.1 - 0.9 m, fig5b: 1 um) drawn from 1 um to 2 mm, which sets the
# speed the EE arrives with; everything else as fig5b, a noise seed per run. docs/campaigns.md, "Approach speed".
base: ../paper/fig5b_ccc_nonideal.yaml
runs: 40
seed: 20260515
dispersions:
  trajectory.ee_goal_m.1: {uniform: {min: 0.900001, max: 0.902}}
  simulation.seed: per_run
criteria:
  - contact.held_capture_window == true
  - contact.losses == 0
