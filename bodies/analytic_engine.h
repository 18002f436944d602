// Free rigid bodies by Newton-Euler, no contacts and no joints: a second
// BodyEngine that keeps the interface honest and unit tests fast. It steps
// like Bullet (rigid_body_step.h), so the two agree closely.
#pragma once

#include <vector>

#include "bodies/body_engine.h"
#include "bodies/body_frame.h"
#include "bodies/mooring_set.h"
#include "bodies/rigid_body_step.h"

namespace floatsph {

class AnalyticEngine : public BodyEngine {
 public:
  explicit AnalyticEngine(EngineOptions options = {});

  int add_body(const BodyDescription& body) override;
  int add_mooring(const MooringLine& line) override;
  // Throws std::logic_error: hinges need BulletEngine.
  int add_hinge(const HingeDescription& hinge) override;
  void set_gravity(const Vec3& g) override { gravity_ = g; }
  void set_fluid_wrench(int body, const Vec3& force, const Vec3& moment_about_com) override;
  void set_added_inertia(int body, Real mass, const Vec3& principal_moments) override;
  void advance(Real dt) override;
  BodyState state(int body) const override;
  MooringState mooring_state(int line) const override;
  Real time() const override { return time_; }
  int body_count() const override { return static_cast<int>(bodies_.size()); }
  int mooring_count() const override { return moorings_.size(); }
  void save_state(BinaryWriter& out) const override;
  void restore_state(BinaryReader& in) override;

 private:
  struct Body {
    BodyDescription description;
    BodyFrame frame;
    RigidBodyProperties properties;
    RigidBodyState sim;  // principal frame (free bodies)
    Vec3 fluid_force = Vec3::Zero();
    Vec3 fluid_moment = Vec3::Zero();
    Vec3 linear_acceleration = Vec3::Zero();
    Vec3 angular_acceleration = Vec3::Zero();
  };

  const Body& body_at(int index) const;
  // One step of length h from time t.
  void substep(Real t, Real h);

  EngineOptions options_;
  std::vector<Body> bodies_;
  MooringSet moorings_;
  Vec3 gravity_ = Vec3::Zero();
  Real time_ = 0;
};

}  // namespace floatsph
