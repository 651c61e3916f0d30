#pragma once
// A payload held rigidly by the last link (the grasped target): the description of the stack, for the laws and
// filters that run after a grasp (docs/model.md).
#include "ccsim/model/model.hpp"

namespace ccsim::model {

// The description with a body of `mass_kg` and planar inertia `inertia_kgm2` (about its CoM, z) whose CoM is at
// p_com_W, merged into the last link at the configuration d was computed for (d.T_WL: forwardKinematics first).
// Planar descriptions only (throws std::invalid_argument otherwise).
Description withPayload(const Model& m, const Data& d, const Eigen::Vector3d& p_com_W, double mass_kg,
                        double inertia_kgm2);

// The same for a spatial description: a body of `mass_kg` whose inertia about its CoM is I_body in its own axes,
// with its CoM at p_com_W and its axes R_W_body, merged into the last link at the configuration d was computed for
// (forwardKinematics first): the combined CoM, and both tensors taken into the link's axes and moved to it by the
// parallel-axis theorem. Spatial descriptions only (throws std::invalid_argument otherwise).
Description withSpatialPayload(const Model& m, const Data& d, const Eigen::Vector3d& p_com_W,
                               const Eigen::Matrix3d& R_W_body, double mass_kg, const Eigen::Matrix3d& I_body);

}  // namespace ccsim::model
