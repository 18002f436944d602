// The fluid side of a run: particles, neighbour grid, force model and time
// integrator, advanced one variable time step at a time.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "sph/derivatives.h"
#include "sph/force_model.h"
#include "sph/integrator.h"
#include "sph/io/binary_stream.h"
#include "sph/neighbor_grid.h"
#include "sph/neighbor_list.h"
#include "sph/outflow.h"
#include "sph/particle_guard.h"
#include "sph/particle_set.h"
#include "sph/scheme_options.h"
#include "sph/surface_samples.h"

namespace floatsph {

// Wall-clock seconds spent in each part of the step.
struct StepTimings {
  double neighbor_search = 0.0;
  double forces = 0.0;
  double update = 0.0;
  double boundary_motion = 0.0;
};

// Where and when a run went wrong.
struct Fault {
  std::string message;
};

template <int Dim>
class FluidSolver {
 public:
  // Called before each force evaluation with the stage time: moves body
  // shells and places the surface samples the evaluation extrapolates the
  // fluid pressure to (Derivatives::surface_pressure).
  using BoundaryMotion = std::function<void(Real t, ParticleSet<Dim>&, SurfaceSamples<Dim>&)>;

  // The particles' initial pressures are those of the equation of state at
  // their initial densities (the force pass sets them anew each evaluation).
  FluidSolver(const SchemeOptions<Dim>& options, ParticleSet<Dim> particles);

  ParticleSet<Dim>& particles() { return ps_; }
  const ParticleSet<Dim>& particles() const { return ps_; }
  const SchemeOptions<Dim>& options() const { return opt_; }
  const Derivatives<Dim>& derivatives() const { return d_; }
  const SurfaceSamples<Dim>& surface_samples() const { return samples_; }
  // The grid of the last rebuild_grid() (a step need not build it: call
  // rebuild_grid() before reading it after a step).
  const NeighborGrid<Dim>& grid() const { return grid_; }
  const NeighborList<Dim>& neighbor_list() const { return list_; }
  // How many times the neighbour list was built.
  long list_builds() const { return list_builds_; }
  const StepTimings& timings() const { return timings_; }
  Real time() const { return t_; }
  long steps() const { return steps_; }
  Real last_dt() const { return last_dt_; }

  void set_boundary_motion(BoundaryMotion motion) { motion_ = std::move(motion); }
  // The domain box: a fluid particle outside [lo, hi] has left it (see
  // set_outflow). Also sets the guard that every grid build passes first: a
  // particle farther out than the guard's margin, or faster than
  // kRunawaySpeedFactor c0, or not finite, throws ParticleFault.
  void set_bounds(const Vec<Dim>& lo, const Vec<Dim>& hi) {
    lo_ = lo, hi_ = hi;
    guard_ = make_particle_guard<Dim>(lo, hi, opt_.h, opt_.cfl, opt_.c0);
  }
  // Remove (default): apply_outflow() removes the fluid particles outside
  // the domain box; Fail: they are a fault.
  void set_outflow(OutflowMode mode) { outflow_ = mode; }
  // Between two steps: guards every particle (throws ParticleFault), then
  // removes the fluid particles outside the domain box, counting them, and
  // rebuilds the grid (Remove), or returns the fault of the first (Fail).
  // Removed particles take their fields with them (ParticleSet::keep_with_ids);
  // the others keep their ids.
  std::optional<Fault> apply_outflow();
  const OutflowCounts& outflow() const { return removed_; }

  // Time step from the CFL, force and viscous limits of the current derivatives.
  Real stable_dt() const;
  // Estimated first time step (before any force is known): CFL h / c0.
  Real initial_dt() const { return opt_.cfl * opt_.h / opt_.c0; }

  // One time step; dt_cap limits it (output times, end time). Returns dt.
  Real step(Real dt_cap);
  // NaN, density out of range or escaped particles; empty when healthy.
  std::optional<Fault> check_health() const;

  // Rebuilds the grid on the current positions (for probes after a step).
  void rebuild_grid();

  // Checkpoint between steps: every particle field in the current (sorted)
  // order, the time, the step count (it drives the Shepard filter), the last
  // dt and the positions the neighbour list was built on (the list, rebuilt
  // from them, is the same list, so the pairs are summed in the same order).
  // Nothing else carries over from one step to the next: the integrator
  // saves its state at the start of each step, and the grid and derivatives
  // are rebuilt by the step's first evaluation.
  void save_state(BinaryWriter& out) const;
  // Throws BinaryFormatError when the saved particles do not match this
  // scene's (count or fields).
  void restore_state(BinaryReader& in);

 private:
  void evaluate(Real t);
  void build_list();
  void remove_fluid_outside_bounds();

  SchemeOptions<Dim> opt_;
  ParticleSet<Dim> ps_;
  NeighborGrid<Dim> grid_;
  NeighborList<Dim> list_;
  long list_builds_ = 0;
  std::unique_ptr<ForceModel<Dim>> forces_;
  std::unique_ptr<Integrator<Dim>> integrator_;
  Derivatives<Dim> d_;
  SurfaceSamples<Dim> samples_;
  BoundaryMotion motion_;
  StepTimings timings_;
  Vec<Dim> lo_ = Vec<Dim>::Constant(-1e30), hi_ = Vec<Dim>::Constant(1e30);
  ParticleGuard<Dim> guard_;
  OutflowMode outflow_ = OutflowMode::Remove;
  OutflowCounts removed_;
  Real t_ = 0.0, last_dt_ = 0.0;
  long steps_ = 0;
};

}  // namespace floatsph
