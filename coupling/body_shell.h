// A body's shell of boundary particles, stored in body coordinates (relative
// to the centre of mass, body axes) with the exact geometric normal, and the
// surface elements of pressure integration: points on the exact surface with
// their outward normal and the length (2D) or area (3D) each stands for.
// World placement: x = c + R x0, v = v_c + w x (x - c).
#pragma once

#include <vector>

#include "bodies/shape.h"
#include "configs/config_enums.h"
#include "sph/real.h"

namespace floatsph {

struct BodyShell {
  // Particles.
  std::vector<Vec3> local;   // x0: body coordinates relative to the centre of mass
  std::vector<Vec3> normal;  // outward unit normal at the nearest surface point, body axes
  std::vector<int> ids;      // particle ids in the ParticleSet
  // Surface elements (Shape::sample_surface at spacing dp): where pressure
  // integration samples the fluid pressure and applies p a n. Their vector
  // areas sum to zero like the closed surface's.
  std::vector<Vec3> surface_point;   // body coordinates relative to the centre of mass
  std::vector<Vec3> surface_normal;  // outward unit normal, body axes
  std::vector<Real> surface_area;    // length per metre (2D) or area (3D)
  // The outline the shell was built from: shape coordinates s map to body
  // coordinates s - shape_com (the run diagnostics side fluid with it).
  Shape shape;
  Vec3 shape_com = Vec3::Zero();
  // The depth of the shape's deepest point under its surface (the largest
  // inscribed radius), sampled on a grid centred on the bounding box, dp/4
  // apart (finer across parts thinner than 2 dp, at most 65 points a side):
  // a plate one dp thick reads dp/2.
  Real inner_depth = 0;
  // The farthest corner of the shape's bounding box from shape_com (in the
  // x-z plane for a 2D shape): no point of the body lies farther.
  Real reach = 0;
};

struct ShellPlacement {
  ShellLayout layout = ShellLayout::Surface;
  Real dp = 0.01;
  int layers = 3;
  // Lattice layout: world lattice nodes origin + (i + 1/2) dp (the fluid's).
  Vec3 lattice_origin = Vec3::Zero();
  int dimension = 2;
};

// Builds the shell of `shape` whose centre of mass (shape coordinates) is
// `com`, placed at world pose (c, R). Surface layout: layers at depths
// (l + 1/2) dp inside the surface along the normal, outer points evenly
// spaced; a point that would pass the medial axis of a thin part or of an
// acute corner by over dp/2 is put on it instead; of points closer than
// dp/2 (two faces along an edge), only the first kept one counts (a point
// is dropped for a kept point only); lattice layout: the fluid-lattice nodes within `layers` dp
// inside the surface (the seed study's choice), normals from the closest
// surface point.
BodyShell build_shell(const Shape& shape, const Vec3& com, const Vec3& c,
                      const Eigen::Quaterniond& R, const ShellPlacement& placement);

// Which fluid nodes a body displaces, from their signed distances to its
// surface (negative inside). The removed nodes stand for the body's volume
// in the fluid, V = N dp^Dim:
// - lattice layout: the nodes the shell takes (d below a hair above 0), so
//   that no node is both shell and fluid;
// - surface layout: the nodes with d below the threshold whose count N
//   comes closest to sum_i f(d_i), f(d) = clamp(1/2 - d/dp, 0, 1) the share
//   of a node's cell inside a surface parallel to a cell face: exact for a
//   lattice-aligned box, and for a circle of radius 6-10 dp within a
//   fraction of a percent on average, where counting the nodes inside is off
//   by up to 7 % and clearing dp/2 around the surface by up to 18 %. The
//   fluid then ends about dp/2 from the outer shell layer, and a still body
//   feels the buoyancy of its own volume. Nodes at the same distance go
//   together, which keeps a body placed symmetrically on the lattice
//   symmetric.
std::vector<char> displaced_fluid(const std::vector<Real>& signed_distance,
                                  const ShellPlacement& placement);

}  // namespace floatsph
