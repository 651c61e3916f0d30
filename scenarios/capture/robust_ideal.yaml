# Capture under ideal conditions (fig5a's: exact sensors, one loop rate, exact model, no panel or slosh) with the
# same law, estimator and gripper as robust_nonideal.yaml.
extends: robust_nonideal.yaml

conditions:
  ideal: true
