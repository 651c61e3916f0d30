# Paper Fig. 4(a): the model-based PD law (eqs. 81–84), ideal conditions.
extends: common.yaml

conditions:
  ideal: true

controller:
  law: mbpd
