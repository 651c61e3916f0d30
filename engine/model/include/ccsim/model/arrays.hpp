#pragma once
// The std::array forms that cross the Eigen-free headers (scenario, ports, plant: positions and vectors, quaternions
// [w, x, y, z], inertia tensors [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]) as Eigen types, for the code on the Eigen side (the
// model, the laws, the estimators, the runs, the scenes). One copy of each conversion.
#include <Eigen/Geometry>
#include <array>

namespace ccsim::model {

inline Eigen::Vector3d toVector(const std::array<double, 3>& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
// Not normalised: the caller does when the array may be off unit length.
inline Eigen::Quaterniond toQuaternion(const std::array<double, 4>& q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }
inline Eigen::Matrix3d toTensor(const std::array<double, 6>& I) {
  Eigen::Matrix3d m;
  m << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
  return m;
}

}  // namespace ccsim::model
