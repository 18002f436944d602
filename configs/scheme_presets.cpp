#include "configs/scheme_presets.h"

#include <cmath>

namespace floatsph {

SchemeConfig scheme_preset(Preset preset, int dimension) {
  SchemeConfig s;
  s.preset = preset;
  s.boundary = BoundaryType::Dbc;
  s.cfl = 0.2;
  s.shifting = false;
  s.shifting_settings.coefficient = 2.0;
  s.shifting_settings.surface_threshold = dimension - 0.5;
  // Both presets: artificial viscosity, delta 0.1, XSPH epsilon 0.5, tensile
  // correction epsilon 0.2 (the terms themselves on or off below).
  s.viscosity = ViscosityType::Artificial;
  s.delta = 0.1;
  s.xsph_epsilon = 0.5;
  s.tensile_epsilon = 0.2;
  switch (preset) {
    case Preset::Modern:
      // Adami walls and shells (SCHEME.md). With DBC shells the study's bodies
      // felt too much added mass: the buoyant cylinder rose at 4.4 instead of
      // about 5.4 m/s^2 and the cylinder entry decelerated too early.
      s.boundary = BoundaryType::Adami;
      s.kernel = KernelType::WendlandC2;
      s.h_over_dp = 1.5;
      s.alpha = 0.01;
      // Free-slip solids: the artificial viscosity is numerical (nu ~ alpha h c0 / 8,
      // ~1e-3 m^2/s here against water's 1e-6) and, on fluid-solid pairs, acts as
      // a boundary-layer drag the flows of these Reynolds numbers do not have.
      s.boundary_viscosity_factor = 0.0;
      s.diffusion = DiffusionType::Fourtakas;
      s.integrator = IntegratorType::Symplectic;
      s.xsph = false;
      s.shepard_every = 0;
      s.tensile_correction = false;
      break;
    case Preset::Paper:
      s.kernel = KernelType::CubicSpline;
      // The seed's coefh 0.92 (h = 1.30 dp) in 2D. In 3D coefh 0.92 gives
      // h = 1.59 dp, where the cubic spline's pairing instability sets still
      // water moving (measured: kinetic energy x100 in 1.2 s); h = 1.3 dp
      // (coefh 0.75) stays at rest.
      s.h_over_dp = dimension == 2 ? 0.92 * std::sqrt(2.0) : 1.3;
      s.alpha = 0.1;
      s.boundary_viscosity_factor = 1.0;
      s.diffusion = DiffusionType::None;
      s.integrator = IntegratorType::PredictorCorrector;
      s.xsph = true;
      s.shepard_every = 30;
      // Monaghan's (2000) artificial pressure, as the study's scheme lists it.
      // The study's buoyant and exit scenes turn it off (configs/paper/*.yaml,
      // README scheme.tensile_correction): there it breaks them.
      s.tensile_correction = true;
      break;
  }
  return s;
}

CouplingConfig coupling_preset(Preset preset) {
  CouplingConfig c;
  switch (preset) {
    case Preset::Modern:
      c.interval_steps = 1;
      c.force = WrenchMethod::Pairwise;
      break;
    case Preset::Paper:
      c.interval_steps = 10;
      c.force = WrenchMethod::PressureIntegration;
      c.exclude_fluid = false;  // the study has no such step
      break;
  }
  return c;
}

ShellLayout shell_placement_preset(Preset preset) {
  switch (preset) {
    case Preset::Modern:
      return ShellLayout::Surface;
    case Preset::Paper:
      return ShellLayout::Lattice;
  }
  return ShellLayout::Surface;
}

}  // namespace floatsph
