// Point queries on shapes: signed distance, inside test, closest surface point.
#include <cmath>

#include "bodies/shape.h"

namespace floatsph {
namespace {

// Closest point on the surface of an axis-aligned box [-h, h] in N dimensions
// (N = 2 or 3), with outward normal and signed distance.
template <int N>
void box_closest(const Vec<N>& p, const Vec<N>& h, Vec<N>& point, Vec<N>& normal, Real& dist) {
  const Vec<N> q = p.cwiseMax(-h).cwiseMin(h);
  if ((p.cwiseAbs().array() > h.array()).any()) {
    point = q;
    const Vec<N> d = p - q;
    dist = d.norm();
    normal = d / dist;
    return;
  }
  int k = 0;
  Real gap = h[0] - std::abs(p[0]);
  for (int i = 1; i < N; ++i) {
    const Real g = h[i] - std::abs(p[i]);
    if (g < gap) {
      gap = g;
      k = i;
    }
  }
  const Real sign = p[k] < 0 ? -1.0 : 1.0;
  point = p;
  point[k] = sign * h[k];
  normal = Vec<N>::Zero();
  normal[k] = sign;
  dist = -gap;
}

Real box_distance3(const Vec3& p, const Vec3& h) {
  const Vec3 q = p.cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Sphere (3D) or circle (2D) of radius r about the origin.
template <int N>
void round_closest(const Vec<N>& p, Real r, Vec<N>& point, Vec<N>& normal, Real& dist) {
  const Real len = p.norm();
  if (len > 0) {
    normal = p / len;
  } else {
    normal = Vec<N>::Zero();
    normal[N - 1] = 1.0;  // any direction will do at the centre; pick "up"
  }
  point = r * normal;
  dist = len - r;
}

}  // namespace

Real Shape::signed_distance(const Vec3& p) const {
  const Vec<2> pxz = from_world3<2>(p);
  switch (kind_) {
    case ShapeKind::Box2d: {
      const Vec<2> q = pxz.cwiseAbs() - Vec<2>(0.5 * size_.x(), 0.5 * size_.z());
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case ShapeKind::Circle2d:
      return pxz.norm() - radius_;
    case ShapeKind::Wedge2d:
    case ShapeKind::Polygon2d:
      return polygon_closest(outline_, pxz).distance;
    case ShapeKind::Box3d:
      return box_distance3(p, 0.5 * size_);
    case ShapeKind::Sphere:
      return p.norm() - radius_;
    case ShapeKind::Cylinder: {
      const Vec3 local = cylinder_rotation().conjugate() * p;
      const Vec<2> q =
          Vec<2>(std::hypot(local.x(), local.z()) - radius_, std::abs(local.y()) - 0.5 * length_);
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
  }
  return 0;
}

bool Shape::contains(const Vec3& p) const {
  return signed_distance(p) <= 0;
}

SurfacePoint Shape::closest_surface_point(const Vec3& p) const {
  SurfacePoint sp;
  const Vec<2> pxz = from_world3<2>(p);
  Vec<2> point2 = Vec<2>::Zero(), normal2 = Vec<2>::Zero();
  Real dist = 0;
  switch (kind_) {
    case ShapeKind::Box2d:
      box_closest<2>(pxz, Vec<2>(0.5 * size_.x(), 0.5 * size_.z()), point2, normal2, dist);
      break;
    case ShapeKind::Circle2d:
      round_closest<2>(pxz, radius_, point2, normal2, dist);
      break;
    case ShapeKind::Wedge2d:
    case ShapeKind::Polygon2d: {
      const PolygonClosest c = polygon_closest(outline_, pxz);
      point2 = c.point;
      normal2 = c.normal;
      break;
    }
    case ShapeKind::Box3d:
      box_closest<3>(p, 0.5 * size_, sp.position, sp.normal, dist);
      return sp;
    case ShapeKind::Sphere:
      round_closest<3>(p, radius_, sp.position, sp.normal, dist);
      return sp;
    case ShapeKind::Cylinder: {
      // Work in the (radial, axial) half-plane of the cylinder's own frame.
      const Eigen::Quaterniond rot = cylinder_rotation();
      const Vec3 local = rot.conjugate() * p;
      const Real rho = std::hypot(local.x(), local.z());
      const Vec3 radial = rho > 0 ? Vec3(local.x() / rho, 0.0, local.z() / rho) : Vec3::UnitX();
      Vec<2> q, n;
      box_closest<2>(Vec<2>(rho, local.y()), Vec<2>(radius_, 0.5 * length_), q, n, dist);
      // rho >= 0, so the rectangle's answer always lies on the rho >= 0 side.
      sp.position = rot * (q[0] * radial + q[1] * Vec3::UnitY());
      sp.normal = rot * (n[0] * radial + n[1] * Vec3::UnitY());
      return sp;
    }
  }
  sp.position = to_world3<2>(point2);
  sp.normal = to_world3<2>(normal2);
  return sp;
}

}  // namespace floatsph
