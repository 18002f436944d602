#include "configs/shape_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace floatsph {
namespace {

constexpr Real kPi = std::numbers::pi_v<Real>;

// Points whose hull holds the shape (for round shapes, the corners of its
// bounding box, which over-estimates a little once rotated).
std::vector<Vec3> outline(const ShapeConfig& s) {
  switch (s.type) {
    case ShapeType::Box: {
      std::vector<Vec3> out;
      const Vec3 h = 0.5 * s.size;
      for (int i = 0; i < 8; ++i) {
        out.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                         (i & 4) ? h.z() : -h.z());
      }
      return out;
    }
    case ShapeType::Wedge:
      return wedge_points(s.breadth, s.deadrise_deg);
    case ShapeType::Polygon:
      return s.points;
    case ShapeType::Circle:
    case ShapeType::Sphere:
    case ShapeType::Cylinder: {
      const Real r = s.radius;
      const Real hy =
          s.type == ShapeType::Circle ? 0.0 : (s.type == ShapeType::Sphere ? r : 0.5 * s.length);
      std::vector<Vec3> out;
      for (int i = 0; i < 8; ++i) {
        out.emplace_back((i & 1) ? r : -r, (i & 2) ? hy : -hy, (i & 4) ? r : -r);
      }
      return out;
    }
  }
  return {};
}

}  // namespace

Real polygon_signed_area(const std::vector<Vec3>& p) {
  Real twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    twice += a.x() * b.z() - b.x() * a.z();
  }
  return 0.5 * twice;
}

Vec3 polygon_centroid(const std::vector<Vec3>& p) {
  Real twice_area = 0, cx = 0, cz = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    const Real cross = a.x() * b.z() - b.x() * a.z();
    twice_area += cross;
    cx += (a.x() + b.x()) * cross;
    cz += (a.z() + b.z()) * cross;
  }
  if (twice_area == 0) return Vec3::Zero();
  return Vec3(cx / (3 * twice_area), 0, cz / (3 * twice_area));
}

bool point_in_polygon(const Vec3& q, const std::vector<Vec3>& p) {
  bool inside = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    const Vec3& a = p[i];
    const Vec3& b = p[j];
    if ((a.z() > q.z()) != (b.z() > q.z())) {
      const Real x_cross = a.x() + (q.z() - a.z()) * (b.x() - a.x()) / (b.z() - a.z());
      if (q.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

std::vector<Vec3> wedge_points(Real breadth, Real deadrise_deg) {
  const Real half = 0.5 * breadth;
  const Real h = half * std::tan(deadrise_deg * kPi / 180);
  return {Vec3(0, 0, 0), Vec3(half, 0, h), Vec3(-half, 0, h)};
}

Real shape_measure(const ShapeConfig& s, int dimension) {
  switch (s.type) {
    case ShapeType::Box:
      return dimension == 2 ? s.size.x() * s.size.z() : s.size.prod();
    case ShapeType::Circle:
      return kPi * s.radius * s.radius;
    case ShapeType::Wedge:
      return polygon_signed_area(wedge_points(s.breadth, s.deadrise_deg));
    case ShapeType::Polygon:
      return polygon_signed_area(s.points);
    case ShapeType::Sphere:
      return 4.0 / 3.0 * kPi * s.radius * s.radius * s.radius;
    case ShapeType::Cylinder:
      return kPi * s.radius * s.radius * s.length;
  }
  return 0;
}

Vec3 shape_centroid(const ShapeConfig& s) {
  switch (s.type) {
    case ShapeType::Wedge:
      return polygon_centroid(wedge_points(s.breadth, s.deadrise_deg));
    case ShapeType::Polygon:
      return polygon_centroid(s.points);
    case ShapeType::Box:
    case ShapeType::Circle:
    case ShapeType::Sphere:
    case ShapeType::Cylinder:
      return Vec3::Zero();
  }
  return Vec3::Zero();
}

Quat orientation_from_angle_deg(Real angle_deg) {
  return Quat(Eigen::AngleAxis<Real>(angle_deg * kPi / 180, Vec3(0, -1, 0)));
}

void body_world_bounds(const BodyConfig& body, int dimension, Vec3& lo, Vec3& hi) {
  const Mat3 r = body.orientation.toRotationMatrix();
  lo = Vec3::Constant(std::numeric_limits<Real>::infinity());
  hi = -lo;
  for (const Vec3& p : outline(body.shape)) {
    const Vec3 w = body.position + r * (p - body.center_of_mass);
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  if (dimension == 2) lo.y() = hi.y() = 0;
}

Real body_reach(const BodyConfig& body) {
  Real reach = 0;
  for (const Vec3& p : outline(body.shape))
    reach = std::max(reach, (p - body.center_of_mass).norm());
  return reach;
}

}  // namespace floatsph
