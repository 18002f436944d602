#include "sph/probes.h"

#include <cmath>
#include <limits>

#include "sph/kernel_dispatch.h"

namespace floatsph {
namespace {

// Pressure at a point, kernel-interpolated over fluid particles and
// Shepard-normalised, so a point on or next to a wall is fine.
template <int Dim, class Kernel>
class PressureProbe final : public Probe<Dim> {
 public:
  PressureProbe(std::string name, Vec<Dim> at, Kernel k)
      : Probe<Dim>(std::move(name)), at_(at), kernel_(k) {}
  Real measure(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid) const override {
    Real num = 0.0, den = 0.0;
    grid.for_each_near_point(at_, ps.position, [&](int b, const Vec<Dim>&, Real r2) {
      if (ps.kind[b] != ParticleKind::Fluid) return;
      const Real w = kernel_.W(std::sqrt(r2)) * ps.mass[b] / ps.density[b];
      num += ps.pressure[b] * w;
      den += w;
    });
    return den > 0.0 ? num / den : 0.0;
  }

 private:
  Vec<Dim> at_;
  Kernel kernel_;
};

// Free-surface elevation along a vertical line: the highest point where the
// fluid's kernel-summed volume fraction sum_b V_b W reaches 1/2.
template <int Dim, class Kernel>
class ElevationProbe final : public Probe<Dim> {
 public:
  ElevationProbe(std::string name, Vec<Dim> at, Real lo, Real hi, Real dp, Kernel k)
      : Probe<Dim>(std::move(name)), at_(at), lo_(lo), hi_(hi), dz_(0.25 * dp), kernel_(k) {}
  Real measure(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid) const override {
    constexpr int up = vertical_axis<Dim>();
    Real prev_c = 0.0, prev_z = lo_, level = std::numeric_limits<Real>::quiet_NaN();
    bool first = true;
    for (Real z = lo_; z <= hi_ + 1e-12; z += dz_) {
      Vec<Dim> p = at_;
      p[up] = z;
      Real c = 0.0;
      grid.for_each_near_point(p, ps.position, [&](int b, const Vec<Dim>&, Real r2) {
        if (ps.kind[b] == ParticleKind::Fluid)
          c += kernel_.W(std::sqrt(r2)) * ps.mass[b] / ps.density[b];
      });
      if (!first && prev_c >= 0.5 && c < 0.5)
        level = prev_z + (prev_c - 0.5) / (prev_c - c) * (z - prev_z);
      first = false;
      prev_c = c;
      prev_z = z;
    }
    if (std::isnan(level)) return prev_c >= 0.5 ? hi_ : lo_;
    return level;
  }

 private:
  Vec<Dim> at_;
  Real lo_, hi_, dz_;
  Kernel kernel_;
};

template <int Dim>
class FrontProbe final : public Probe<Dim> {
 public:
  FrontProbe(std::string name, int axis, Real dir) : Probe<Dim>(std::move(name)), axis_(axis), dir_(dir) {}
  Real measure(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>&) const override {
    Real best = -std::numeric_limits<Real>::infinity();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == ParticleKind::Fluid) best = std::max(best, dir_ * ps.position[i][axis_]);
    return dir_ * best;
  }

 private:
  int axis_;
  Real dir_;
};

template <int Dim>
class KineticEnergyProbe final : public Probe<Dim> {
 public:
  using Probe<Dim>::Probe;
  Real measure(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>&) const override {
    Real e = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == ParticleKind::Fluid) e += 0.5 * ps.mass[i] * ps.velocity[i].squaredNorm();
    return e;
  }
};

template <int Dim>
class MassProbe final : public Probe<Dim> {
 public:
  using Probe<Dim>::Probe;
  Real measure(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>&) const override {
    Real m = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == ParticleKind::Fluid) m += ps.mass[i];
    return m;
  }
};

template <int Dim, class Kernel>
std::unique_ptr<Probe<Dim>> make_with_kernel(const ProbeSpec<Dim>& s, Kernel k, Real dp) {
  switch (s.kind) {
    case ProbeKind::Pressure:
      return std::make_unique<PressureProbe<Dim, Kernel>>(s.name, s.at, k);
    case ProbeKind::Elevation:
      return std::make_unique<ElevationProbe<Dim, Kernel>>(s.name, s.at, s.line_lo, s.line_hi, dp, k);
    case ProbeKind::Front:
      return std::make_unique<FrontProbe<Dim>>(s.name, s.axis, s.direction);
    case ProbeKind::KineticEnergy:
      return std::make_unique<KineticEnergyProbe<Dim>>(s.name);
    case ProbeKind::Mass:
      return std::make_unique<MassProbe<Dim>>(s.name);
  }
  throw std::invalid_argument("unknown probe kind " + std::to_string(static_cast<int>(s.kind)));
}

}  // namespace

template <int Dim>
std::unique_ptr<Probe<Dim>> make_probe(const ProbeSpec<Dim>& spec, KernelType kernel, Real h,
                                       Real dp) {
  return with_kernel<Dim>(kernel, h, [&](const auto& k) { return make_with_kernel(spec, k, dp); });
}

template std::unique_ptr<Probe<2>> make_probe<2>(const ProbeSpec<2>&, KernelType, Real, Real);
template std::unique_ptr<Probe<3>> make_probe<3>(const ProbeSpec<3>&, KernelType, Real, Real);

}  // namespace floatsph
