#include "coupling/displaced_fluid_mask.h"

namespace floatsph {
namespace {

// World bounding box of body d's shape, placed as it starts, grown by `margin`.
void world_bounds(const BodyDescription& d, Real margin, Vec3& lo, Vec3& hi) {
  const BoundingBox bb = d.shape.bounding_box();
  lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) ? bb.max[0] : bb.min[0], (k & 2) ? bb.max[1] : bb.min[1],
                      (k & 4) ? bb.max[2] : bb.min[2]);
    const Vec3 w = d.position + d.orientation * (corner - d.center_of_mass);
    lo = lo.cwiseMin(w), hi = hi.cwiseMax(w);
  }
  lo.array() -= margin, hi.array() += margin;
}

}  // namespace

template <int Dim>
void mark_displaced_fluid(const ParticleSet<Dim>& ps, const BodyDescription& d,
                          const ShellPlacement& placement, std::vector<char>& displaced) {
  Vec3 lo, hi;
  world_bounds(d, placement.dp, lo, hi);
  const Eigen::Quaterniond Rinv = d.orientation.conjugate();
  std::vector<Real> dist;
  std::vector<std::size_t> fluid_index;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid || displaced[i]) continue;
    const Vec3 x = to_world3<Dim>(ps.position[i]);
    bool outside = false;
    for (int a = 0; a < 3; ++a)
      if ((Dim == 3 || a != 1) && (x[a] < lo[a] || x[a] > hi[a])) outside = true;
    if (outside) continue;
    dist.push_back(d.shape.signed_distance(Rinv * (x - d.position) + d.center_of_mass));
    fluid_index.push_back(i);
  }
  const std::vector<char> inside = displaced_fluid(dist, placement);
  for (std::size_t k = 0; k < fluid_index.size(); ++k)
    if (inside[k]) displaced[fluid_index[k]] = 1;
}

template <int Dim>
void remove_marked_particles(ParticleSet<Dim>& ps, const std::vector<char>& marked) {
  std::vector<int> kept;
  kept.reserve(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!marked[i]) kept.push_back(static_cast<int>(i));
  ps.keep(kept);  // every field, through the particle set's one field list
}

template void mark_displaced_fluid<2>(const ParticleSet<2>&, const BodyDescription&,
                                      const ShellPlacement&, std::vector<char>&);
template void mark_displaced_fluid<3>(const ParticleSet<3>&, const BodyDescription&,
                                      const ShellPlacement&, std::vector<char>&);
template void remove_marked_particles<2>(ParticleSet<2>&, const std::vector<char>&);
template void remove_marked_particles<3>(ParticleSet<3>&, const std::vector<char>&);

}  // namespace floatsph
