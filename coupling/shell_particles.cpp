#include "coupling/shell_particles.h"

#include <cmath>

#include "sph/equation_of_state.h"

namespace floatsph {

template <int Dim>
void add_shell_particles(ParticleSet<Dim>& ps, std::vector<BodyShell>& shells,
                         const std::vector<BodyDescription>& descs,
                         const StillWaterLevels<Dim>& levels, const SchemeOptions<Dim>& o,
                         Real g_down) {
  const TaitEquationOfState eos{o.rho0, o.c0, o.gamma};
  const Real m = o.rho0 * std::pow(o.dp, Dim);
  for (std::size_t b = 0; b < shells.size(); ++b) {
    BodyShell& sh = shells[b];
    const Mat3 R = descs[b].orientation.toRotationMatrix();
    for (std::size_t k = 0; k < sh.local.size(); ++k) {
      sh.ids.push_back(static_cast<int>(ps.size()));
      const Vec3 x = descs[b].position + R * sh.local[k];
      const Real rho = g_down > 0.0 ? eos.density(o.rho0 * g_down * levels.depth(x)) : o.rho0;
      ps.add(from_world3<Dim>(x), Vec<Dim>::Zero(), rho, m, ParticleKind::Body, static_cast<int>(b),
             from_world3<Dim>(R * sh.normal[k]));
    }
  }
}

template void add_shell_particles<2>(ParticleSet<2>&, std::vector<BodyShell>&,
                                     const std::vector<BodyDescription>&,
                                     const StillWaterLevels<2>&, const SchemeOptions<2>&, Real);
template void add_shell_particles<3>(ParticleSet<3>&, std::vector<BodyShell>&,
                                     const std::vector<BodyDescription>&,
                                     const StillWaterLevels<3>&, const SchemeOptions<3>&, Real);

}  // namespace floatsph
