#pragma once
// The spatial plant's flexible panel (docs/plant.md, "The panel in 3-D"): the truss of spatial_truss.hpp as a Bullet
// soft body in the deformable multibody world, its root station anchored to the base's collider (two-way coupling),
// one undamped spring force with each member's stiffness; read out into the state. Internal to engine/plant.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "ccsim/plant/spatial.hpp"

class btDeformableMultiBodyDynamicsWorld;
class btMultiBody;

namespace ccsim::plant::detail {

class SpatialPanel {
 public:
  // Built in `world` around the chaser as it is now (the base's principal frame C turned by R_WB from B: R_BC),
  // the base given a collider (no collisions) to carry the anchors.
  SpatialPanel(const SpatialPanelDescription& d, btDeformableMultiBodyDynamicsWorld& world, btMultiBody& chaser,
               const Eigen::Matrix3d& R_BC);
  ~SpatialPanel();
  SpatialPanel(const SpatialPanel&) = delete;
  SpatialPanel& operator=(const SpatialPanel&) = delete;

  // The nodes, the tip's deflections and the springs' energy into s; each node's mass, position and velocity (W)
  // through add_point_mass, for the momentum and the kinetic energy. R_WB, p_B: the base's pose now.
  void read(SpatialPlantState& s, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& p_B,
            const std::function<void(double, const Eigen::Vector3d&, const Eigen::Vector3d&)>& add_point_mass) const;
  // Throws DivergenceError when a node's position or velocity is not finite or absurd.
  void checkFinite(double t_s) const;

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

}  // namespace ccsim::plant::detail
