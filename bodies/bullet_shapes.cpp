#include "bodies/bullet_shapes.h"

#include <algorithm>
#include <cmath>

namespace floatsph {
namespace {

Real margin_for(Real smallest_size) {
  return std::min(1e-3, 0.1 * smallest_size);
}

// Shape placed in the principal frame: wraps it in a compound when the
// native frame (rotation native_rot) differs from the principal frame.
void place(BulletShape& out, std::unique_ptr<btCollisionShape> native,
           const Eigen::Quaterniond& native_rot, const BodyFrame& frame) {
  const Eigen::Quaterniond rot = frame.axes.rotation.conjugate() * native_rot;
  const Vec3 origin = frame.to_principal(Vec3::Zero());
  btCollisionShape* raw = native.get();
  out.parts.push_back(std::move(native));
  if (origin == Vec3::Zero() && rot.coeffs() == Eigen::Quaterniond::Identity().coeffs()) {
    out.root = raw;
    return;
  }
  auto compound = std::make_unique<btCompoundShape>();
  compound->addChildShape(to_bt(origin, rot), raw);
  out.root = compound.get();
  out.parts.push_back(std::move(compound));
}

std::unique_ptr<btCollisionShape> box(const Vec3& half) {
  auto b = std::make_unique<btBoxShape>(to_bt(half));
  b->setMargin(margin_for(2.0 * half.minCoeff()));
  return b;
}

std::unique_ptr<btCollisionShape> cylinder_y(Real radius, Real half_length) {
  auto c = std::make_unique<btCylinderShape>(btVector3(radius, half_length, radius));
  c->setMargin(margin_for(std::min(2.0 * radius, 2.0 * half_length)));
  return c;
}

// Convex polygon moved inward by m (collinear corners dropped): with Bullet's
// margin m added back outside, the hull's faces are the true ones.
Polygon2 inset(const Polygon2& piece, Real m) {
  const std::size_t n = piece.size();
  Polygon2 out;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2>& prev = piece[(i + n - 1) % n];
    const Vec<2>& v = piece[i];
    const Vec<2>& next = piece[(i + 1) % n];
    const Vec<2> e0 = (v - prev).normalized(), e1 = (next - v).normalized();
    const Vec<2> n0(-e0[1], e0[0]), n1(-e1[1], e1[0]);  // inward (left) normals
    if (std::abs(e0[0] * e1[1] - e0[1] * e1[0]) < 1e-12) continue;
    out.push_back(v + m * (n0 + n1) / (1.0 + n0.dot(n1)));
  }
  return out;
}

void hulls(BulletShape& out, const Shape& shape, const BodyFrame& frame) {
  std::vector<btCollisionShape*> pieces;
  for (const Polygon2& piece : shape.convex_pieces()) {
    // Margin well inside the piece: 2 area / perimeter is about its inradius.
    const Real m = margin_for(0.5 * 2.0 * polygon_signed_area(piece) / polygon_perimeter(piece));
    auto hull = std::make_unique<btConvexHullShape>();
    for (const Vec<2>& v : inset(piece, m)) {
      for (Real y : {-0.5 + m, 0.5 - m}) {
        hull->addPoint(to_bt(frame.to_principal(Vec3(v[0], y, v[1]))), false);
      }
    }
    hull->recalcLocalAabb();
    hull->setMargin(m);
    pieces.push_back(hull.get());
    out.parts.push_back(std::move(hull));
  }
  if (pieces.size() == 1) {
    out.root = pieces[0];
    return;
  }
  auto compound = std::make_unique<btCompoundShape>();
  btTransform identity;
  identity.setIdentity();
  for (auto* p : pieces) compound->addChildShape(identity, p);
  out.root = compound.get();
  out.parts.push_back(std::move(compound));
}

}  // namespace

BulletShape make_bullet_shape(const Shape& shape, const BodyFrame& frame) {
  BulletShape out;
  const Eigen::Quaterniond none = Eigen::Quaterniond::Identity();
  switch (shape.kind()) {
    case ShapeKind::Box2d:
      place(out, box(Vec3(0.5 * shape.size().x(), 0.5, 0.5 * shape.size().z())), none, frame);
      break;
    case ShapeKind::Circle2d:
      place(out, cylinder_y(shape.radius(), 0.5), none, frame);
      break;
    case ShapeKind::Wedge2d:
    case ShapeKind::Polygon2d:
      hulls(out, shape, frame);
      break;
    case ShapeKind::Box3d:
      place(out, box(0.5 * shape.size()), none, frame);
      break;
    case ShapeKind::Sphere:
      place(out, std::make_unique<btSphereShape>(shape.radius()), none, frame);
      break;
    case ShapeKind::Cylinder:
      place(out, cylinder_y(shape.radius(), 0.5 * shape.length()), shape.cylinder_rotation(),
            frame);
      break;
  }
  return out;
}

BulletShape make_bullet_box(const Vec3& half_extents) {
  BulletShape out;
  out.parts.push_back(box(half_extents));
  out.root = out.parts.back().get();
  return out;
}

}  // namespace floatsph
