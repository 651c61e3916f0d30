#pragma once
// The joint-space mass matrix of a floating-base Bullet multibody, for both plants (planar and spatial). Internal to
// engine/plant.
#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <vector>

namespace ccsim::plant::detail {

// M of `mb` at its current configuration, in Bullet's generalized coordinates [ω (W), v (W), dofs], row-major
// (6 + dofs)²: Bullet gives M⁻¹ column by column (the response to unit generalized forces, from the articulated-body
// quantities of a dt = 0 pass, which changes no velocity); Gauss-Jordan with partial pivoting inverts it.
std::vector<double> bulletMassMatrix(btMultiBody& mb);

// The rows and columns `index` of the square row-major matrix m of size n (the caller's ordering).
std::vector<double> reorder(const std::vector<double>& m, int n, const std::vector<int>& index);

}  // namespace ccsim::plant::detail
