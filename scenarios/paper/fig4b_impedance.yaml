# Paper Fig. 4(b): the classical impedance law (eqs. 85–90), ideal conditions.
extends: common.yaml

conditions:
  ideal: true

controller:
  law: impedance
