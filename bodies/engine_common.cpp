#include "bodies/engine_common.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace floatsph {

Substeps plan_substeps(Real dt, Real max_substep) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("advance: dt must be positive");
  Substeps s;
  // The small allowance keeps dt = n * max_substep (up to rounding) at n steps.
  s.count = std::max(1, static_cast<int>(std::ceil(dt / max_substep * (1.0 - 1e-12))));
  s.length = dt / s.count;
  return s;
}

MooringState evaluate_mooring_state(const MooringLine& line, const BodyDescription& body,
                                    const BodyState& state) {
  const Vec3 arm = state.orientation * (line.fairlead - body.center_of_mass);
  const MooringForce mf = mooring_force(line, state.position + arm,
                                        state.linear_velocity + state.angular_velocity.cross(arm));
  MooringState out;
  out.tension = mf.tension;
  out.stretch = mf.stretch;
  out.force = mf.force;
  return out;
}

}  // namespace floatsph
