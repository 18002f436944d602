#include "bodies/analytic_engine.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "bodies/engine_common.h"
#include "bodies/prescribed_state.h"

namespace floatsph {

AnalyticEngine::AnalyticEngine(EngineOptions options) : options_(options) {
  if (!(options_.max_substep > 0)) throw std::invalid_argument("max_substep must be positive");
}

int AnalyticEngine::add_body(const BodyDescription& description) {
  validate_body_description(description);
  Body b;
  b.description = description;
  b.description.orientation.normalize();
  if (description.shape.is_2d())
    b.description.orientation = planar_orientation(description.orientation);
  b.frame = body_frame(b.description);
  b.properties.mass = description.mass;
  b.properties.moments = b.frame.axes.moments;
  b.properties.linear_factor = description.linear_factor;
  b.properties.angular_factor = description.angular_factor;
  b.sim.position = description.position;
  b.sim.orientation = b.frame.principal_orientation(b.description.orientation);
  if (description.motion == MotionKind::Free) {
    b.sim.linear_velocity =
        description.initial_linear_velocity.cwiseProduct(description.linear_factor);
    b.sim.angular_velocity =
        description.initial_angular_velocity.cwiseProduct(description.angular_factor);
  }
  bodies_.push_back(std::move(b));
  return static_cast<int>(bodies_.size()) - 1;
}

int AnalyticEngine::add_mooring(const MooringLine& line) {
  const Body& b = body_at(line.body);
  validate_mooring_line(line);
  check_lumped_coupling(line, b.description, options_.max_substep);
  return moorings_.add(line,
                       body_point_motion(line.fairlead, b.description, state(line.body)).position);
}

int AnalyticEngine::add_hinge(const HingeDescription&) {
  throw std::logic_error("AnalyticEngine: hinges are not supported (use BulletEngine)");
}

void AnalyticEngine::set_fluid_wrench(int body, const Vec3& force, const Vec3& moment) {
  body_at(body);
  bodies_[static_cast<std::size_t>(body)].fluid_force = force;
  bodies_[static_cast<std::size_t>(body)].fluid_moment = moment;
}

void AnalyticEngine::set_added_inertia(int body, Real mass, const Vec3& principal_moments) {
  body_at(body);
  Body& b = bodies_[static_cast<std::size_t>(body)];
  b.properties.mass = b.description.mass + mass;
  b.properties.moments = b.frame.axes.moments + principal_moments;
}

const AnalyticEngine::Body& AnalyticEngine::body_at(int index) const {
  if (index < 0 || index >= body_count()) {
    throw std::out_of_range("no body with index " + std::to_string(index));
  }
  return bodies_[static_cast<std::size_t>(index)];
}

void AnalyticEngine::substep(Real t, Real h) {
  std::vector<Vec3> force(bodies_.size()), torque(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    force[i] = b.description.mass * gravity_ + b.fluid_force;  // own mass: not the added
    torque[i] = b.fluid_moment;
  }
  for (int m = 0; m < moorings_.size(); ++m) {
    const MooringLine& line = moorings_.line(m);
    const std::size_t i = static_cast<std::size_t>(line.body);
    const Body& b = bodies_[i];
    if (b.description.motion != MotionKind::Free) {
      // A lumped line on a fixed or prescribed body still moves.
      const PointMotion f =
          body_point_motion(line.fairlead, b.description, *kinematic_state(b.description, t));
      moorings_.step(m, f.position, f.velocity, h);
      continue;
    }
    const Vec3 arm = b.sim.orientation * b.frame.to_principal(line.fairlead);
    const Vec3 pull = moorings_.step(m, b.sim.position + arm,
                                     b.sim.linear_velocity + b.sim.angular_velocity.cross(arm), h);
    force[i] += pull;
    torque[i] += arm.cross(pull.cwiseProduct(b.properties.linear_factor));
  }
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    Body& b = bodies_[i];
    if (b.description.motion != MotionKind::Free) continue;
    rigid_body_step(b.sim, b.properties, force[i], torque[i], h);
  }
}

void AnalyticEngine::advance(Real dt) {
  const Substeps steps = plan_substeps(dt, options_.max_substep);
  std::vector<Vec3> v0(bodies_.size()), w0(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    v0[i] = bodies_[i].sim.linear_velocity;
    w0[i] = bodies_[i].sim.angular_velocity;
  }
  for (int k = 0; k < steps.count; ++k) substep(time_ + k * steps.length, steps.length);
  time_ += dt;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    Body& b = bodies_[i];
    b.linear_acceleration = (b.sim.linear_velocity - v0[i]) / dt;
    b.angular_acceleration = (b.sim.angular_velocity - w0[i]) / dt;
  }
}

BodyState AnalyticEngine::state(int index) const {
  const Body& b = body_at(index);
  if (auto k = kinematic_state(b.description, time_)) return *k;
  BodyState s;
  s.position = b.sim.position;
  s.orientation = b.frame.shape_orientation(b.sim.orientation);
  s.linear_velocity = b.sim.linear_velocity;
  s.angular_velocity = b.sim.angular_velocity;
  s.linear_acceleration = b.linear_acceleration;
  s.angular_acceleration = b.angular_acceleration;
  return s;
}

MooringState AnalyticEngine::mooring_state(int line_index) const {
  if (line_index < 0 || line_index >= mooring_count()) {
    throw std::out_of_range("no mooring with index " + std::to_string(line_index));
  }
  const MooringLine& line = moorings_.line(line_index);
  const PointMotion f =
      body_point_motion(line.fairlead, body_at(line.body).description, state(line.body));
  return moorings_.state(line_index, f.position, f.velocity);
}

}  // namespace floatsph
