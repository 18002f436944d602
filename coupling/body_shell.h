// A body's shell of boundary particles, stored in body coordinates (relative
// to the centre of mass, body axes) with the exact geometric normal and the
// surface length (2D) or area (3D) that each outer particle stands for.
// World placement: x = c + R x0, v = v_c + w x (x - c).
#pragma once

#include <vector>

#include "bodies/shape.h"
#include "sph/real.h"

namespace floatsph {

enum class ShellLayout { Lattice, Surface };

struct BodyShell {
  std::vector<Vec3> local;   // x0: body coordinates relative to the centre of mass
  std::vector<Vec3> normal;  // outward unit normal, body axes
  std::vector<Real> area;    // surface share (outer layer; 0 for inner layers)
  std::vector<Real> depth;   // distance below the surface along the normal (>= 0)
  std::vector<int> ids;      // particle ids in the ParticleSet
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
// spaced; lattice layout: the fluid-lattice nodes within `layers` dp inside
// the surface (the seed study's choice), normals from the closest surface point.
BodyShell build_shell(const Shape& shape, const Vec3& com, const Vec3& c,
                      const Eigen::Quaterniond& R, const ShellPlacement& placement);

// Signed distance below which a fluid node is removed: it lies inside the
// body or too close to the shell (surface layout: closer than dp/2 to the
// surface; a node exactly dp/2 away, one spacing from the outer shell layer,
// stays, whatever the rounding of the distance).
Real fluid_clearance(const ShellPlacement& placement);

}  // namespace floatsph
