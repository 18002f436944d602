#include "coupling/scene_builder.h"

#include <cmath>
#include <stdexcept>

#include "configs/config_error.h"
#include "sph/equation_of_state.h"
#include "sph/lattice.h"

namespace floatsph {
namespace {

// Vertical extent of the fluid blocks, for the still-water depth.
void fluid_vertical_extent(const SceneConfig& s, Real& lo, Real& hi) {
  lo = 1e300, hi = -1e300;
  for (const auto& b : s.fluid.blocks) {
    if (b.kind == FluidBlockKind::Box) {
      lo = std::min(lo, b.min[2]);
      hi = std::max(hi, b.max[2]);
    } else {
      for (const auto& p : b.points) lo = std::min(lo, p[2]), hi = std::max(hi, p[2]);
    }
  }
}

}  // namespace

Real resolve_sound_speed(const SceneConfig& s) {
  // The loader resolves `sound_speed: auto` (configs/scene_resolve), so the
  // value written to summary.json is the one the run uses.
  return s.fluid.sound_speed;
}

template <int Dim>
SchemeOptions<Dim> scheme_options_from(const SceneConfig& s) {
  SchemeOptions<Dim> o;
  // The scheme section holds the solver's settings as they are.
  static_cast<SchemeSettings&>(o) = s.scheme;
  o.dp = s.fluid.dp;
  o.h = smoothing_length(s);
  o.rho0 = s.fluid.density;
  o.gamma = s.fluid.gamma;
  o.c0 = resolve_sound_speed(s);
  o.gravity = to_dim<Dim>(s.gravity);
  return o;
}

template <int Dim>
FluidSetup<Dim> build_fluid(const SceneConfig& s) {
  FluidSetup<Dim> out;
  out.scheme = scheme_options_from<Dim>(s);
  const auto& o = out.scheme;
  Lattice<Dim> lat;
  lat.dp = s.fluid.dp;
  const Vec<Dim> tank_lo = to_dim<Dim>(s.domain.tank.min), tank_hi = to_dim<Dim>(s.domain.tank.max);
  lat.origin = tank_lo;
  auto& ps = out.particles;
  for (const auto& b : s.fluid.blocks) {
    if (b.kind == FluidBlockKind::Box) {
      add_fluid_box<Dim>(ps, lat, to_dim<Dim>(b.min), to_dim<Dim>(b.max), o.rho0,
                         to_dim<Dim>(b.velocity));
    } else if constexpr (Dim == 2) {
      std::vector<Vec<2>> poly;
      for (const auto& p : b.points) poly.push_back(to_dim<2>(p));
      add_fluid_polygon(ps, lat, poly, o.rho0, to_dim<2>(b.velocity));
    }
  }
  const int layers =
      s.domain.tank.layers > 0 ? s.domain.tank.layers : layers_for_support(o.h, o.dp);
  add_tank_walls<Dim>(ps, lat, tank_lo, tank_hi, layers, s.domain.tank.open_top, o.rho0);
  if constexpr (Dim == 2) {
    bool walls = false;
    for (const auto& w : s.domain.walls) {
      std::vector<Vec<2>> pts;
      for (const auto& p : w.points) pts.push_back(to_dim<2>(p));
      if (w.closed && !pts.empty()) pts.push_back(pts.front());
      add_polyline_wall(ps, pts, o.dp, w.layers > 0 ? w.layers : layers, o.rho0);
      walls = true;
    }
    // Fluid nodes that a polyline wall crosses are removed.
    if (walls) remove_fluid_near_boundary<2>(ps, 0.75 * o.dp);
  }
  TaitEquationOfState eos{o.rho0, o.c0, o.gamma};
  set_hydrostatic_density<Dim>(ps, eos, o.gravity, o.dp);
  // Their pressures are set by the solver from these densities, once the
  // bodies have been added (FluidSolver's constructor).

  Real lo_z, hi_z;
  fluid_vertical_extent(s, lo_z, hi_z);
  out.fluid_height = hi_z - lo_z;
  // Escape bounds: the tank plus its wall layers and a margin; an open top
  // lets splashes rise as high again as the tank.
  const Real margin = layers * o.dp + 2.0 * o.h + s.domain.bounds_margin;
  out.bounds_lo = tank_lo - Vec<Dim>::Constant(margin);
  out.bounds_hi = tank_hi + Vec<Dim>::Constant(margin);
  constexpr int up = vertical_axis<Dim>();
  if (s.domain.tank.open_top) out.bounds_hi[up] += (tank_hi[up] - tank_lo[up]) + 1.0;

  for (const auto& p : s.probes) {
    ProbeSpec<Dim> spec;
    spec.name = p.name;
    spec.at = to_dim<Dim>(p.at);
    spec.axis = (Dim == 2 && p.axis == 2) ? 1 : p.axis;
    spec.direction = p.direction;
    spec.line_lo = tank_lo[up];
    spec.line_hi = tank_hi[up];
    spec.kind = p.type;
    out.probes.push_back(make_probe<Dim>(spec, o.kernel, o.h, o.dp));
  }
  return out;
}

template SchemeOptions<2> scheme_options_from<2>(const SceneConfig&);
template SchemeOptions<3> scheme_options_from<3>(const SceneConfig&);
template FluidSetup<2> build_fluid<2>(const SceneConfig&);
template FluidSetup<3> build_fluid<3>(const SceneConfig&);

}  // namespace floatsph
