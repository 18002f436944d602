// The one header that includes Bullet. floatsph uses Debian's
// double-precision build (pkg-config bullet-float64); a float build would
// only fail at link time, so check here.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>

#include "sph/real.h"

static_assert(sizeof(btScalar) == sizeof(double),
              "floatsph needs Bullet built with BT_USE_DOUBLE_PRECISION (bullet-float64)");

namespace floatsph {

inline btVector3 to_bt(const Vec3& v) {
  return btVector3(v.x(), v.y(), v.z());
}
inline Vec3 from_bt(const btVector3& v) {
  return Vec3(v.x(), v.y(), v.z());
}
inline btQuaternion to_bt(const Eigen::Quaterniond& q) {
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
inline Eigen::Quaterniond from_bt(const btQuaternion& q) {
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
}
inline btTransform to_bt(const Vec3& origin, const Eigen::Quaterniond& q) {
  return btTransform(to_bt(q), to_bt(origin));
}

}  // namespace floatsph
