// The model description checked and the model built (docs/model.md).
#include "detail.hpp"

namespace ccsim::model {

Model Model::build(const Description& d) {
  const bool planar = d.dimension == Dimension::Planar;
  require(!d.links.empty(), "the arm needs at least one link (the EE is on the last link)");
  checkInertia(d.base, "base", true);
  require(d.base.com_m.cwiseAbs().maxCoeff() == 0, "base.com_m must be zero (the base frame is at the base CoM)");
  if (!planar) {
    const Eigen::SelfAdjointEigenSolver<Matrix3d> es(d.base.inertia_kgm2, Eigen::EigenvaluesOnly);
    require(es.eigenvalues().minCoeff() > 0, "base inertia must be positive definite in a spatial model");
  } else {
    require(d.base.inertia_kgm2(2, 2) > 0, "base inertia about z must be > 0");
  }
  for (std::size_t k = 0; k < d.wheels.size(); ++k) {
    const auto& w = d.wheels[k];
    const std::string name = "wheel " + std::to_string(k + 1);
    require(finite(w.axis_B) && finite(w.position_B) && std::isfinite(w.mass_kg) && std::isfinite(w.spin_inertia_kgm2) &&
                std::isfinite(w.transverse_inertia_kgm2),
            name + ": non-finite data");
    require(std::fabs(w.axis_B.norm() - 1) < kUnitTol, name + ": axis_B must be a unit vector");
    require(w.mass_kg >= 0, name + ": mass must be >= 0");
    require(w.spin_inertia_kgm2 > 0, name + ": spin inertia must be > 0");
    require(w.transverse_inertia_kgm2 >= 0, name + ": transverse inertia must be >= 0");
    if (planar) {
      require(alongZ(w.axis_B), name + ": a planar model needs the spin axis along ±z");
      require(inPlane(w.position_B), name + ": a planar model needs position_B.z = 0");
    }
  }
  for (std::size_t i = 0; i < d.links.size(); ++i) {
    const auto& l = d.links[i];
    const std::string name = "link " + std::to_string(i + 1);
    require(finite(l.joint_position_parent_m) && finite(l.axis), name + ": non-finite joint data");
    checkRotation(l.joint_rotation_parent, name + ": joint_rotation_parent");
    require(std::fabs(l.axis.norm() - 1) < kUnitTol, name + ": axis must be a unit vector");
    checkInertia(l.inertia, name, true);
    if (planar) {
      require(alongZ(l.axis), name + ": a planar model needs the joint axis along ±z");
      require(inPlane(l.joint_position_parent_m), name + ": a planar model needs joint_position_parent_m.z = 0");
      require(aboutZ(l.joint_rotation_parent), name + ": a planar model needs joint_rotation_parent about z");
      require(inPlane(l.inertia.com_m), name + ": a planar model needs com_m.z = 0");
    }
  }
  require(finite(d.ee_position_last_m), "ee_position_last_m is not finite");
  checkRotation(d.ee_rotation_last, "ee_rotation_last");
  if (planar) {
    require(inPlane(d.ee_position_last_m), "a planar model needs ee_position_last_m.z = 0");
    require(aboutZ(d.ee_rotation_last), "a planar model needs ee_rotation_last about z");
  }

  Model m;
  m.d_ = d;
  m.n_lin_ = planar ? 2 : 3;
  m.n_ang_ = planar ? 1 : 3;
  m.n_base_ = m.n_lin_ + m.n_ang_;
  m.nv_ = m.n_base_ + m.nWheels() + m.nJoints();
  m.total_mass_ = d.base.mass_kg;
  for (const auto& w : d.wheels) m.total_mass_ += w.mass_kg;
  for (const auto& l : d.links) m.total_mass_ += l.inertia.mass_kg;
  return m;
}

}  // namespace ccsim::model
