// What the simulation driver needs from the bodies in a scene: their shell
// particles, shell placement at any stage time, the fluid wrench handed to
// the body engine every coupling interval, and their rows in the outputs.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "coupling/fluid_exclusion.h"
#include "sph/derivatives.h"
#include "sph/fluid_solver.h"
#include "sph/io/binary_stream.h"
#include "sph/io/csv_series.h"
#include "sph/particle_set.h"
#include "sph/surface_samples.h"

namespace floatsph {

// A mooring line in summary.json: its own time step and the steps it took
// (lumped lines; 0 for spring laws).
struct MooringReport {
  std::string name;
  Real substep = 0;
  long long steps = 0;
};

template <int Dim>
class BodyCoupling {
 public:
  virtual ~BodyCoupling() = default;
  // Places every shell particle (position, velocity, acceleration, normal)
  // from the bodies' poses extrapolated to time t within the interval.
  virtual void place_shells(Real t, ParticleSet<Dim>& ps) = 0;
  // Places the points where the force pass extrapolates the fluid pressure
  // for the bodies (Derivatives::surface_pressure) as at time t.
  virtual void place_surface_samples(Real t, SurfaceSamples<Dim>& samples) const = 0;
  // After each fluid step: accumulates the fluid wrench and, at the end of
  // a coupling interval, advances the body engine.
  virtual void after_fluid_step(Real t, Real dt, const ParticleSet<Dim>& ps,
                                const Derivatives<Dim>& d) = 0;
  // Appends one row per body (and per mooring line) at time t.
  virtual void record(Real t, CsvSeries& bodies, CsvSeries& moorings) const = 0;
  virtual int body_count() const = 0;
  // Every body's outline as placed at time t.
  virtual std::vector<BodyOutline> outlines(Real t) const = 0;
  // After a step, with the shells placed at t: fluid deeper inside a body
  // than exclusion_limit is moved back onto its outline, and the momentum
  // it loses goes to the body (coupling/fluid_exclusion.h).
  virtual ExclusionResult keep_fluid_out(Real t, ParticleSet<Dim>& ps, Real dp) = 0;
  virtual int mooring_count() const = 0;
  virtual std::vector<MooringReport> mooring_reports() const = 0;
  // Seconds spent in the body engine and shell placement.
  virtual double body_seconds() const = 0;
  // Checkpoint between fluid steps: the coupling interval in progress and
  // the body engine's state. restore_state() expects the same scene.
  virtual void save_state(BinaryWriter& out) const = 0;
  virtual void restore_state(BinaryReader& in) = 0;
};

// Lets the bodies move with the fluid solver: before every force evaluation
// the shells and the surface samples are placed at the stage time; the
// shells are placed at t = 0 now.
template <int Dim>
void attach_bodies(FluidSolver<Dim>& solver, BodyCoupling<Dim>& bodies) {
  BodyCoupling<Dim>* b = &bodies;
  solver.set_boundary_motion([b](Real t, ParticleSet<Dim>& ps, SurfaceSamples<Dim>& samples) {
    b->place_shells(t, ps);
    b->place_surface_samples(t, samples);
  });
  b->place_shells(0.0, solver.particles());
}

}  // namespace floatsph
