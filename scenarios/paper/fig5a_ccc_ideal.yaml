# Paper Fig. 5(a): the Coordinated Compliant Control law under ideal conditions (no panel, no slosh,
# exact sensors, one loop rate, exact model). docs/results.md discusses what ccsim measures against the paper.
extends: common.yaml

conditions:
  ideal: true

controller:
  law: ccc
  ccc:
    # As written: x_e,d^c = x_t with no target acceleration (eq. 76). Against the free-floating target the
    # first touch rebounds after ~13 ms (docs/results.md); scenarios/variants/ccc_ideal_target_accel.yaml
    # adds the target's acceleration F_ext / m_t, which holds contact until the arm runs out of reach.
    target_acceleration: none
