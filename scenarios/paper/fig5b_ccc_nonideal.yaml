# Paper Fig. 5(b): the CCC under non-ideal conditions: flexible solar panel, fuel slosh, sensor noise
# (Table III, eqs. 77–78), a 10 Hz spacecraft loop against the 1 kHz manipulator loop, and ±10 %
# model errors in the controller (base mass, inertia, CoM; contact k_e, b_e).
extends: common.yaml

conditions:
  ideal: false
  uncertainty:
    base_mass_factor: 1.1            # the controller believes the base 10 % heavier
    base_inertia_factor: 0.9         # ... and 10 % less inertia
    base_com_offset_m: [0.0, 0.016]  # CoM error of 10 % of |r0| = 0.16 m, along r0
    contact_stiffness_factor: 1.1
    contact_damping_factor: 0.9

system:
  panel:
    enabled: true
  slosh:
    enabled: true

sensors:
  noise: true

controller:
  law: ccc
  spacecraft_rate_hz: 10
  ccc:
    target_acceleration: none        # as written, like fig5a (see scenarios/variants/)
    # 5 sigma of the F/T noise (0.0077 N): below it a reading is noise, not contact (paper-notes point 7).
    contact_threshold_N: 0.0385
