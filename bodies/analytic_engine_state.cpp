// AnalyticEngine's checkpoint (BodyEngine::save_state / restore_state).
#include "bodies/analytic_engine.h"

namespace floatsph {

void AnalyticEngine::save_state(BinaryWriter& out) const {
  out.put(time_);
  out.put<std::uint64_t>(bodies_.size());
  for (const Body& b : bodies_) {
    out.put(b.sim.position);
    out.put(b.sim.orientation);
    out.put(b.sim.linear_velocity);
    out.put(b.sim.angular_velocity);
    out.put(b.fluid_force);
    out.put(b.fluid_moment);
    out.put(b.linear_acceleration);
    out.put(b.angular_acceleration);
  }
}

void AnalyticEngine::restore_state(BinaryReader& in) {
  const Real time = in.get<Real>();
  if (in.get<std::uint64_t>() != bodies_.size())
    throw BinaryFormatError("the analytic engine holds another number of bodies");
  for (Body& b : bodies_) {
    in.get(b.sim.position);
    in.get(b.sim.orientation);
    in.get(b.sim.linear_velocity);
    in.get(b.sim.angular_velocity);
    in.get(b.fluid_force);
    in.get(b.fluid_moment);
    in.get(b.linear_acceleration);
    in.get(b.angular_acceleration);
  }
  time_ = time;
}

}  // namespace floatsph
