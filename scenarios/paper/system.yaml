# The paper's planar space manipulator system (Nanos & Papadopoulos, Sec. IV, Table I) and its target.
# Shared by every scenario under scenarios/; a scenario extends this file and adds its own sections.
#
# Geometry decision (paper-notes point 1; docs/scenarios.md): with Table I the arm reaches at most
# 0.16 + 0.37 + 0.286 + 0.273 = 1.089 m from the base CoM, but the paper's EE start (0.55, 3.21) m is
# 3.26 m from the base at the origin, so the printed positions cannot hold together. We keep what the task
# means — the EE moves by (-0.55, +0.49) m and turns from 95 deg to 90 deg, base at the origin, attitude held —
# and place it in reach: EE from (0.55, 0.41) m to the contact point (0, 0.9) m, the target's face. At the
# contact the EE is 0.74 m from joint 1 (reach 0.929 m): margin for the base's recoil while pushing.
system:
  dimension: planar
  base:
    mass_kg: 19.7
    inertia_kgm2: 0.616
    # A uniform square of 19.7 kg with I = 0.616 kg m^2 has a side of sqrt(6 I / m) = 0.433 m.
    size_m: [0.433, 0.433]
    position_m: [0, 0]
    angle_deg: 0
  wheels:
    # Table I gives no wheel data; its mass is taken as part of the base's 19.7 kg.
    - inertia_kgm2: 0.01
      mass_kg: 0
  arm:
    mount_m: [0, 0.16]            # r0: joint 1 in the base frame
    links:                        # Table I: r = joint to CoM, l = CoM to the next joint (or the EE)
      - {mass_kg: 0.23, inertia_kgm2: 0.028, joint_to_com_m: 0.185, com_to_next_m: 0.185}
      - {mass_kg: 0.38, inertia_kgm2: 0.018, joint_to_com_m: 0.143, com_to_next_m: 0.143}
      - {mass_kg: 1.15, inertia_kgm2: 0.007, joint_to_com_m: 0.129, com_to_next_m: 0.144}
    # Inverse kinematics of the EE start (0.55, 0.41) m at 95 deg, elbow-right branch (q = 0: arm along base +y).
    initial_angles_deg: [-67.102, -58.359, 130.461]
  target:
    mass_kg: 16.7
    inertia_kgm2: 0.4
    # A uniform square of 16.7 kg with I = 0.4 kg m^2: side sqrt(6 I / m) = 0.379 m.
    size_m: [0.379, 0.379]
    # CoM half a side above the contact point (0, 0.9) m, so the face the EE meets is at y = 0.9 m.
    position_m: [0, 1.0895]
    angle_deg: 0
  panel:
    # Table II, disabled here; fig5b enables it. Its mass rho L W H = 1.215 kg is IN ADDITION to the base's
    # 19.7 kg (Table I describes the rigid bodies; the paper adds the panel in Simscape). The 2 mm thickness
    # bends in the plane of motion: first cantilever mode 0.0428 Hz (paper-notes point 12; docs/plant.md).
    enabled: false
    youngs_modulus_Pa: 15.0e6
    density_kgpm3: 2700
    length_m: 0.75
    thickness_m: 0.002
    height_m: 0.3
    bays: 10
    mount_m: [-0.2165, 0]         # the middle of the base's -x side
    direction_deg: 180            # pointing along the base's -x axis, away from the arm
  slosh:
    # Fuel slosh, disabled here; fig5b enables it. The 1 kg is INSIDE the base's 19.7 kg (paper-notes point 10):
    # the rigid base carries 18.7 kg, so the chaser's total is Table I's. k_s and b_s printed "Nm", "Nms": N/m, N s/m.
    enabled: false
    mass_kg: 1.0
    stiffness_Npm: 0.41
    damping_Nspm: 0.02
    included_in_base_mass: true
  contact:
    stiffness_Npm: 1.0e6          # k_e = 10^3 kN/m
    damping_Nspm: 100             # b_e, printed "Nms" in the paper: read as N s/m
