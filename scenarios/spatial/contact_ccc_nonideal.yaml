# The paper's CCC under non-ideal conditions in 3-D: the counterpart of scenarios/paper/fig5b_ccc_nonideal.yaml on the
# 7-joint spatial chaser of contact_ccc.yaml (the same approach to the same free target). Fig. 5(b)'s conditions, each
# in 3-D: the paper's flexible panel (Table II) as the spatial truss (docs/plant.md, "The panel in 3-D"), clamped on
# the base's −x face, bending flatwise in the base's x–y plane as fig5b's does, edgewise and twisting about its axis;
# the fuel slosh free along the base's three axes; Table III's sensors with noise (docs/sensors.md, "Spatial
# sensors"); the 10 Hz spacecraft loop against the 1 kHz manipulator loop; fig5b's ±10 % model errors (base mass and
# inertia, CoM, k_e, b_e).
extends: contact_ccc.yaml

conditions:
  ideal: false
  uncertainty:
    base_mass_factor: 1.1
    base_inertia_factor: 0.9
    base_com_offset_m: [0.0, 0.016]
    contact_stiffness_factor: 1.1
    contact_damping_factor: 0.9

system:
  panel:
    enabled: true
  slosh:
    enabled: true
  spatial:
    panel:
      mount_m: [-0.39, 0, 0]       # the middle of the base's −x face (the base box is 0.77 m along x)
      axis: [-1, 0, 0]
      normal: [0, -1, 0]           # the planar panel's: z × axis (its tip velocity and deflection's sign)

sensors:
  noise: true

controller:
  spacecraft_rate_hz: 10
  ccc:
    # 5 sigma of the F/T noise (0.0077 N): below it a reading is noise, not contact (paper-notes point 7).
    contact_threshold_N: 0.0385
