# A target the arm meets only on the fixture's first pass: run 61 of scenarios/campaigns/moving_target.yaml (its dispersed
# values, its seed). The target drifts away from the chaser at 1.6 mm/s while turning at 2.9 deg/s, so the fixture
# leaves the arm's reach ~11 s in and the 10 s approach would arrive too late: the law shortens the approach as far
# as the wheel allows (holding the attitude within wheel_authority of its 0.1 N m; docs/control.md, "The approach's
# duration"). By the next pass, ~125 s later, the target has drifted 20 cm further away.
extends: ../capture/moving_nonideal.yaml

simulation:
  duration_s: 20
  seed: 245960051330680

system:
  target:
    mass_kg: 15.368772572836262
    velocity_mps: [-0.0006883896125628125, 0.0014519010195782603]
    angular_velocity_dps: 2.8868467899486525

conditions:
  uncertainty:
    base_mass_factor: 1.0331503225222638
    base_inertia_factor: 1.0255693399480674
    base_com_offset_m: [0, -0.015720211486728905]
    contact_stiffness_factor: 1.022689540809057
    contact_damping_factor: 0.9853849854694291

outputs:
  snapshot_times_s: [7.5, 10.2, 11]
