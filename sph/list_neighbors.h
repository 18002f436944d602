// The neighbours of a particle within the kernel support, read from a Verlet
// list (sph/neighbor_list.h) instead of a grid scan: the same calls as
// NeighborGrid::for_each_neighbor, so a pass written for the grid (particle
// shifting) runs on the list the force pass already built. The list holds
// every pair within radius + skin on its build positions; while it is not
// stale for the positions given, it holds every pair within radius on them.
#pragma once

#include <cstdint>
#include <vector>

#include "sph/neighbor_list.h"
#include "sph/real.h"

namespace floatsph {

template <int Dim>
class ListNeighbors {
 public:
  explicit ListNeighbors(const NeighborList<Dim>& list)
      : list_(list), radius2_(list.radius() * list.radius()) {}

  // Calls fn(b, x_a - x_b, r2) for every listed b with |x_a - x_b| < radius
  // (fluid neighbours first, then solid ones; a wall or body particle lists
  // its fluid neighbours only).
  template <class Fn>
  void for_each_neighbor(int a, const std::vector<Vec<Dim>>& x, Fn&& fn) const {
    const int* nb = list_.neighbors();
    for (std::int64_t k = list_.begin(a), e = list_.end(a); k < e; ++k) {
      const int b = nb[k];
      const Vec<Dim> r = x[a] - x[b];
      const Real r2 = r.squaredNorm();
      if (r2 < radius2_) fn(b, r, r2);
    }
  }

 private:
  const NeighborList<Dim>& list_;
  Real radius2_;
};

}  // namespace floatsph
