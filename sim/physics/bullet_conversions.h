#pragma once
// Conversions between Eigen and Bullet types. Internal to sim/: nobody outside sim/ sees Bullet.

#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>

namespace nasgrasp::internal {

inline btVector3 ToBt(const Eigen::Vector3d& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()),
                   static_cast<btScalar>(v.z()));
}

inline btQuaternion ToBt(const Eigen::Quaterniond& q) {
  return btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()),
                      static_cast<btScalar>(q.z()), static_cast<btScalar>(q.w()));
}

inline btTransform ToBt(const Eigen::Isometry3d& X) {
  return btTransform(ToBt(Eigen::Quaterniond(X.linear()).normalized()), ToBt(X.translation()));
}

inline Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline Eigen::Quaterniond ToEigen(const btQuaternion& q) {
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
}

inline Eigen::Isometry3d ToEigen(const btTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = ToEigen(X.getRotation()).normalized().toRotationMatrix();
  out.translation() = ToEigen(X.getOrigin());
  return out;
}

}  // namespace nasgrasp::internal
