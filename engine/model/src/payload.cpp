#include "ccsim/model/payload.hpp"

#include <stdexcept>

namespace ccsim::model {

Description withPayload(const Model& m, const Data& d, const Eigen::Vector3d& p_com_W, double mass_kg,
                        double inertia_kgm2) {
  if (m.dimension() != Dimension::Planar) throw std::invalid_argument("withPayload: planar models only");
  Description desc = m.description();
  if (desc.links.empty()) throw std::invalid_argument("withPayload: the model has no arm");
  auto& last = desc.links.back().inertia;
  const Eigen::Vector3d p_L = d.T_WL.back().inverse() * p_com_W;
  const double total = last.mass_kg + mass_kg;
  const Eigen::Vector3d com = (last.mass_kg * last.com_m + mass_kg * p_L) / total;
  // Parallel axis about z (planar bodies use I_zz, kept isotropic as Description wants).
  auto shifted = [](double mass, const Eigen::Vector3d& r) { return mass * (r.x() * r.x() + r.y() * r.y()); };
  const double I = last.inertia_kgm2(2, 2) + shifted(last.mass_kg, last.com_m - com) + inertia_kgm2 +
                   shifted(mass_kg, p_L - com);
  last.mass_kg = total;
  last.com_m = com;
  last.inertia_kgm2 = I * Eigen::Matrix3d::Identity();
  return desc;
}

Description withSpatialPayload(const Model& m, const Data& d, const Eigen::Vector3d& p_com_W,
                               const Eigen::Matrix3d& R_W_body, double mass_kg, const Eigen::Matrix3d& I_body) {
  if (m.dimension() != Dimension::Spatial) throw std::invalid_argument("withSpatialPayload: spatial models only");
  Description desc = m.description();
  if (desc.links.empty()) throw std::invalid_argument("withSpatialPayload: the model has no arm");
  auto& last = desc.links.back().inertia;
  const Eigen::Isometry3d& T_WL = d.T_WL.back();
  const Eigen::Vector3d p_L = T_WL.inverse() * p_com_W;
  const Eigen::Matrix3d R_L_body = T_WL.linear().transpose() * R_W_body;
  const double total = last.mass_kg + mass_kg;
  const Eigen::Vector3d com = (last.mass_kg * last.com_m + mass_kg * p_L) / total;
  // Parallel axis: a body's tensor about the point r away from its CoM adds m (|r|² 1 − r rᵀ).
  auto shifted = [](double mass, const Eigen::Vector3d& r) {
    return Eigen::Matrix3d(mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose()));
  };
  last.inertia_kgm2 = last.inertia_kgm2 + shifted(last.mass_kg, last.com_m - com) +
                      R_L_body * I_body * R_L_body.transpose() + shifted(mass_kg, p_L - com);
  last.mass_kg = total;
  last.com_m = com;
  return desc;
}

}  // namespace ccsim::model
