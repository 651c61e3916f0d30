// The scenario schema's system section: the chaser, its arm and target, the contact, the spatial description (or
// its URDF), the panel, the slosh, the drives and the gripper. Part of the table in schema_table.cpp.
#include "schema_fields.hpp"

namespace ccsim::scenario::schema_fields {

Field systemSchema() {
  const Range angle_deg = angleDeg();
  return section("system", "the space manipulator system and its target (paper Sec. IV, Table I)", {
    choice("dimension", "motion model: planar (the x–y emulator plane), or spatial (system.spatial: `ccsim inspect`, "
           "and `ccsim run` with controller.law none, joint_pd, mbpd, impedance or ccc; filmed and logged)", "planar",
           {"planar", "spatial"}),
    section("base", "the chaser spacecraft (body 0)", {
      num("mass_kg", "mass (kg)", "", massRange()),
      num("inertia_kgm2", "moment of inertia about the CoM, z axis (kg m^2)", "", inertiaRange()),
      vec("size_m", "box extents for collision and drawing (m)", 2, "[0.5, 0.5]", positive()),
      vec("position_m", "initial CoM position, world (m)", 2, "[0, 0]"),
      num("angle_deg", "initial attitude (deg)", "0", angle_deg),
      vec("velocity_mps", "initial CoM velocity, world (m/s)", 2, "[0, 0]"),
      num("angular_velocity_dps", "initial angular rate (deg/s)", "0"),
    }, true),
    list("wheels", "reaction wheels, spinning about z at the base CoM", 0, 4, {
      num("inertia_kgm2", "spin-axis inertia (kg m^2)", "", positive()),
      num("mass_kg", "mass, placed at the base CoM (kg)", "0", nonNegative()),
      num("initial_rate_dps", "initial spin rate relative to the base (deg/s)", "0"),
      num("max_torque_Nm", "the drive's torque limit, applied with system.actuators.limits (N m); default: a 1 N m s "
          "small-satellite wheel (docs/plant.md)", "0.1", Range{0.0, 1e6, true, false}),
      num("max_momentum_Nms", "momentum capacity, applied with system.actuators.limits: no torque drives the wheel "
          "beyond max_momentum_Nms / inertia_kgm2 relative to the base (N m s)", "1.0", Range{0.0, 1e6, true, false}),
    }, false),
    section("arm", "the serial manipulator; q = 0 points the arm along the base's +y axis", {
      vec("mount_m", "joint 1 in the base frame, from the base CoM (m) (r0)", 2, ""),
      list("links", "links from the base outwards (Table I)", 1, 7, {
        num("mass_kg", "mass (kg)", "", massRange()),
        num("inertia_kgm2", "inertia about the link CoM, z axis (kg m^2)", "", inertiaRange()),
        num("joint_to_com_m", "joint to CoM distance r_i (m)", "", nonNegative()),
        num("com_to_next_m", "CoM to next joint (or EE) distance l_i (m)", "", nonNegative()),
        num("width_m", "thickness for collision and drawing (m)", "0.04", positive()),
        num("max_torque_Nm", "the joint drive's torque limit, applied with system.actuators.limits (N m); default: "
            "a 26 mm planetary gearhead's continuous rating (docs/plant.md)", "3.0", Range{0.0, 1e6, true, false}),
      }, true),
      numbers("initial_angles_deg", "initial relative joint angles (deg), one per link", "", 1, 7, angle_deg),
      section("brakes", "joint brakes (docs/plant.md): engaged engage_time_s after the controller's command "
              "(ActuatorCommand::brake_joints), then every joint is held by friction up to holding_torque_Nm and "
              "slips above it; latched (never released)", {
        boolean("enabled", "fit joint brakes (the brakes_engaged telemetry column appears)", "false"),
        num("holding_torque_Nm", "each joint's holding torque (N m); default: the joint drive's 3 N m", "3.0",
            Range{0.0, 1e6, true, false}),
        num("engage_time_s", "from the command to engaged (s); default: a spring-applied power-off brake's tens of "
            "ms", "0.03", Range{0.0, 10.0, false, false}),
      }),
    }, true),
    section("target", "the free-floating target", {
      num("mass_kg", "mass (kg)", "", massRange()),
      num("inertia_kgm2", "inertia about the CoM, z axis (kg m^2)", "", inertiaRange()),
      vec("size_m", "box extents (m)", 2, "[0.3, 0.3]", positive()),
      vec("position_m", "initial CoM position, world (m)", 2, ""),
      num("angle_deg", "initial attitude (deg)", "0", angle_deg),
      vec("velocity_mps", "initial velocity, world (m/s)", 2, "[0, 0]"),
      num("angular_velocity_dps", "initial angular rate (deg/s)", "0"),
      optional(vec("contact_point_m", "where the EE meets the target, target frame (m); default: the middle "
                   "of its -y face, [0, -size_m[1]/2]", 2, "")),
      vec("contact_normal", "unit contact normal into the target, target frame", 2, "[0, 1]"),
    }, true),
    section("contact", "compliant EE–target contact (linear spring-damper normal force)", {
      num("stiffness_Npm", "normal stiffness k_e (N/m)", "1.0e6", positive()),
      num("damping_Nspm", "normal damping b_e (N s/m)", "100", nonNegative()),
      num("friction", "Coulomb friction coefficient of the spatial contact (0: frictionless, the paper's point "
          "contact; the planar plant is frictionless; docs/plant.md)", "0", Range{0.0, 10.0, false, false}),
    }),
    section("spatial", "dimension: spatial — the 3D description of base inertia, wheels, arm and EE (the planar "
            "keys of base, wheels and arm other than base.mass_kg are then not used; docs/model.md)", {
      vec("base_inertia_kgm2", "base inertia about its CoM, base axes: [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)", 6,
          "[1, 1, 1, 0, 0, 0]"),
      list("wheels", "reaction wheels", 0, 8, {
        vec("axis", "spin axis, base frame (normalised)", 3, ""),
        vec("position_m", "wheel CoM, base frame (m)", 3, "[0, 0, 0]"),
        num("mass_kg", "mass (kg)", "0", nonNegative()),
        num("spin_inertia_kgm2", "inertia about the spin axis (kg m^2)", "", positive()),
        num("transverse_inertia_kgm2", "inertia about an axis across the spin axis (kg m^2)", "0", nonNegative()),
        num("max_torque_Nm", "the drive's torque limit with system.actuators.limits (N m; 0: not limited)", "0",
            nonNegative()),
        num("max_momentum_Nms", "momentum capacity with system.actuators.limits: no torque drives the wheel beyond "
            "max_momentum_Nms / spin_inertia_kgm2 relative to the base (N m s; 0: not limited)", "0", nonNegative()),
      }, false),
      list("links", "the serial arm, from the base outwards; link i's frame is at joint i", 0, 7, {
        vec("joint_position_m", "joint i in the parent frame (base frame for joint 1) at q = 0 (m)", 3, ""),
        vec("joint_rpy_deg", "rotation parent -> joint frame at q = 0: roll, pitch, yaw about x, y, z (deg)", 3,
            "[0, 0, 0]"),
        vec("axis", "revolute axis in the link frame (normalised)", 3, "[0, 0, 1]"),
        vec("com_m", "link CoM in the link frame (m)", 3, ""),
        num("mass_kg", "mass (kg)", "", positive()),
        vec("inertia_kgm2", "inertia about the CoM, link axes: [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)", 6, ""),
        num("max_torque_Nm", "the joint drive's torque limit with system.actuators.limits (N m; 0: not limited)", "0",
            nonNegative()),
      }, false),
      vec("ee_position_m", "EE point in the last link frame, or in urdf.ee_link's (m)", 3, "[0, 0, 0]"),
      vec("ee_rpy_deg", "EE frame in the last link frame, or in urdf.ee_link's: roll, pitch, yaw (deg)", 3,
          "[0, 0, 0]"),
      section("urdf", "the chaser from a URDF file, in place of base_inertia_kgm2, wheels, links and "
              "system.base.mass_kg (docs/plant.md, \"The chaser from a URDF\")", {
        optional(path("file", "the URDF, read with liburdfdom: its root link (and what is fixed to it) is the base",
                      "")),
        strings("wheels", "the continuous joints on the base that are reaction wheels", "[]", 0, 8),
        optional(text("ee_link", "the link that carries the EE: the arm's last link or one fixed to it", "")),
      }),
      section("initial", "the spatial plant's state at t = 0 (docs/plant.md); each list one entry per wheel or "
              "joint, or empty (all 0)", {
        vec("base_position_m", "base CoM, world (m)", 3, "[0, 0, 0]"),
        vec("base_rpy_deg", "base attitude: roll, pitch, yaw (deg), R = Rz Ry Rx", 3, "[0, 0, 0]"),
        vec("base_velocity_mps", "base CoM velocity, world (m/s)", 3, "[0, 0, 0]"),
        vec("base_angular_velocity_dps", "base angular velocity, world axes (deg/s)", 3, "[0, 0, 0]"),
        numbers("wheel_rates_dps", "wheel spin rates relative to the base (deg/s)", "[]", 0, 8),
        numbers("joint_angles_deg", "relative joint angles (deg)", "[]", 0, 7),
        numbers("joint_rates_dps", "joint rates (deg/s)", "[]", 0, 7),
      }),
      section("target", "the free target in 3-D, a rigid body with a full inertia tensor (the spatial plant builds "
              "it on its principal axes; docs/plant.md)", {
        boolean("enabled", "the spatial plant has a target", "false"),
        num("mass_kg", "mass (kg)", "16.7", massRange()),
        vec("inertia_kgm2", "inertia about its CoM, target axes: [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)", 6,
            "[0.3, 0.3, 0.3, 0, 0, 0]"),
        vec("size_m", "box extents, target axes (m)", 3, "[0.3, 0.3, 0.3]", positive()),
        vec("position_m", "CoM, world (m)", 3, "[0, 1.5, 0]"),
        vec("rpy_deg", "attitude: roll, pitch, yaw (deg), R = Rz Ry Rx", 3, "[0, 0, 0]"),
        vec("velocity_mps", "CoM velocity, world (m/s)", 3, "[0, 0, 0]"),
        vec("angular_velocity_dps", "angular velocity, world axes (deg/s)", 3, "[0, 0, 0]"),
        vec("fixture_point_m", "the grapple fixture, target frame (m)", 3, "[0, -0.15, 0]"),
        vec("fixture_normal", "the fixture's normal, target frame, into the target (normalised)", 3, "[0, 1, 0]"),
      }),
      section("panel", "the panel of a spatial system (system.panel's plate, enabled there), a spatial truss that bends "
              "flatwise and edgewise and twists as the plate does (docs/plant.md, \"The panel in 3-D\")", {
        vec("mount_m", "root midpoint, base frame (m)", 3, "[-0.2165, 0, 0]"),
        vec("axis", "panel axis, root to tip, base frame (normalised)", 3, "[-1, 0, 0]"),
        vec("normal", "across the thickness W (the flatwise bending direction, the sign of "
            "system.panel.initial_tip_velocity_mps and of panel_tip_deflection_m), base frame, normal to axis "
            "(normalised); default: the planar panel's, base z x axis", 3, "[0, -1, 0]"),
        num("poisson_ratio", "Poisson's ratio nu of the plate: its shear modulus E / (2 (1 + nu)) sets the twist and "
            "the shear (the edgewise frequency)", "0.3", Range{0.0, 0.5, false, true}),
        num("initial_edgewise_tip_velocity_mps", "initial tip velocity across the width, relative to the base, along "
            "the static deflection shape (m/s); system.panel.initial_tip_velocity_mps is the flatwise one", "0"),
        num("initial_tip_twist_rate_dps", "initial twist rate of the tip about the axis, relative to the base, growing "
            "linearly from the root (deg/s)", "0"),
      }),
    }),
    section("panel", "flexible solar panel (Table II), cantilevered on the base, bending in the x–y plane; "
            "a two-chord mass-spring truss (docs/plant.md); its mass rho L W H is in addition to base.mass_kg", {
      boolean("enabled", "simulate the panel", "false"),
      num("youngs_modulus_Pa", "Young's modulus E (N/m^2)", "15.0e6", positive()),
      num("density_kgpm3", "density rho (kg/m^3)", "2700", positive()),
      num("length_m", "length L, root to tip (m)", "0.75", positive()),
      num("thickness_m", "thickness W, the bending direction, in the plane (m)", "0.002", positive()),
      num("height_m", "height H, out of the plane (m)", "0.3", positive()),
      integer("bays", "truss bays along the length", "10", between(1, 200)),
      num("chord_spacing_m", "distance d of the truss's two chords (m)", "0.02", positive()),
      vec("mount_m", "root midpoint, base frame (m); default: the middle of the base's -x side", 2,
          "[-0.2165, 0]"),
      num("direction_deg", "panel axis in the base frame, from base +x (deg); 180: along -x", "180", angle_deg),
      num("initial_tip_velocity_mps", "initial transverse tip velocity relative to the base, along the static "
          "deflection shape (m/s)", "0"),
    }),
    section("slosh", "fuel slosh: a point mass on a spring-damper at the base CoM, in the base frame", {
      boolean("enabled", "simulate the slosh mass", "false"),
      num("mass_kg", "slosh mass m_s (kg)", "1", positive()),
      num("stiffness_Npm", "spring k_s (N/m)", "0.41", nonNegative()),
      num("damping_Nspm", "damper b_s (N s/m)", "0.02", nonNegative()),
      boolean("included_in_base_mass", "true: m_s is part of base.mass_kg (the rigid base carries "
              "base.mass_kg - m_s, chaser totals as Table I); false: in addition", "true"),
      vec("initial_displacement_m", "initial slosh displacement from the base CoM, base frame (m)", 2, "[0, 0]"),
    }),
    section("actuators", "the drives' limits (docs/plant.md \"Actuator limits\")", {
      boolean("limits", "saturate every joint and wheel torque at its max_torque_Nm and drive no wheel beyond its "
              "max_momentum_Nms (the sat_* telemetry columns and actuators.saturated_ticks.* summary keys appear); "
              "false: ideal drives, as the paper's Simscape model", "false"),
    }),
    section("gripper", "the gripper at the EE (docs/plant.md): closed on the controller's command over closing_time_s; "
            "if the EE tip is then within the capture envelope of the target's contact point it holds the target "
            "rigidly (a Bullet multibody fixed constraint), otherwise it has closed on nothing", {
      boolean("enabled", "fit a gripper (its telemetry columns and summary keys appear)", "false"),
      num("closing_time_s", "time from the close command to closed (s)", "0.2", positive()),
      num("capture_radius_m", "largest distance of the EE tip from the target's contact point at closure (m)",
          "0.01", positive()),
      num("capture_angle_deg", "largest angle of the EE axis from the contact normal at closure (deg)", "10",
          between(0, 180)),
    }),
  }, true);
}

}  // namespace ccsim::scenario::schema_fields
