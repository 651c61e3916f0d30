#include "ccsim/plant/from_scenario.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace ccsim::plant {
namespace {

BodyDescription body(double mass_kg, double inertia_kgm2, const Vec2& size_m, const Vec2& position_m,
                     double angle_rad, const Vec2& velocity_mps, double rate_radps) {
  return {mass_kg, inertia_kgm2, size_m, position_m, angle_rad, velocity_mps, rate_radps};
}

}  // namespace

Description describe(const scenario::Scenario& scenario) {
  const auto& sys = scenario.system;
  Description d;
  d.step_s = scenario.simulation.step_s;
  const auto& b = sys.base;
  d.base = body(b.mass_kg, b.inertia_kgm2, b.size_m, b.position_m, b.angle_rad, b.velocity_mps,
                b.angular_velocity_radps);
  for (const auto& w : sys.wheels)
    d.wheels.push_back({w.inertia_kgm2, w.mass_kg, w.initial_rate_radps, w.max_torque_Nm, w.max_momentum_Nms});
  d.arm.mount_m = sys.arm.mount_m;
  for (const auto& l : sys.arm.links)
    d.arm.links.push_back({l.mass_kg, l.inertia_kgm2, l.joint_to_com_m, l.com_to_next_m, l.max_torque_Nm});
  d.arm.initial_angles_rad = sys.arm.initial_angles_rad;
  const auto& t = sys.target;
  d.target.body = body(t.mass_kg, t.inertia_kgm2, t.size_m, t.position_m, t.angle_rad, t.velocity_mps,
                       t.angular_velocity_radps);
  d.target.fixture_point_m = t.contact_point_m;
  d.target.fixture_normal = t.contact_normal;
  d.contact = {sys.contact.stiffness_Npm, sys.contact.damping_Nspm};
  if (const auto& p = sys.panel; p.enabled)
    d.panel = PanelDescription{p.youngs_modulus_Pa, p.density_kgpm3, p.length_m, p.thickness_m, p.height_m, p.bays,
                               p.chord_spacing_m, p.mount_m, p.direction_rad, p.initial_tip_velocity_mps};
  if (const auto& s = sys.slosh; s.enabled)
    d.slosh = SloshDescription{s.mass_kg, s.stiffness_Npm, s.damping_Nspm, s.included_in_base_mass,
                               s.initial_displacement_m};
  if (const auto& g = sys.gripper; g.enabled)
    d.gripper = GripperDescription{g.closing_time_s, g.capture_radius_m, g.capture_angle_rad};
  if (const auto& br = sys.arm.brakes; br.enabled) d.brakes = BrakesDescription{br.holding_torque_Nm, br.engage_time_s};
  d.drive_limits = sys.actuators.limits;
  return d;
}

namespace {

Mat3 tensor(const scenario::Vec6& I) { return {I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2]}; }

// R = Rz(yaw) Ry(pitch) Rx(roll), the model's convention (engine/model's from_scenario.cpp), with Eigen's rotations.
Eigen::Matrix3d rpyMatrix(const scenario::Vec3& a) {
  return (Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}
Mat3 rpy(const scenario::Vec3& a) {
  const Eigen::Matrix3d R = rpyMatrix(a);
  return {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)};
}
Quat quaternion(const scenario::Vec3& a) {
  const Eigen::Quaterniond q(rpyMatrix(a));
  return {q.w(), q.x(), q.y(), q.z()};
}

}  // namespace

SpatialDescription describeSpatial(const scenario::Scenario& scenario) {
  const auto& sys = scenario.system;
  const auto& sp = sys.spatial;
  SpatialDescription d;
  d.step_s = scenario.simulation.step_s;
  d.base_mass_kg = sys.base.mass_kg;
  d.base_inertia_kgm2 = tensor(sp.base_inertia_kgm2);
  for (const auto& w : sp.wheels)
    d.wheels.push_back({w.axis, w.position_m, w.mass_kg, w.spin_inertia_kgm2, w.transverse_inertia_kgm2,
                        w.max_torque_Nm, w.max_momentum_Nms});
  for (const auto& l : sp.links)
    d.links.push_back({l.joint_position_m, rpy(l.joint_rpy_rad), l.axis, {l.mass_kg, l.com_m, tensor(l.inertia_kgm2)},
                       l.max_torque_Nm});
  d.ee_position_last_m = sp.ee_position_m;
  d.ee_rotation_last = rpy(sp.ee_rpy_rad);
  const auto& in = sp.initial;
  auto& s = d.initial;
  s.base_position_m = in.base_position_m;
  s.base_orientation = quaternion(in.base_rpy_rad);
  s.base_velocity_mps = in.base_velocity_mps;
  s.base_angular_velocity_W_radps = in.base_angular_velocity_radps;
  s.wheel_rate_radps = in.wheel_rates_radps;
  s.joint_angle_rad = in.joint_angles_rad;
  s.joint_rate_radps = in.joint_rates_radps;
  d.contact = {sys.contact.stiffness_Npm, sys.contact.damping_Nspm};
  d.friction = sys.contact.friction;
  if (const auto& g = sys.gripper; g.enabled && sp.target.enabled)
    d.gripper = GripperDescription{g.closing_time_s, g.capture_radius_m, g.capture_angle_rad};
  d.drive_limits = sys.actuators.limits;
  if (const auto& sl = sys.slosh; sl.enabled)  // in 3-D: the displacement's x, y in the base frame, z = 0 at t = 0
    d.slosh = SloshDescription{sl.mass_kg, sl.stiffness_Npm, sl.damping_Nspm, sl.included_in_base_mass,
                               sl.initial_displacement_m};
  if (const auto& br = sys.arm.brakes; br.enabled) d.brakes = BrakesDescription{br.holding_torque_Nm, br.engage_time_s};
  if (const auto& pn = sys.panel; pn.enabled) {  // the plate of system.panel, placed and turned by system.spatial.panel
    const auto& p3 = sp.panel;
    d.panel = SpatialPanelDescription{pn.youngs_modulus_Pa, p3.poisson_ratio, pn.density_kgpm3, pn.length_m,
                                      pn.thickness_m, pn.height_m, pn.bays, pn.chord_spacing_m, p3.mount_m, p3.axis,
                                      p3.normal, pn.initial_tip_velocity_mps, p3.initial_edgewise_tip_velocity_mps,
                                      p3.initial_tip_twist_rate_radps};
  }
  if (const auto& t = sp.target; t.enabled) {
    const double n = std::sqrt(t.fixture_normal[0] * t.fixture_normal[0] + t.fixture_normal[1] * t.fixture_normal[1] +
                               t.fixture_normal[2] * t.fixture_normal[2]);
    d.target = SpatialTargetDescription{{t.mass_kg, {0, 0, 0}, tensor(t.inertia_kgm2)},
                                        t.size_m,
                                        t.position_m,
                                        quaternion(t.rpy_rad),
                                        t.velocity_mps,
                                        t.angular_velocity_radps,
                                        t.fixture_point_m,
                                        {t.fixture_normal[0] / n, t.fixture_normal[1] / n, t.fixture_normal[2] / n}};
  }
  return d;
}

}  // namespace ccsim::plant
