# The CCC of fig5a with the one addition it needs against a free-floating target (docs/control.md,
# point 17): in contact, x_e,d's second derivative is the acceleration the push gives the target,
# F_ext / m_t (m_t as the controller believes it). Contact then holds until the base's recoil and the
# target's drift take the arm out of reach (about 1.7 s after the touch); the run ends before that.
extends: ../paper/fig5a_ccc_ideal.yaml

simulation:
  duration_s: 11.5

controller:
  ccc:
    target_acceleration: from_force
