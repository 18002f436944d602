// Shape construction and mass properties.
#include "bodies/shape.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "bodies/convex_decomposition.h"

namespace floatsph {
namespace {

constexpr Real kPi = std::numbers::pi;

void require_positive(Real v, const char* what) {
  if (!(v > 0) || !std::isfinite(v)) {
    std::ostringstream msg;
    msg << what << " must be positive and finite, got " << v;
    throw std::invalid_argument(msg.str());
  }
}

// Full tensor of a unit-depth prism (y in [-0.5, 0.5]) from the second moments
// of its cross-section about the centroid.
Mat3 prism_inertia(Real density, Real area, Real sxx, Real szz, Real sxz) {
  const Real depth2 = area / 12.0;  // integral of y^2 over the depth, times area
  Mat3 inertia = Mat3::Zero();
  inertia(0, 0) = density * (szz + depth2);
  inertia(1, 1) = density * (sxx + szz);
  inertia(2, 2) = density * (sxx + depth2);
  inertia(0, 2) = inertia(2, 0) = -density * sxz;
  return inertia;
}

}  // namespace

Shape::Shape() = default;

Shape Shape::box_2d(Real sx, Real sz) {
  require_positive(sx, "box_2d size x");
  require_positive(sz, "box_2d size z");
  Shape s;
  s.kind_ = ShapeKind::Box2d;
  s.size_ = Vec3(sx, 1.0, sz);
  const Real a = 0.5 * sx, c = 0.5 * sz;
  s.outline_ = {Vec<2>(-a, -c), Vec<2>(a, -c), Vec<2>(a, c), Vec<2>(-a, c)};
  return s;
}

Shape Shape::circle_2d(Real radius) {
  require_positive(radius, "circle_2d radius");
  Shape s;
  s.kind_ = ShapeKind::Circle2d;
  s.radius_ = radius;
  return s;
}

Shape Shape::wedge_2d(Real breadth, Real deadrise_deg) {
  require_positive(breadth, "wedge_2d breadth");
  if (!(deadrise_deg > 0 && deadrise_deg < 90)) {
    std::ostringstream msg;
    msg << "wedge_2d deadrise_deg must lie in (0, 90), got " << deadrise_deg;
    throw std::invalid_argument(msg.str());
  }
  Shape s;
  s.kind_ = ShapeKind::Wedge2d;
  s.breadth_ = breadth;
  s.deadrise_deg_ = deadrise_deg;
  const Real h = 0.5 * breadth * std::tan(deadrise_deg * kPi / 180.0);
  s.outline_ = {Vec<2>(0.0, 0.0), Vec<2>(0.5 * breadth, h), Vec<2>(-0.5 * breadth, h)};
  return s;
}

Shape Shape::polygon_2d(const Polygon2& points) {
  validate_polygon(points, "polygon_2d");
  Shape s;
  s.kind_ = ShapeKind::Polygon2d;
  s.outline_ = points;
  return s;
}

Shape Shape::box_3d(const Vec3& size) {
  require_positive(size.x(), "box_3d size x");
  require_positive(size.y(), "box_3d size y");
  require_positive(size.z(), "box_3d size z");
  Shape s;
  s.kind_ = ShapeKind::Box3d;
  s.size_ = size;
  return s;
}

Shape Shape::sphere(Real radius) {
  require_positive(radius, "sphere radius");
  Shape s;
  s.kind_ = ShapeKind::Sphere;
  s.radius_ = radius;
  return s;
}

Shape Shape::cylinder(Real radius, Real length, const Vec3& axis) {
  require_positive(radius, "cylinder radius");
  require_positive(length, "cylinder length");
  if (!axis.allFinite() || !(axis.norm() > 0)) {
    throw std::invalid_argument("cylinder axis must be a non-zero vector");
  }
  Shape s;
  s.kind_ = ShapeKind::Cylinder;
  s.radius_ = radius;
  s.length_ = length;
  s.axis_ = axis.normalized();
  return s;
}

bool Shape::is_2d() const {
  switch (kind_) {
    case ShapeKind::Box2d:
    case ShapeKind::Circle2d:
    case ShapeKind::Wedge2d:
    case ShapeKind::Polygon2d:
      return true;
    case ShapeKind::Box3d:
    case ShapeKind::Sphere:
    case ShapeKind::Cylinder:
      return false;
  }
  return false;
}

Real Shape::measure() const {
  switch (kind_) {
    case ShapeKind::Box2d:
      return size_.x() * size_.z();
    case ShapeKind::Circle2d:
      return kPi * radius_ * radius_;
    case ShapeKind::Wedge2d:
    case ShapeKind::Polygon2d:
      return polygon_moments(outline_).area;
    case ShapeKind::Box3d:
      return size_.prod();
    case ShapeKind::Sphere:
      return 4.0 / 3.0 * kPi * radius_ * radius_ * radius_;
    case ShapeKind::Cylinder:
      return kPi * radius_ * radius_ * length_;
  }
  return 0;
}

Real Shape::surface_measure() const {
  switch (kind_) {
    case ShapeKind::Box2d:
      return 2.0 * (size_.x() + size_.z());
    case ShapeKind::Circle2d:
      return 2.0 * kPi * radius_;
    case ShapeKind::Wedge2d:
    case ShapeKind::Polygon2d:
      return polygon_perimeter(outline_);
    case ShapeKind::Box3d:
      return 2.0 * (size_.x() * size_.y() + size_.y() * size_.z() + size_.z() * size_.x());
    case ShapeKind::Sphere:
      return 4.0 * kPi * radius_ * radius_;
    case ShapeKind::Cylinder:
      return 2.0 * kPi * radius_ * (length_ + radius_);
  }
  return 0;
}

Vec3 Shape::centroid() const {
  if (kind_ == ShapeKind::Wedge2d || kind_ == ShapeKind::Polygon2d) {
    return to_world3<2>(polygon_moments(outline_).centroid);
  }
  return Vec3::Zero();
}

Mat3 Shape::inertia_about_centroid(Real density) const {
  const Real m = density * measure();
  switch (kind_) {
    case ShapeKind::Box2d: {
      const Real a = size_.x(), c = size_.z();
      const Real area = a * c;
      return prism_inertia(density, area, area * a * a / 12.0, area * c * c / 12.0, 0.0);
    }
    case ShapeKind::Circle2d: {
      const Real area = measure();
      const Real quarter = area * radius_ * radius_ / 4.0;  // integral of x^2 over a disc
      return prism_inertia(density, area, quarter, quarter, 0.0);
    }
    case ShapeKind::Wedge2d:
    case ShapeKind::Polygon2d: {
      const PolygonMoments pm = polygon_moments(outline_);
      return prism_inertia(density, pm.area, pm.sxx, pm.szz, pm.sxz);
    }
    case ShapeKind::Box3d: {
      const Vec3 s2 = size_.cwiseProduct(size_);
      return (m / 12.0 * Vec3(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y())).asDiagonal();
    }
    case ShapeKind::Sphere:
      return Mat3::Identity() * (0.4 * m * radius_ * radius_);
    case ShapeKind::Cylinder: {
      const Real side = m * (3.0 * radius_ * radius_ + length_ * length_) / 12.0;
      const Mat3 local = Vec3(side, 0.5 * m * radius_ * radius_, side).asDiagonal();
      const Mat3 r = cylinder_rotation().toRotationMatrix();
      Mat3 inertia = r * local * r.transpose();
      return 0.5 * (inertia + inertia.transpose());
    }
  }
  return Mat3::Zero();
}

BoundingBox Shape::bounding_box() const {
  BoundingBox box;
  switch (kind_) {
    case ShapeKind::Box2d:
    case ShapeKind::Box3d:
      box.max = 0.5 * size_;
      break;
    case ShapeKind::Circle2d:
      box.max = Vec3(radius_, 0.5, radius_);
      break;
    case ShapeKind::Wedge2d:
    case ShapeKind::Polygon2d: {
      Vec<2> lo = outline_[0], hi = outline_[0];
      for (const auto& v : outline_) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      box.min = Vec3(lo[0], -0.5, lo[1]);
      box.max = Vec3(hi[0], 0.5, hi[1]);
      return box;
    }
    case ShapeKind::Sphere:
      box.max = Vec3::Constant(radius_);
      break;
    case ShapeKind::Cylinder:
      for (int i = 0; i < 3; ++i) {
        const Real a = axis_[i];
        box.max[i] = 0.5 * length_ * std::abs(a) + radius_ * std::sqrt(std::max(0.0, 1.0 - a * a));
      }
      break;
  }
  box.min = -box.max;
  return box;
}

std::vector<Polygon2> Shape::convex_pieces() const {
  if (outline_.empty()) throw std::logic_error("convex_pieces: shape has no polygon outline");
  return convex_decomposition(outline_);
}

Eigen::Quaterniond Shape::cylinder_rotation() const {
  return Eigen::Quaterniond::FromTwoVectors(Vec3::UnitY(), axis_);
}

}  // namespace floatsph
