#include "coupling/fluid_exclusion.h"

#include <algorithm>
#include <cmath>

namespace floatsph {

Real exclusion_limit(const BodyOutline& o, Real dp) {
  return std::min(0.25 * dp, 0.25 * o.inner_depth);
}

namespace {

// The outline's outward normal at w: the gradient of the signed distance
// (central differences; exact shapes' distances are smooth away from the
// medial axis, where either side is a way out).
Vec3 outward_normal(const BodyOutline& o, const Vec3& w, bool planar) {
  const Real e = 1e-7 * std::max<Real>(o.reach, 1.0);
  Vec3 g = Vec3::Zero();
  for (int k = 0; k < 3; ++k) {
    if (planar && k == 1) continue;  // a 2D body's outline does not depend on y
    Vec3 d = Vec3::Zero();
    d[k] = e;
    g[k] = (o.signed_distance(w + d) - o.signed_distance(w - d)) / (2 * e);
  }
  const Real n = g.norm();
  return n > 0 ? Vec3(g / n) : Vec3::UnitZ();
}

}  // namespace

template <int Dim>
ExclusionResult exclude_fluid(ParticleSet<Dim>& ps, const std::vector<ExcludingBody>& bodies) {
  ExclusionResult r;
  r.impulse.assign(bodies.size(), Vec3::Zero());
  r.angular_impulse.assign(bodies.size(), Vec3::Zero());
  if (bodies.empty()) return r;
  const int n = static_cast<int>(ps.size());
  for (int i = 0; i < n; ++i) {
    if (ps.kind[i] != ParticleKind::Fluid || !ps.position[i].allFinite()) continue;
    Vec3 w = to_world3<Dim>(ps.position[i]);
    bool moved = false;
    Real deepest = 0;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const ExcludingBody& body = bodies[b];
      const BodyOutline& o = body.outline;
      if ((w - o.center).squaredNorm() > o.reach * o.reach) continue;
      Real sd = o.signed_distance(w);
      if (-sd <= body.limit) continue;
      deepest = std::max(deepest, -sd);
      // Onto the outline along its normal (a few passes where the distance
      // is not exactly linear along it, as near a corner).
      Vec3 nrm = Vec3::UnitZ();
      for (int pass = 0; pass < 4 && sd < 0; ++pass) {
        nrm = outward_normal(o, w, Dim == 2);
        w -= sd * nrm;
        sd = o.signed_distance(w);
      }
      // The velocity relative to the surface loses its inward normal part.
      const Vec3 r_c = w - o.center;
      const Vec3 v_body = body.velocity + body.angular_velocity.cross(r_c);
      const Vec3 v = to_world3<Dim>(ps.velocity[i]);
      const Real vn = (v - v_body).dot(nrm);
      if (vn < 0) {
        const Vec3 dv = -vn * nrm;
        ps.velocity[i] = from_world3<Dim>(v + dv);
        const Vec3 j = -ps.mass[i] * dv;  // what the body receives
        r.impulse[b] += j;
        r.angular_impulse[b] += r_c.cross(j);
      }
      moved = true;
    }
    if (!moved) continue;
    if (deepest > r.deepest) {
      r.deepest = deepest;
      r.particle = i;
      r.where = to_world3<Dim>(ps.position[i]);
    }
    ps.position[i] = from_world3<Dim>(w);
    ++r.moved;
  }
  return r;
}

template ExclusionResult exclude_fluid<2>(ParticleSet<2>&, const std::vector<ExcludingBody>&);
template ExclusionResult exclude_fluid<3>(ParticleSet<3>&, const std::vector<ExcludingBody>&);

}  // namespace floatsph
