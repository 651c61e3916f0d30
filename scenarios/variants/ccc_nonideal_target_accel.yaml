# fig5b with the target-acceleration addition of ccc_ideal_target_accel.yaml. Measured: without sensor
# noise (panel, slosh, 10 Hz loop and model errors kept) contact holds 1.7 s; with the noise of Table III the
# run diverges ~0.5 s after the touch (docs/results.md). Kept as the open problem it is.
extends: ../paper/fig5b_ccc_nonideal.yaml

simulation:
  duration_s: 11.5

controller:
  ccc:
    target_acceleration: from_force
