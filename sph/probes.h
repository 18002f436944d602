// Measurements taken from the particles at the probe interval.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sph/kernels.h"
#include "sph/neighbor_grid.h"
#include "sph/particle_set.h"
#include "sph/probe_kind.h"

namespace floatsph {

template <int Dim>
class Probe {
 public:
  explicit Probe(std::string name) : name_(std::move(name)) {}
  virtual ~Probe() = default;
  const std::string& name() const { return name_; }
  // `grid` is built on ps.position with radius 2h.
  virtual Real measure(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid) const = 0;

 private:
  std::string name_;
};

template <int Dim>
struct ProbeSpec {
  std::string name;
  ProbeKind kind = ProbeKind::Pressure;
  Vec<Dim> at = Vec<Dim>::Zero();  // pressure: the point; elevation: the line's horizontal
                                   // position (vertical component ignored)
  int axis = 0;                    // front: coordinate axis
  Real direction = 1.0;            // front: +1 largest coordinate, -1 smallest
  Real line_lo = 0.0, line_hi = 1.0;  // elevation: vertical extent scanned
};

// h: smoothing length; dp: particle spacing; kernel: the scene's, made by with_kernel
// (sph/kernel_dispatch.h; throws for a value outside the enum).
template <int Dim>
std::unique_ptr<Probe<Dim>> make_probe(const ProbeSpec<Dim>& spec, KernelType kernel, Real h,
                                       Real dp);

}  // namespace floatsph
