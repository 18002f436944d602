// The type-erased interface to one force evaluation, and the factory that
// turns the run-time scheme choice into one concrete template instantiation.
#pragma once

#include <memory>

#include "sph/derivatives.h"
#include "sph/neighbor_grid.h"
#include "sph/neighbor_list.h"
#include "sph/particle_set.h"
#include "sph/scheme_options.h"
#include "sph/surface_samples.h"

namespace floatsph {

template <int Dim>
class ForceModel {
 public:
  virtual ~ForceModel() = default;
  // Computes pressures (equation of state and boundary treatment), then the
  // accelerations and density rates of every particle, the fluid force on
  // every body-shell particle and the fluid pressure extrapolated to every
  // surface sample (sph/wall_pressure.h), all from the same state. `grid`
  // must be built on ps.position with the kernel support as radius; the
  // pairs come from `list`, which must not be stale for ps.position.
  virtual void compute(ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid,
                       const NeighborList<Dim>& list, const SurfaceSamples<Dim>& samples,
                       Derivatives<Dim>& out) = 0;
  // With a list built here, without a skin.
  void compute(ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid,
               const SurfaceSamples<Dim>& samples, Derivatives<Dim>& out) {
    NeighborList<Dim> list;
    list.build(ps.position, ps.kind, grid.radius(), 0.0);
    compute(ps, grid, list, samples, out);
  }
  // Without surface samples.
  void compute(ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid, Derivatives<Dim>& out) {
    compute(ps, grid, SurfaceSamples<Dim>{}, out);
  }
  // Whether compute() reads `grid` (the Adami wall pressures, the SPS
  // stresses, the surface samples' pressures): when not, the solver builds no
  // grid for it.
  virtual bool uses_grid(const SurfaceSamples<Dim>& samples) const = 0;
  // True when the pair loop reads the neighbour list's row ranges (so the
  // solver keeps the particles in the list's cell order; NeighborList).
  virtual bool uses_row_ranges() const { return false; }
  virtual const char* description() const = 0;
  // The kernel and viscosity model this instantiation was built for.
  virtual KernelType kernel() const = 0;
  virtual ViscosityType viscosity() const = 0;
  // The arithmetic type of its pair loop.
  virtual Precision precision() const = 0;
  // The largest stable time step the viscosity model allows (+infinity when
  // it sets none).
  virtual Real viscous_dt_limit() const = 0;
};

template <int Dim>
std::unique_ptr<ForceModel<Dim>> make_force_model(const SchemeOptions<Dim>& options);

}  // namespace floatsph
