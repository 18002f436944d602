// The still-water level over each lattice column, for the initial density
// of the body shells.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>

#include "sph/particle_set.h"

namespace floatsph {

// Still-water level of each lattice column (its top fluid particle + dp/2),
// taken before the bodies displace any fluid: shell particles below it start
// at the hydrostatic density, like the tank walls (DBC reads its pressure
// from the density; at rho0 a submerged shell would first suck fluid in).
template <int Dim>
class StillWaterLevels {
 public:
  StillWaterLevels(const ParticleSet<Dim>& ps, const Vec3& origin, Real dp)
      : origin_(origin), dp_(dp) {
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] != ParticleKind::Fluid) continue;
      const Vec3 x = to_world3<Dim>(ps.position[i]);
      const Real top = x[2] + 0.5 * dp;
      auto [it, added] = level_.emplace(key(x), top);
      if (!added && it->second < top) it->second = top;
    }
  }
  // Depth of world point x below the level of its column or of the nearest
  // column with fluid (within 8 columns); 0 where none or above the level.
  Real depth(const Vec3& x) const {
    const auto k = key(x);
    for (long r = 0; r <= 8; ++r)
      for (long i = -r; i <= r; ++i)
        for (long j = (Dim == 3 ? -r : 0); j <= (Dim == 3 ? r : 0); ++j) {
          if (std::max(std::abs(i), std::abs(j)) != r) continue;
          auto it = level_.find({k[0] + i, k[1] + j});
          if (it != level_.end()) return std::max(0.0, it->second - x[2]);
        }
    return 0.0;
  }

 private:
  std::array<long, 2> key(const Vec3& x) const {
    return {static_cast<long>(std::floor((x[0] - origin_[0]) / dp_)),
            Dim == 3 ? static_cast<long>(std::floor((x[1] - origin_[1]) / dp_)) : 0L};
  }
  Vec3 origin_;
  Real dp_;
  std::map<std::array<long, 2>, Real> level_;
};

}  // namespace floatsph
