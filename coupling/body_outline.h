// A body's true outline, as the diagnostics and the fluid exclusion see it.
#pragma once

#include <limits>

#include "bodies/shape.h"
#include "sph/real.h"

namespace floatsph {

// A body's true outline at one time: a world point w lies at shape
// coordinates com + R^T (w - center); no point of the shape is farther than
// `reach` from the centre; `inner_depth` is the depth of its deepest point.
struct BodyOutline {
  const Shape* shape = nullptr;
  Vec3 com = Vec3::Zero();
  Vec3 center = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
  Real reach = 0;
  Real inner_depth = std::numeric_limits<Real>::infinity();
  Real signed_distance(const Vec3& w) const {
    return shape->signed_distance(com + rotation.transpose() * (w - center));
  }
};

}  // namespace floatsph
