// What summary.json's `diagnostics` section reports about a run's health:
// the largest density deviation (with its time and place), the fluid mass
// and mechanical energy at the start and the end, fluid particles found
// inside a body, and the smallest gaps between a body and the tank walls
// or another body. The stress suite (tools/stress.py) reads it.
#pragma once

#include <nlohmann/json.hpp>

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
  void observe_bodies(Real t, const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid);

  // A fluid particle is inside a body when its nearest shell particle s
  // (within the grid radius) has it behind its outward normal:
  // (x - x_s) . n_s < 0. Returns their count.
  static int fluid_inside_bodies(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid);
  // The smallest signed distance from a shell particle of one body to a
  // shell particle of another along the latter's normal, the nearest one
  // within the grid radius (negative: the shells overlap); +inf when no two
  // bodies come that close.
  static Real body_body_gap(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid);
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
  Extreme density_;  // largest |rho/rho0 - 1|
  int inside_end_ = 0;
  Extreme inside_max_, wall_gap_, body_gap_;
};

}  // namespace floatsph
