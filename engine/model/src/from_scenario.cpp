// The model's Description of a scenario's system: planar (paper Table I conventions) or spatial
// (system.spatial), docs/model.md.
#include <Eigen/Geometry>
#include <stdexcept>

#include "ccsim/model/from_scenario.hpp"
#include "ccsim/model/arrays.hpp"

namespace ccsim::model {

namespace {

// Planar bodies only use I_zz; the same value is put on x and y so the tensor is a valid spatial one too.
Eigen::Matrix3d isotropic(double I_kgm2) { return I_kgm2 * Eigen::Matrix3d::Identity(); }

Eigen::Matrix3d rpy(const scenario::Vec3& a) {  // R = Rz(yaw) Ry(pitch) Rx(roll)
  return (Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// dimension: spatial — system.spatial with base.mass_kg.
Description describeSpatial(const scenario::System& system) {
  const auto& sp = system.spatial;
  Description d;
  d.dimension = Dimension::Spatial;
  d.base.mass_kg = system.base.mass_kg;
  d.base.inertia_kgm2 = toTensor(sp.base_inertia_kgm2);
  for (const auto& w : sp.wheels) {
    WheelDescription wd;
    wd.axis_B = toVector(w.axis).normalized();
    wd.position_B = toVector(w.position_m);
    wd.mass_kg = w.mass_kg;
    wd.spin_inertia_kgm2 = w.spin_inertia_kgm2;
    wd.transverse_inertia_kgm2 = w.transverse_inertia_kgm2;
    d.wheels.push_back(wd);
  }
  for (const auto& l : sp.links) {
    LinkDescription ld;
    ld.joint_position_parent_m = toVector(l.joint_position_m);
    ld.joint_rotation_parent = rpy(l.joint_rpy_rad);
    ld.axis = toVector(l.axis).normalized();
    ld.inertia.mass_kg = l.mass_kg;
    ld.inertia.com_m = toVector(l.com_m);
    ld.inertia.inertia_kgm2 = toTensor(l.inertia_kgm2);
    d.links.push_back(ld);
  }
  d.ee_position_last_m = toVector(sp.ee_position_m);
  d.ee_rotation_last = rpy(sp.ee_rpy_rad);
  return d;
}

}  // namespace

Description describe(const scenario::System& system) {
  if (system.dimension == "spatial") return describeSpatial(system);
  if (system.dimension != "planar")
    throw std::invalid_argument("model::describe: unknown dimension '" + system.dimension + "'");
  Description d;
  d.dimension = Dimension::Planar;
  d.base.mass_kg = system.base.mass_kg;
  d.base.inertia_kgm2 = isotropic(system.base.inertia_kgm2);
  for (const auto& w : system.wheels) {
    WheelDescription wd;
    wd.axis_B = Eigen::Vector3d::UnitZ();
    wd.position_B = Eigen::Vector3d::Zero();  // the scenario puts the wheel CoM at the base CoM
    wd.mass_kg = w.mass_kg;                   // the scenario's mass, 0 allowed (the plant's 1e-9 kg is Bullet's)
    wd.spin_inertia_kgm2 = w.inertia_kgm2;
    wd.transverse_inertia_kgm2 = 0.5 * w.inertia_kgm2;  // thin disc; irrelevant in the plane
    d.wheels.push_back(wd);
  }
  // Link i: frame origin at joint i, +y along the link (q = 0: along base +y), CoM at (0, r_i), next joint
  // at (0, r_i + l_i); joint 1 at r0 = mount_m in the base frame.
  double prev_length_m = 0;
  for (std::size_t i = 0; i < system.arm.links.size(); ++i) {
    const auto& l = system.arm.links[i];
    LinkDescription ld;
    ld.joint_position_parent_m = i == 0 ? Eigen::Vector3d(system.arm.mount_m[0], system.arm.mount_m[1], 0)
                                        : Eigen::Vector3d(0, prev_length_m, 0);
    ld.joint_rotation_parent = Eigen::Matrix3d::Identity();
    ld.axis = Eigen::Vector3d::UnitZ();
    ld.inertia.mass_kg = l.mass_kg;
    ld.inertia.com_m = Eigen::Vector3d(0, l.joint_to_com_m, 0);
    ld.inertia.inertia_kgm2 = isotropic(l.inertia_kgm2);
    d.links.push_back(ld);
    prev_length_m = l.joint_to_com_m + l.com_to_next_m;
  }
  // EE at the end of the last link, its x axis along the link: +90° about z from the link frame.
  d.ee_position_last_m = Eigen::Vector3d(0, prev_length_m, 0);
  d.ee_rotation_last = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return d;
}

scenario::System believedSystem(const scenario::Scenario& s) {
  scenario::System b = s.system;
  const auto& u = s.conditions.uncertainty;
  b.base.mass_kg *= u.base_mass_factor;
  b.base.inertia_kgm2 *= u.base_inertia_factor;
  b.arm.mount_m = {b.arm.mount_m[0] - u.base_com_offset_m[0], b.arm.mount_m[1] - u.base_com_offset_m[1]};
  b.contact.stiffness_Npm *= u.contact_stiffness_factor;
  b.contact.damping_Nspm *= u.contact_damping_factor;
  b.target.mass_kg *= u.target_mass_factor;
  b.target.inertia_kgm2 *= u.target_mass_factor;
  // The spatial chaser the same way: its base tensor scaled, the arm's first joint and the wheels seen from a CoM that
  // is off by the offset (in the base's x, y: the uncertainty's offset is planar).
  for (double& v : b.spatial.base_inertia_kgm2) v *= u.base_inertia_factor;
  for (auto& w : b.spatial.wheels) {
    w.position_m[0] -= u.base_com_offset_m[0];
    w.position_m[1] -= u.base_com_offset_m[1];
  }
  b.spatial.target.mass_kg *= u.target_mass_factor;
  for (double& v : b.spatial.target.inertia_kgm2) v *= u.target_mass_factor;
  if (!b.spatial.links.empty()) {
    b.spatial.links.front().joint_position_m[0] -= u.base_com_offset_m[0];
    b.spatial.links.front().joint_position_m[1] -= u.base_com_offset_m[1];
  }
  return b;
}

}  // namespace ccsim::model
