#pragma once
// The spatial plant's conversions between its description's arrays, Eigen and Bullet (shared by its files and the
// panel's). Internal to engine/plant.
#include <btBulletDynamicsCommon.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ccsim/plant/spatial.hpp"

namespace ccsim::plant::spatial {

inline Eigen::Vector3d v3(const Vec3& v) { return {v[0], v[1], v[2]}; }
inline Eigen::Matrix3d m3(const Mat3& m) {
  Eigen::Matrix3d r;
  r << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return r;
}
inline btVector3 bt(const Eigen::Vector3d& v) { return {btScalar(v.x()), btScalar(v.y()), btScalar(v.z())}; }
inline btQuaternion btRotation(const Eigen::Matrix3d& R) {  // the rotation R as Bullet's quaternion
  const Eigen::Quaterniond q(R);
  return {btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())};
}
inline Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Matrix3d eig(const btQuaternion& q) {
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
}
inline SpatialPose pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return {{p.x(), p.y(), p.z()}, {q.w(), q.x(), q.y(), q.z()}};
}

}  // namespace ccsim::plant::spatial
