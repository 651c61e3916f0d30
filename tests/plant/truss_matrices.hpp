#pragma once
// The spatial panel's truss as a linear structure, assembled here from its members and masses, independently of
// Bullet: K = Σ k n nᵀ over the members (n the member's direction), M the lumped node masses, the root station's four
// nodes clamped (their rows and columns removed). Used by the static and the modal tests of the panel.
#include <Eigen/Dense>

#include "spatial_truss.hpp"

namespace ccsim::plant::test {

struct TrussMatrices {
  Eigen::MatrixXd K;   // free nodes only: 3 (nodes − 4) square
  Eigen::VectorXd m;   // the free nodes' masses, one per coordinate
};

inline TrussMatrices clampedTruss(const detail::SpatialTruss& t) {
  const int nodes = static_cast<int>(t.nodes_P_m.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * nodes, 3 * nodes);
  for (const auto& member : t.members) {
    const Eigen::Vector3d a(t.nodes_P_m[member.a].data()), b(t.nodes_P_m[member.b].data());
    const Eigen::Vector3d n = (b - a).normalized();
    const Eigen::Matrix3d k = member.stiffness_Npm * n * n.transpose();
    K.block<3, 3>(3 * member.a, 3 * member.a) += k;
    K.block<3, 3>(3 * member.b, 3 * member.b) += k;
    K.block<3, 3>(3 * member.a, 3 * member.b) -= k;
    K.block<3, 3>(3 * member.b, 3 * member.a) -= k;
  }
  const int free = 3 * (nodes - detail::kNodesPerStation);
  TrussMatrices out{K.bottomRightCorner(free, free), Eigen::VectorXd(free)};
  for (int i = 0; i < free; ++i) out.m(i) = t.masses_kg[static_cast<std::size_t>(detail::kNodesPerStation + i / 3)];
  return out;
}

}  // namespace ccsim::plant::test
