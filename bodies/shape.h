// Body shapes in their own (shape) coordinates.
//
// All shapes are described with 3D vectors. 2D shapes are cross-sections in
// the x-z plane (y = 0) of prisms of unit depth (y from -0.5 to 0.5); their
// measure, inertia and surface lengths are per metre of depth, and their
// point queries (contains, signed_distance, closest_surface_point) use only
// the x and z of the query point and answer with y = 0.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "bodies/polygon_2d.h"
#include "sph/real.h"

namespace floatsph {

enum class ShapeKind { Box2d, Circle2d, Wedge2d, Polygon2d, Box3d, Sphere, Cylinder };

// A point on a body surface with its outward unit normal and the surface it
// stands for (a length per metre in 2D, an area in 3D).
struct SurfacePoint {
  Vec3 position = Vec3::Zero();
  Vec3 normal = Vec3::Zero();
  Real area = 0;
};

struct BoundingBox {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
};

class Shape {
 public:
  Shape();  // a 1 m 3D cube (a placeholder until a real shape is assigned)

  // 2D box of size [sx, sz], centred on the origin.
  static Shape box_2d(Real sx, Real sz);
  // 2D circle (a cylinder of unit depth along y), centred on the origin.
  static Shape circle_2d(Real radius);
  // Symmetric wedge: keel (apex) at the origin pointing down (-z), top edge at
  // height h = (breadth/2) tan(deadrise): the triangle (0,0), (b/2,h), (-b/2,h).
  static Shape wedge_2d(Real breadth, Real deadrise_deg);
  // Simple polygon, points (x, z) counter-clockwise (may be concave).
  static Shape polygon_2d(const Polygon2& points);
  // 3D box of size [sx, sy, sz], centred on the origin.
  static Shape box_3d(const Vec3& size);
  static Shape sphere(Real radius);
  // Cylinder centred on the origin, axis along `axis` (normalised; default y).
  static Shape cylinder(Real radius, Real length, const Vec3& axis = Vec3::UnitY());

  ShapeKind kind() const { return kind_; }
  bool is_2d() const;

  // Area (2D, per metre) or volume (3D) of the solid.
  Real measure() const;
  // Perimeter (2D) or surface area (3D).
  Real surface_measure() const;
  Vec3 centroid() const;
  // Exact inertia tensor of the uniform solid about its centroid, shape axes.
  // 2D: the unit-depth prism, per metre (I_yy is the in-plane one).
  Mat3 inertia_about_centroid(Real density) const;

  bool contains(const Vec3& p) const;  // signed_distance(p) <= 0
  Real signed_distance(const Vec3& p) const;
  // Nearest surface point and outward unit normal there (area is 0).
  SurfacePoint closest_surface_point(const Vec3& p) const;
  // Points spread evenly over the surface about `spacing` apart, each with
  // the exact outward normal and the length (2D) / area (3D) it stands for;
  // these sum to surface_measure(). No point is put on a corner or edge.
  std::vector<SurfacePoint> sample_surface(Real spacing) const;
  // Box around the solid; 2D shapes span y in [-0.5, 0.5].
  BoundingBox bounding_box() const;

  // Parameters.
  const Vec3& size() const { return size_; }  // boxes (2D: [sx, 1, sz])
  Real radius() const { return radius_; }     // circle, sphere, cylinder
  Real length() const { return length_; }     // cylinder
  const Vec3& axis() const { return axis_; }  // cylinder
  Real breadth() const { return breadth_; }   // wedge
  Real deadrise_deg() const { return deadrise_deg_; }
  // Outline (x, z) of a 2D box, wedge or polygon, counter-clockwise.
  const Polygon2& outline() const { return outline_; }
  // Convex pieces of a 2D box, wedge or polygon outline (see convex_decomposition).
  std::vector<Polygon2> convex_pieces() const;
  // Rotation taking the y axis to the cylinder axis.
  Eigen::Quaterniond cylinder_rotation() const;

 private:
  ShapeKind kind_ = ShapeKind::Box3d;
  Vec3 size_ = Vec3::Ones();
  Real radius_ = 0;
  Real length_ = 0;
  Vec3 axis_ = Vec3::UnitY();
  Real breadth_ = 0;
  Real deadrise_deg_ = 0;
  Polygon2 outline_;
};

}  // namespace floatsph
