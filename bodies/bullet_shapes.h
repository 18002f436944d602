// Bullet collision shapes for floatsph shapes, placed in the body's
// principal frame (origin at the centre of mass).
#pragma once

#include <memory>
#include <vector>

#include "bodies/body_frame.h"
#include "bodies/bullet_include.h"
#include "bodies/shape.h"

namespace floatsph {

// Owns every Bullet shape of one body; root is what the rigid body uses.
struct BulletShape {
  std::vector<std::unique_ptr<btCollisionShape>> parts;
  btCollisionShape* root = nullptr;
};

// 2D box: btBoxShape 1 m deep in y; circle: btCylinderShape along y, 1 m
// long; wedge and polygon: convex hulls of the prisms of their convex pieces;
// 3D box, sphere, cylinder: Bullet's own. A compound shape carries any shift
// or turn between the shape and principal frames (hull points are moved
// instead). Margins are small: min(1 mm, a tenth of the smallest size); hull
// points are set in by their margin, so every flat face is exact (Bullet adds
// the margin back outside, rounding the edges by it).
BulletShape make_bullet_shape(const Shape& shape, const BodyFrame& frame);

// Static box of the given half extents, centred on its own origin.
BulletShape make_bullet_box(const Vec3& half_extents);

}  // namespace floatsph
