#include "coupling/rigid_body_coupling.h"

#include <omp.h>

#include <Eigen/Geometry>
#include <cmath>

#include "sph/kernel_dispatch.h"
#include "sph/neighbor_grid.h"

namespace floatsph {

template <int Dim>
RigidBodyCoupling<Dim>::RigidBodyCoupling(std::unique_ptr<BodyEngine> engine,
                                          std::vector<std::string> body_names,
                                          std::vector<std::string> mooring_names,
                                          std::vector<int> mooring_bodies,
                                          std::vector<BodyShell> shells, CouplingSettings settings)
    : engine_(std::move(engine)),
      names_(std::move(body_names)),
      mooring_names_(std::move(mooring_names)),
      mooring_bodies_(std::move(mooring_bodies)),
      shells_(std::move(shells)),
      settings_(settings) {
  settings_.interval_steps = std::max(1, settings_.interval_steps);
  settings_.body_substeps = std::max(1, settings_.body_substeps);
  const int n = body_count();
  start_.resize(n);
  for (int b = 0; b < n; ++b) start_[b] = engine_->state(b);
  accumulated_.assign(n, Wrench{});
  last_.assign(n, Wrench{});
  last_pairwise_.assign(n, Wrench{});
  last_pressure_.assign(n, Wrench{});
}

template <int Dim>
RigidPose RigidBodyCoupling<Dim>::pose_at(int b, Real t) const {
  // Constant accelerations from the state at the interval's start: exact
  // for fixed bodies and for prescribed ones at the interval ends, second
  // order in tau for free bodies (their new state replaces it at the end).
  const BodyState& s = start_[b];
  const Real tau = t - interval_start_;
  RigidPose p;
  const Vec3 turn = tau * s.angular_velocity + (0.5 * tau * tau) * s.angular_acceleration;
  const Real angle = turn.norm();
  Eigen::Quaterniond R = s.orientation;
  if (angle != 0.0) R = Eigen::Quaterniond(Eigen::AngleAxisd(angle, turn / angle)) * R;
  p.rotation = R.normalized().toRotationMatrix();
  p.center = s.position + tau * s.linear_velocity + (0.5 * tau * tau) * s.linear_acceleration;
  p.velocity = s.linear_velocity + tau * s.linear_acceleration;
  p.angular_velocity = s.angular_velocity + tau * s.angular_acceleration;
  p.acceleration = s.linear_acceleration;
  p.angular_acceleration = s.angular_acceleration;
  return p;
}

template <int Dim>
void RigidBodyCoupling<Dim>::place_shells(Real t, ParticleSet<Dim>& ps) {
  const double t0 = omp_get_wtime();
  for (int b = 0; b < body_count(); ++b) {
    const RigidPose p = pose_at(b, t);
    const Vec3& w = p.angular_velocity;
    const BodyShell& sh = shells_[b];
    const int m = static_cast<int>(sh.ids.size());
#pragma omp parallel for schedule(static) if (m > 4096)
    for (int k = 0; k < m; ++k) {
      const int i = ps.index_of_id[sh.ids[k]];
      const Vec3 r = p.rotation * sh.local[k];
      ps.position[i] = from_world3<Dim>(p.center + r);
      ps.velocity[i] = from_world3<Dim>(p.velocity + w.cross(r));
      ps.boundary_acceleration[i] = from_world3<Dim>(
          p.acceleration + p.angular_acceleration.cross(r) + w.cross(w.cross(r)));
      ps.boundary_normal[i] = from_world3<Dim>(p.rotation * sh.normal[k]);
    }
  }
  seconds_ += omp_get_wtime() - t0;
}

namespace {

template <int Dim, class Kernel>
void sample_surface_pressures(const ParticleSet<Dim>& ps, const BodyShell& sh, const RigidPose& pose,
                              const Vec3& gravity, const Kernel& kernel, Real radius,
                              std::vector<Real>& out) {
  const std::size_t n = sh.surface_point.size();
  out.assign(n, 0.0);
  if (n == 0) return;
  // Surface points in the world, and the fluid near them.
  std::vector<Vec<Dim>> xs(n);
  Vec<Dim> lo = Vec<Dim>::Constant(1e300), hi = Vec<Dim>::Constant(-1e300);
  for (std::size_t k = 0; k < n; ++k) {
    xs[k] = from_world3<Dim>(pose.center + pose.rotation * sh.surface_point[k]);
    lo = lo.cwiseMin(xs[k]), hi = hi.cwiseMax(xs[k]);
  }
  lo.array() -= radius, hi.array() += radius;
  std::vector<int> fluid;
  std::vector<Vec<Dim>> xf;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    const Vec<Dim>& x = ps.position[i];
    if ((x.array() < lo.array()).any() || (x.array() > hi.array()).any()) continue;
    fluid.push_back(static_cast<int>(i));
    xf.push_back(x);
  }
  if (fluid.empty()) return;
  NeighborGrid<Dim> grid(radius);
  grid.build(xf);
  const Vec3& w = pose.angular_velocity;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 r = pose.rotation * sh.surface_point[k];
    const Vec<Dim> ga = from_world3<Dim>(
        gravity - (pose.acceleration + pose.angular_acceleration.cross(r) + w.cross(w.cross(r))));
    Real sum_w = 0.0, sum_p = 0.0;
    grid.for_each_near_point(xs[k], xf, [&](int j, const Vec<Dim>& rsf, Real r2) {
      const int f = fluid[j];
      const Real W = kernel.W(std::sqrt(r2));
      sum_w += W;
      sum_p += (ps.pressure[f] + ps.density[f] * ga.dot(rsf)) * W;
    });
    out[k] = sum_w > 0.0 ? sum_p / sum_w : 0.0;
  }
}

}  // namespace

template <int Dim>
std::vector<Real> RigidBodyCoupling<Dim>::surface_pressures(const ParticleSet<Dim>& ps, int b,
                                                            Real t_eval) const {
  std::vector<Real> p;
  const RigidPose pose = pose_at(b, t_eval);
  const Real radius = 2.0 * settings_.h;
  with_kernel<Dim>(settings_.kernel, settings_.h, [&](const auto& kernel) {
    sample_surface_pressures(ps, shells_[b], pose, settings_.gravity, kernel, radius, p);
  });
  return p;
}

template <int Dim>
std::vector<Wrench> RigidBodyCoupling<Dim>::fluid_wrenches(const ParticleSet<Dim>& ps,
                                                           const Derivatives<Dim>& d,
                                                           WrenchMethod method,
                                                           Real t_eval) const {
  std::vector<Wrench> out(body_count());
  for (int b = 0; b < body_count(); ++b) {
    const BodyShell& sh = shells_[b];
    const RigidPose pose = pose_at(b, t_eval);
    const Mat3& Rm = pose.rotation;
    Wrench wr;
    if (method == WrenchMethod::Pairwise) {
      // On the shell particles, where the pair forces act.
      for (std::size_t k = 0; k < sh.ids.size(); ++k) {
        const Vec3 f = to_world3<Dim>(d.boundary_force[ps.index_of_id[sh.ids[k]]]);
        wr.force += f;
        wr.moment += (Rm * sh.local[k]).cross(f);
      }
    } else {
      // Seed paper eq. 3: the fluid pushes along -n_outward, N_j the exact
      // geometric normal, a_j the element's share, at the surface point.
      const std::vector<Real> p = surface_pressures(ps, b, t_eval);
      for (std::size_t k = 0; k < p.size(); ++k) {
        const Vec3 f = -(p[k] * sh.surface_area[k]) * (Rm * sh.surface_normal[k]);
        wr.force += f;
        wr.moment += (Rm * sh.surface_point[k]).cross(f);
      }
    }
    out[b] = wr;
  }
  return out;
}

template <int Dim>
void RigidBodyCoupling<Dim>::after_fluid_step(Real t, Real dt, const ParticleSet<Dim>& ps,
                                              const Derivatives<Dim>& d) {
  const double t0 = omp_get_wtime();
  // Both integrators evaluate their last forces at the half step, and update
  // the fluid velocities with those: the shells stood at t - dt/2.
  const Real t_eval = t - 0.5 * dt;
  const bool pairwise = settings_.method == WrenchMethod::Pairwise;
  if (pairwise || settings_.reduce_both)
    last_pairwise_ = fluid_wrenches(ps, d, WrenchMethod::Pairwise, t_eval);
  if (!pairwise || settings_.reduce_both)
    last_pressure_ = fluid_wrenches(ps, d, WrenchMethod::PressureIntegration, t_eval);
  last_ = pairwise ? last_pairwise_ : last_pressure_;
  for (int b = 0; b < body_count(); ++b) {
    accumulated_[b].force += dt * last_[b].force;
    accumulated_[b].moment += dt * last_[b].moment;
  }
  accumulated_dt_ += dt;
  if (++steps_in_interval_ >= settings_.interval_steps) {
    for (int b = 0; b < body_count(); ++b)
      engine_->set_fluid_wrench(b, accumulated_[b].force / accumulated_dt_,
                                accumulated_[b].moment / accumulated_dt_);
    const int n = settings_.body_substeps;
    for (int k = 0; k < n; ++k) engine_->advance(accumulated_dt_ / n);
    for (int b = 0; b < body_count(); ++b) {
      start_[b] = engine_->state(b);
      accumulated_[b] = Wrench{};
    }
    interval_start_ = t;
    accumulated_dt_ = 0.0;
    steps_in_interval_ = 0;
  }
  seconds_ += omp_get_wtime() - t0;
}

template <int Dim>
void RigidBodyCoupling<Dim>::record(Real t, CsvSeries& bodies, CsvSeries& moorings) const {
  for (int b = 0; b < body_count(); ++b) {
    // Mid-interval rows use the same extrapolation that places the shells
    // (at an interval's end it is the engine's state itself).
    const RigidPose p = pose_at(b, t);
    Eigen::Quaterniond q = start_[b].orientation;
    if (t != interval_start_) {
      q = Eigen::Quaterniond(p.rotation).normalized();
      if (q.dot(start_[b].orientation) < 0.0) q.coeffs() = -q.coeffs();  // same hemisphere
    }
    const Wrench& w = last_[b];
    bodies.add_row({t, names_[b], p.center[0], p.center[1], p.center[2], q.w(), q.x(), q.y(),
                    q.z(), p.velocity[0], p.velocity[1], p.velocity[2], p.angular_velocity[0],
                    p.angular_velocity[1], p.angular_velocity[2], w.force[0], w.force[1],
                    w.force[2], w.moment[0], w.moment[1], w.moment[2]});
  }
  for (int m = 0; m < mooring_count(); ++m) {
    const MooringState s = engine_->mooring_state(m);
    moorings.add_row({t, mooring_names_[m], names_[mooring_bodies_[m]], s.tension, s.stretch,
                      s.force[0], s.force[1], s.force[2]});
  }
}

template class RigidBodyCoupling<2>;
template class RigidBodyCoupling<3>;

}  // namespace floatsph
