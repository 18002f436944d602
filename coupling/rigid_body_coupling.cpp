#include "coupling/rigid_body_coupling.h"

#include <omp.h>

#include <Eigen/Geometry>

namespace floatsph {

template <int Dim>
RigidBodyCoupling<Dim>::RigidBodyCoupling(std::unique_ptr<BodyEngine> engine,
                                          std::vector<std::string> body_names,
                                          std::vector<std::string> mooring_names,
                                          std::vector<int> mooring_bodies,
                                          std::vector<BodyShell> shells, WrenchMethod method,
                                          int interval_steps)
    : engine_(std::move(engine)),
      names_(std::move(body_names)),
      mooring_names_(std::move(mooring_names)),
      mooring_bodies_(std::move(mooring_bodies)),
      shells_(std::move(shells)),
      method_(method),
      interval_steps_(std::max(1, interval_steps)) {
  const int n = body_count();
  start_.resize(n);
  for (int b = 0; b < n; ++b) start_[b] = engine_->state(b);
  accumulated_.assign(n, Wrench{});
  last_.assign(n, Wrench{});
}

template <int Dim>
void RigidBodyCoupling<Dim>::place_shells(Real t, ParticleSet<Dim>& ps) {
  const double t0 = omp_get_wtime();
  const Real tau = t - interval_start_;
  for (int b = 0; b < body_count(); ++b) {
    const BodyState& s = start_[b];
    const Vec3& w = s.angular_velocity;
    const Real wn = w.norm();
    Eigen::Quaterniond R = s.orientation;
    if (wn * tau != 0.0) R = Eigen::Quaterniond(Eigen::AngleAxisd(wn * tau, w / wn)) * R;
    const Mat3 Rm = R.toRotationMatrix();
    const Vec3 c = s.position + tau * s.linear_velocity + (0.5 * tau * tau) * s.linear_acceleration;
    const Vec3 v = s.linear_velocity + tau * s.linear_acceleration;
    const BodyShell& sh = shells_[b];
    const int m = static_cast<int>(sh.ids.size());
#pragma omp parallel for schedule(static) if (m > 4096)
    for (int k = 0; k < m; ++k) {
      const int i = ps.index_of_id[sh.ids[k]];
      const Vec3 r = Rm * sh.local[k];
      ps.position[i] = from_world3<Dim>(c + r);
      ps.velocity[i] = from_world3<Dim>(v + w.cross(r));
      ps.boundary_acceleration[i] = from_world3<Dim>(
          s.linear_acceleration + s.angular_acceleration.cross(r) + w.cross(w.cross(r)));
      ps.boundary_normal[i] = from_world3<Dim>(Rm * sh.normal[k]);
    }
  }
  seconds_ += omp_get_wtime() - t0;
}

template <int Dim>
std::vector<Wrench> RigidBodyCoupling<Dim>::fluid_wrenches(const ParticleSet<Dim>& ps,
                                                           const Derivatives<Dim>& d) const {
  std::vector<Wrench> out(body_count());
  for (int b = 0; b < body_count(); ++b) {
    const BodyShell& sh = shells_[b];
    const Mat3 Rm = engine_->state(b).orientation.toRotationMatrix();
    Wrench w;
    for (std::size_t k = 0; k < sh.ids.size(); ++k) {
      const int i = ps.index_of_id[sh.ids[k]];
      Vec3 f;
      if (method_ == WrenchMethod::Pairwise) {
        f = to_world3<Dim>(d.boundary_force[i]);
      } else {
        // Seed paper eq. 3: F = sum_j p_j a_j N_j, the fluid pushing along -n_outward.
        if (sh.area[k] == 0.0) continue;
        f = -(ps.pressure[i] * sh.area[k]) * (Rm * sh.normal[k]);
      }
      w.force += f;
      w.moment += (Rm * sh.local[k]).cross(f);
    }
    out[b] = w;
  }
  return out;
}

template <int Dim>
void RigidBodyCoupling<Dim>::after_fluid_step(Real t, Real dt, const ParticleSet<Dim>& ps,
                                              const Derivatives<Dim>& d) {
  const double t0 = omp_get_wtime();
  last_ = fluid_wrenches(ps, d);
  for (int b = 0; b < body_count(); ++b) {
    accumulated_[b].force += dt * last_[b].force;
    accumulated_[b].moment += dt * last_[b].moment;
  }
  accumulated_dt_ += dt;
  if (++steps_in_interval_ >= interval_steps_) {
    for (int b = 0; b < body_count(); ++b)
      engine_->set_fluid_wrench(b, accumulated_[b].force / accumulated_dt_,
                                accumulated_[b].moment / accumulated_dt_);
    engine_->advance(accumulated_dt_);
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
    const BodyState s = engine_->state(b);
    const Real tau = t - interval_start_;
    // Mid-interval rows use the same extrapolation that places the shells.
    const Vec3 x = s.position + tau * s.linear_velocity;
    const Wrench& w = last_[b];
    bodies.add_row({t, names_[b], x[0], x[1], x[2], s.orientation.w(), s.orientation.x(),
                    s.orientation.y(), s.orientation.z(), s.linear_velocity[0],
                    s.linear_velocity[1], s.linear_velocity[2], s.angular_velocity[0],
                    s.angular_velocity[1], s.angular_velocity[2], w.force[0], w.force[1],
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
