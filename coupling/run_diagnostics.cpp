#include "coupling/run_diagnostics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace floatsph {

namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();

template <int Dim>
nlohmann::ordered_json point_json(const Vec<Dim>& p) {
  const Vec3 w = to_world3<Dim>(p);
  return nlohmann::ordered_json::array({w[0], w[1], w[2]});
}

}  // namespace

template <int Dim>
RunDiagnostics<Dim>::RunDiagnostics(Real rho0, Real dp, const Vec<Dim>& gravity,
                                    const Vec<Dim>& tank_lo, const Vec<Dim>& tank_hi, bool open_top)
    : rho0_(rho0), dp_(dp), g_(gravity), lo_(tank_lo), hi_(tank_hi), open_top_(open_top) {
  wall_gap_.value = kInf;
  body_gap_.value = kInf;
}

template <int Dim>
void RunDiagnostics<Dim>::observe(Real t, const ParticleSet<Dim>& ps) {
  Real mass = 0, energy = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    const Vec<Dim>& x = ps.position[i];
    const Vec<Dim>& v = ps.velocity[i];
    const Real rho = ps.density[i];
    if (!x.allFinite() || !v.allFinite() || !std::isfinite(rho)) continue;
    mass += ps.mass[i];
    // Kinetic plus potential energy, the potential from the tank floor.
    energy += ps.mass[i] * (0.5 * v.squaredNorm() - g_.dot(x - lo_));
    const Real dev = std::abs(rho / rho0_ - 1.0);
    if (!density_.seen || dev > density_.value) density_ = Extreme{dev, t, x, ps.id[i], true};
  }
  if (!started_) {
    started_ = true;
    t0_ = t;
    mass0_ = mass;
    energy0_ = energy_min_ = energy_max_ = energy;
  }
  t_last_ = t;
  mass_ = mass;
  energy_ = energy;
  energy_min_ = std::min(energy_min_, energy);
  energy_max_ = std::max(energy_max_, energy);
}

template <int Dim>
std::vector<char> RunDiagnostics<Dim>::outer_layer(const ParticleSet<Dim>& ps,
                                                   const NeighborGrid<Dim>& grid, Real dp) {
  std::vector<char> outer(ps.index_of_id.size(), 0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Body) continue;
    const Vec<Dim>& n = ps.boundary_normal[i];
    if (n.squaredNorm() == 0.0) continue;  // no normal to side with
    bool covered = false;
    grid.for_each_neighbor(static_cast<int>(i), ps.position, [&](int j, const Vec<Dim>& r, Real) {
      if (ps.kind[j] != ParticleKind::Body || ps.body[j] != ps.body[i]) return;
      const Real along = -r.dot(n);  // r = x_i - x_j
      if (along > 0.5 * dp && (-r - along * n).norm() < 0.75 * dp) covered = true;
    });
    outer[ps.id[i]] = !covered;
  }
  return outer;
}

template <int Dim>
void RunDiagnostics<Dim>::plane_distances(const Vec<Dim>& p, int skip_body,
                                          const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid,
                                          const std::vector<char>& outer, Real dp,
                                          std::vector<Real>& d, std::vector<char>& under) {
  std::fill(d.begin(), d.end(), -kInf);
  std::fill(under.begin(), under.end(), 0);
  grid.for_each_near_point(p, ps.position, [&](int j, const Vec<Dim>& r, Real) {
    if (ps.kind[j] != ParticleKind::Body || ps.body[j] == skip_body) return;
    if (static_cast<std::size_t>(ps.id[j]) >= outer.size() || !outer[ps.id[j]]) return;
    const std::size_t b = static_cast<std::size_t>(ps.body[j]);
    if (b >= d.size()) d.resize(b + 1, -kInf), under.resize(b + 1, 0);
    const Vec<Dim>& n = ps.boundary_normal[j];
    const Real along = r.dot(n);  // r = p - x_j
    d[b] = std::max(d[b], along);
    if ((r - along * n).norm() <= dp) under[b] = 1;
  });
}

template <int Dim>
Real RunDiagnostics<Dim>::counted_depth(const BodyOutline& o, Real dp) {
  return std::min(0.5 * dp, 0.5 * o.inner_depth);
}

template <int Dim>
int RunDiagnostics<Dim>::fluid_inside_bodies(const ParticleSet<Dim>& ps,
                                             const std::vector<BodyOutline>& outlines, Real dp,
                                             Deepest* deepest) {
  int inside = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid || !ps.position[i].allFinite()) continue;
    const Vec3 w = to_world3<Dim>(ps.position[i]);
    Real depth = -std::numeric_limits<Real>::infinity();
    bool in = false;
    for (const BodyOutline& o : outlines) {
      if ((w - o.center).squaredNorm() > o.reach * o.reach) continue;
      const Real d = -o.signed_distance(w);
      depth = std::max(depth, d);
      in = in || d > counted_depth(o, dp);
    }
    inside += in;
    if (deepest && depth > deepest->depth) *deepest = Deepest{depth, static_cast<int>(i)};
  }
  return inside;
}

template <int Dim>
Real RunDiagnostics<Dim>::body_body_gap(const ParticleSet<Dim>& ps, const NeighborGrid<Dim>& grid,
                                        const std::vector<char>& outer, Real dp) {
  Real gap = kInf;
  std::vector<Real> d;
  std::vector<char> under;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Body || !ps.position[i].allFinite()) continue;
    if (static_cast<std::size_t>(ps.id[i]) >= outer.size() || !outer[ps.id[i]]) continue;
    plane_distances(ps.position[i], ps.body[i], ps, grid, outer, dp, d, under);
    for (std::size_t b = 0; b < d.size(); ++b)
      if (d[b] > -kInf && (d[b] >= 0.0 || under[b])) gap = std::min(gap, d[b]);
  }
  return gap;
}

template <int Dim>
Real RunDiagnostics<Dim>::body_wall_gap(const ParticleSet<Dim>& ps) const {
  constexpr int up = Dim - 1;
  Real gap = kInf;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Body || !ps.position[i].allFinite()) continue;
    const Vec<Dim>& x = ps.position[i];
    for (int d = 0; d < Dim; ++d) {
      gap = std::min(gap, x[d] - lo_[d]);
      if (d != up || !open_top_) gap = std::min(gap, hi_[d] - x[d]);
    }
  }
  return gap;
}

template <int Dim>
void RunDiagnostics<Dim>::observe_bodies(Real t, const ParticleSet<Dim>& ps,
                                         const NeighborGrid<Dim>& grid,
                                         const std::vector<BodyOutline>& outlines) {
  if (ps.count(ParticleKind::Body) == 0) return;
  if (outer_.empty()) outer_ = outer_layer(ps, grid, dp_);
  Deepest deep;
  inside_end_ = fluid_inside_bodies(ps, outlines, dp_, &deep);
  if (deep.index >= 0 && (!deepest_.seen || deep.depth / dp_ > deepest_.value))
    deepest_ = Extreme{deep.depth / dp_, t, ps.position[deep.index], ps.id[deep.index], true};
  if (!inside_max_.seen || inside_end_ > inside_max_.value)
    inside_max_ = Extreme{static_cast<Real>(inside_end_), t, Vec<Dim>::Zero(), -1, true};
  const Real wall = body_wall_gap(ps);
  if (wall < wall_gap_.value) wall_gap_ = Extreme{wall, t, Vec<Dim>::Zero(), -1, true};
  const Real body = body_body_gap(ps, grid, outer_, dp_);
  if (body < body_gap_.value) body_gap_ = Extreme{body, t, Vec<Dim>::Zero(), -1, true};
}

template <int Dim>
void RunDiagnostics<Dim>::observe_exclusion(Real t, const ExclusionResult& r,
                                            const ParticleSet<Dim>& ps) {
  if (r.moved == 0) return;
  excluded_moves_ += r.moved;
  ++excluded_steps_;
  if (!excluded_deepest_.seen || r.deepest / dp_ > excluded_deepest_.value)
    excluded_deepest_ =
        Extreme{r.deepest / dp_, t, from_world3<Dim>(r.where), ps.id[r.particle], true};
}

template <int Dim>
nlohmann::ordered_json RunDiagnostics<Dim>::to_json() const {
  nlohmann::ordered_json j;
  j["since"] = t0_;
  j["until"] = t_last_;
  j["max_density_deviation"] = {{"value", density_.value},
                                {"t", density_.t},
                                {"at", point_json<Dim>(density_.where)},
                                {"particle", density_.id}};
  j["fluid_mass"] = {{"start", mass0_},
                     {"end", mass_},
                     {"relative_change", mass0_ > 0 ? (mass_ - mass0_) / mass0_ : 0.0}};
  j["fluid_energy"] = {
      {"start", energy0_}, {"end", energy_}, {"min", energy_min_}, {"max", energy_max_}};
  auto gap = [](const Extreme& e) {
    return e.seen ? nlohmann::ordered_json{{"value", e.value}, {"t", e.t}}
                  : nlohmann::ordered_json(nullptr);
  };
  j["fluid_inside_bodies"] = {
      {"end", inside_end_}, {"max", static_cast<int>(inside_max_.value)}, {"t_max", inside_max_.t}};
  if (deepest_.seen)
    j["fluid_inside_bodies"]["deepest"] = {{"depth_dp", deepest_.value},
                                           {"t", deepest_.t},
                                           {"at", point_json<Dim>(deepest_.where)},
                                           {"particle", deepest_.id}};
  j["fluid_excluded"] = {{"moves", excluded_moves_}, {"steps", excluded_steps_}};
  if (excluded_deepest_.seen)
    j["fluid_excluded"]["deepest"] = {{"depth_dp", excluded_deepest_.value},
                                      {"t", excluded_deepest_.t},
                                      {"at", point_json<Dim>(excluded_deepest_.where)},
                                      {"particle", excluded_deepest_.id}};
  j["min_body_wall_gap"] = gap(wall_gap_);
  j["min_body_body_gap"] = gap(body_gap_);
  return j;
}

template class RunDiagnostics<2>;
template class RunDiagnostics<3>;

}  // namespace floatsph
