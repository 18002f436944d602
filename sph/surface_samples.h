// Points on the surface of moving solids where the force pass extrapolates
// the fluid pressure (sph/wall_pressure.h), for pressure integration: each
// point's position and the solid's acceleration there, placed with the
// boundaries before every force evaluation. The pressures come back in
// Derivatives::surface_pressure, in the same order.
#pragma once

#include <vector>

#include "sph/real.h"

namespace floatsph {

template <int Dim>
struct SurfaceSamples {
  std::vector<Vec<Dim>> position;
  std::vector<Vec<Dim>> acceleration;

  std::size_t size() const { return position.size(); }
  void clear() {
    position.clear();
    acceleration.clear();
  }
  void add(const Vec<Dim>& x, const Vec<Dim>& a) {
    position.push_back(x);
    acceleration.push_back(a);
  }
};

}  // namespace floatsph
