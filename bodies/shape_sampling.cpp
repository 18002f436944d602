// Even sampling of shape surfaces for body shells.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "bodies/shape.h"

namespace floatsph {
namespace {

constexpr Real kPi = std::numbers::pi;

int divisions(Real length, Real spacing, int at_least = 1) {
  return std::max(at_least, static_cast<int>(std::lround(length / spacing)));
}

// Midpoints of equal segments along every edge of a counter-clockwise outline.
void sample_outline(const Polygon2& outline, Real spacing, std::vector<SurfacePoint>& out) {
  const std::size_t n = outline.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2>& a = outline[i];
    const Vec<2>& b = outline[(i + 1) % n];
    const Real len = (b - a).norm();
    const int m = divisions(len, spacing);
    const Vec3 normal = to_world3<2>(polygon_edge_normal(outline, i));
    for (int k = 0; k < m; ++k) {
      const Real t = (k + 0.5) / m;
      out.push_back({to_world3<2>(Vec<2>(a + t * (b - a))), normal, len / m});
    }
  }
}

// Cell centres of a rectangular face: centre c, edge vectors u and v (full
// lengths), outward normal n.
void sample_face(const Vec3& c, const Vec3& u, const Vec3& v, const Vec3& n, Real spacing,
                 std::vector<SurfacePoint>& out) {
  const int nu = divisions(u.norm(), spacing);
  const int nv = divisions(v.norm(), spacing);
  const Real area = u.norm() * v.norm() / (nu * nv);
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const Vec3 p = c + ((i + 0.5) / nu - 0.5) * u + ((j + 0.5) / nv - 0.5) * v;
      out.push_back({p, n, area});
    }
  }
}

// Fibonacci (golden-angle) lattice: n points of equal area on a sphere.
void sample_sphere(Real r, Real spacing, std::vector<SurfacePoint>& out) {
  const Real total = 4.0 * kPi * r * r;
  const int n = divisions(total, spacing * spacing, 2);
  const Real golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const Real z = 1.0 - (2.0 * i + 1.0) / n;
    const Real rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const Real phi = golden * i;
    const Vec3 normal(rho * std::cos(phi), rho * std::sin(phi), z);
    out.push_back({r * normal, normal, total / n});
  }
}

// Cylinder with axis y: side cells, and each end cap in concentric rings
// (a centre point for the innermost disc) of equal-area cells.
void sample_cylinder_y(Real r, Real len, Real spacing, std::vector<SurfacePoint>& out) {
  const int n_around = divisions(2.0 * kPi * r, spacing, 3);
  const int n_along = divisions(len, spacing);
  const Real side_area = 2.0 * kPi * r * len / (n_around * n_along);
  for (int i = 0; i < n_around; ++i) {
    const Real phi = 2.0 * kPi * (i + 0.5) / n_around;
    const Vec3 normal(std::cos(phi), 0.0, std::sin(phi));
    for (int j = 0; j < n_along; ++j) {
      const Real y = len * ((j + 0.5) / n_along - 0.5);
      out.push_back({r * normal + Vec3(0, y, 0), normal, side_area});
    }
  }
  const int n_rings = divisions(r, spacing);
  const Real dr = r / n_rings;
  for (int side = -1; side <= 1; side += 2) {
    const Vec3 normal(0.0, side, 0.0);
    const Real y = 0.5 * side * len;
    out.push_back({Vec3(0, y, 0), normal, kPi * dr * dr});
    for (int k = 1; k < n_rings; ++k) {
      const Real r_mid = (k + 0.5) * dr;
      const Real ring_area = kPi * ((k + 1) * (k + 1) - k * k) * dr * dr;
      const int m = divisions(2.0 * kPi * r_mid, spacing, 3);
      for (int i = 0; i < m; ++i) {
        const Real phi = 2.0 * kPi * (i + 0.5 * (k % 2)) / m;
        out.push_back(
            {Vec3(r_mid * std::cos(phi), y, r_mid * std::sin(phi)), normal, ring_area / m});
      }
    }
  }
}

}  // namespace

std::vector<SurfacePoint> Shape::sample_surface(Real spacing) const {
  if (!(spacing > 0) || !std::isfinite(spacing)) {
    throw std::invalid_argument("sample_surface: spacing must be positive");
  }
  std::vector<SurfacePoint> out;
  switch (kind_) {
    case ShapeKind::Box2d:
    case ShapeKind::Wedge2d:
    case ShapeKind::Polygon2d:
      sample_outline(outline_, spacing, out);
      break;
    case ShapeKind::Circle2d: {
      const int n = divisions(2.0 * kPi * radius_, spacing, 3);
      for (int i = 0; i < n; ++i) {
        const Real phi = 2.0 * kPi * i / n;
        const Vec3 normal(std::cos(phi), 0.0, std::sin(phi));
        out.push_back({radius_ * normal, normal, 2.0 * kPi * radius_ / n});
      }
      break;
    }
    case ShapeKind::Box3d: {
      const Vec3 h = 0.5 * size_;
      for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        Vec3 u = Vec3::Zero(), v = Vec3::Zero();
        u[b] = size_[b];
        v[c] = size_[c];
        for (int side = -1; side <= 1; side += 2) {
          Vec3 n = Vec3::Zero();
          n[a] = side;
          sample_face(side * h[a] * Vec3::Unit(a), u, v, n, spacing, out);
        }
      }
      break;
    }
    case ShapeKind::Sphere:
      sample_sphere(radius_, spacing, out);
      break;
    case ShapeKind::Cylinder: {
      sample_cylinder_y(radius_, length_, spacing, out);
      const Eigen::Quaterniond rot = cylinder_rotation();
      for (auto& sp : out) {
        sp.position = rot * sp.position;
        sp.normal = rot * sp.normal;
      }
      break;
    }
  }
  return out;
}

}  // namespace floatsph
