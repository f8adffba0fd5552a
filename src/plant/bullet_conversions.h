// The one place where Bullet and Eigen types meet. Include it only from .cc files: Bullet types
// never appear in a header that the rest of the project includes (bullet_plant.h is a pimpl).
#pragma once

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btScalar.h>
#include <LinearMath/btVector3.h>

#include <Eigen/Geometry>

// The project links bullet-float64 (pkg-config sets BT_USE_DOUBLE_PRECISION). A single-precision
// btScalar would lose the 1e-9 agreement with the closed-form plant, and mixing precisions fails
// only at link time, so refuse to compile instead.
static_assert(sizeof(btScalar) == sizeof(double), "Bullet must be the double-precision build");

namespace cartpole::bullet {

inline btVector3 to_bullet(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

inline Eigen::Vector3d to_eigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline btQuaternion to_bullet(const Eigen::Quaterniond& q) {
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

inline Eigen::Matrix3d to_eigen(const btMatrix3x3& m) {
  Eigen::Matrix3d result;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) result(row, col) = m[row][col];
  }
  return result;
}

}  // namespace cartpole::bullet
