// What summary.json's `diagnostics` section reports about a run's health:
// the largest density deviation (with its time and place), the fluid mass
// and mechanical energy at the start and the end, fluid particles found
// inside a body, and the smallest gaps between a body and the tank walls
// or another body. The stress suite (tools/stress.py) reads it.
#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "coupling/body_coupling.h"
#include "coupling/fluid_exclusion.h"
#include "sph/neighbor_grid.h"
#include "sph/particle_set.h"

namespace floatsph {

template <int Dim>
class RunDiagnostics {
 public:
  // rho0 the rest density; gravity and the tank box (interior) as the
  // scene gives them; an open top has no lid to measure a gap to.
  RunDiagnostics(Real rho0, Real dp, const Vec<Dim>& gravity, const Vec<Dim>& tank_lo,
                 const Vec<Dim>& tank_hi, bool open_top);

  // O(n), every few steps: density deviation, fluid mass and energy.
  // Non-finite values are skipped (the particle guard names those).
  void observe(Real t, const ParticleSet<Dim>& ps);
  // At probe times, with `grid` built on ps's current positions (radius
  // 2 h): fluid inside bodies and the gaps of the bodies.
  // `outlines`: the bodies' true shapes as placed at t.
  void observe_bodies(Real t, const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid,
                      const std::vector<BodyOutline>& outlines);

  // After each step: the fluid the exclusion moved back out of the bodies
  // (coupling/fluid_exclusion.h), counted and its deepest kept.
  void observe_exclusion(Real t, const ExclusionResult& r, const ParticleSet<Dim>& ps);

  // Flags, by particle id, of the shell particles on a body's outer layer:
  // no shell particle of the same body within the grid radius lies in front
  // of it along its normal (by more than dp/2, within 0.75 dp of the normal
  // line). Bodies are rigid, so the flags found once hold for the run.
  static std::vector<char> outer_layer(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid,
                                       Real dp);
  // Signed distance of p to each body (d[body], -inf where none is near):
  // the largest (p - x_s) . n_s over the body's outer shell particles s
  // within the grid radius. Exact inside a convex body's faces, a lower
  // bound of the distance outside; the nearest shell particle alone would
  // side a point beside a corner with the other face. under[body]: p lies
  // within dp of the normal line of one of them (a point behind a lone
  // corner particle, beyond the shell's edge or a hole in it, is not
  // inside: negative distances count only with `under`).
  static void plane_distances(const Vec<Dim>& p, int skip_body, const ParticleSet<Dim>& ps,
                              const NeighborGrid<Dim>& grid, const std::vector<char>& outer,
                              Real dp, std::vector<Real>& d, std::vector<char>& under);
  // Fluid particles inside a body: deeper inside its true outline than
  // counted_depth() (a fluid particle at rest against a shell lies about
  // dp/2 outside it). Counted against the shapes, not the shell: the outer
  // shell layer's planes side fluid beyond an acute corner or above a plate
  // one dp thick (one merged layer, one normal) with the wrong face.
  // `deepest` (when given): the depth inside the outline of the deepest
  // fluid particle near a body (negative: outside), its index in ps.
  struct Deepest {
    Real depth = -std::numeric_limits<Real>::infinity();
    int index = -1;
  };
  // dp/2 (the outer shell layer's depth), or half the body's inner depth
  // where it is thinner (a plate one dp thick: dp/4, so that fluid at its
  // mid-plane, where its one shell layer lies, counts).
  static Real counted_depth(const BodyOutline& o, Real dp);
  static int fluid_inside_bodies(const ParticleSet<Dim>& ps,
                                 const std::vector<BodyOutline>& outlines, Real dp,
                                 Deepest* deepest = nullptr);
  // The smallest plane distance of an outer shell particle of one body to
  // another body (negative: the shells overlap); +inf when no two bodies
  // come within the grid radius.
  static Real body_body_gap(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid,
                            const std::vector<char>& outer, Real dp);
  // The smallest signed distance from a shell particle to the tank box's
  // faces (negative: through a wall); the lid is skipped for an open top.
  Real body_wall_gap(const ParticleSet<Dim>& ps) const;

  nlohmann::ordered_json to_json() const;

 private:
  struct Extreme {
    Real value = 0, t = 0;
    Vec<Dim> where = Vec<Dim>::Zero();
    int id = -1;
    bool seen = false;
  };
  Real rho0_, dp_;
  Vec<Dim> g_, lo_, hi_;
  bool open_top_;
  bool started_ = false;
  Real t0_ = 0, t_last_ = 0;
  Real mass0_ = 0, mass_ = 0, energy0_ = 0, energy_ = 0, energy_min_ = 0, energy_max_ = 0;
  Extreme density_;          // largest |rho/rho0 - 1|
  std::vector<char> outer_;  // outer_layer(), found at the first observe_bodies()
  int inside_end_ = 0;
  Extreme inside_max_, wall_gap_, body_gap_;
  Extreme deepest_;               // the deepest fluid particle inside a body (value in dp)
  long long excluded_moves_ = 0;  // fluid particles moved out of a body, summed over steps
  long long excluded_steps_ = 0;  // steps that moved any
  Extreme excluded_deepest_;      // the deepest of them before its move (value in dp)
};

}  // namespace floatsph
