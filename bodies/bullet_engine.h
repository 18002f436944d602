// BodyEngine on Bullet's btDiscreteDynamicsWorld, with the settings measured
// in shared/design/BULLET.md (double precision, no motion states, no
// sleeping, full contact manifolds, split-impulse penetration recovery, no
// speculative contacts, small margins, explicit inertia). One world, driven
// from one thread.
#pragma once

#include <memory>

#include "bodies/body_engine.h"

namespace floatsph {

class BulletEngine : public BodyEngine {
 public:
  explicit BulletEngine(EngineOptions options = {});
  ~BulletEngine() override;
  BulletEngine(const BulletEngine&) = delete;
  BulletEngine& operator=(const BulletEngine&) = delete;

  int add_body(const BodyDescription& body) override;
  int add_mooring(const MooringLine& line) override;
  // body_a must be free; body_b may be any other body (or -1, the ground).
  int add_hinge(const HingeDescription& hinge) override;
  void add_static_box(const Vec3& min, const Vec3& max, const ContactParams& contact) override;
  void set_gravity(const Vec3& g) override;
  void set_fluid_wrench(int body, const Vec3& force, const Vec3& moment_about_com) override;
  void set_added_inertia(int body, Real mass, const Vec3& principal_moments) override;
  void advance(Real dt) override;
  BodyState state(int body) const override;
  MooringState mooring_state(int line) const override;
  Real time() const override;
  int body_count() const override;
  int mooring_count() const override;
  void save_state(BinaryWriter& out) const override;
  void restore_state(BinaryReader& in) override;

  // Current angle of a hinge's spring (see HingeDescription).
  Real hinge_angle(int hinge) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace floatsph
