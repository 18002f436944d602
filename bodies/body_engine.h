// The rigid-body side as the fluid sees it. Implementations: BulletEngine
// (contacts, hinges) and AnalyticEngine (free Newton-Euler, no contacts).
#pragma once

#include <Eigen/Geometry>

#include "bodies/body_description.h"
#include "bodies/contact_params.h"
#include "bodies/hinge_description.h"
#include "bodies/mooring_law.h"
#include "sph/io/binary_stream.h"
#include "sph/real.h"

namespace floatsph {

// Pose and twist of a body, world frame. position is the centre of mass;
// orientation turns shape coordinates into world directions. Accelerations
// are (v_new - v_old) / dt over the last advance (exact for prescribed bodies).
struct BodyState {
  Vec3 position = Vec3::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Vec3 linear_velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  Vec3 linear_acceleration = Vec3::Zero();
  Vec3 angular_acceleration = Vec3::Zero();
};

// Calls f(member) for every member of a BodyState (const or not), in one
// fixed order: a checkpoint writes and reads a state through this one list.
template <class State, class F>
void for_each_state_field(State& s, F&& f) {
  f(s.position);
  f(s.orientation);
  f(s.linear_velocity);
  f(s.angular_velocity);
  f(s.linear_acceleration);
  f(s.angular_acceleration);
}

// A mooring line evaluated at the current poses.
struct MooringState {
  Real tension = 0;           // N, positive pulls (a lumped line: |force|)
  Real stretch = 0;           // m (a lumped line: stretched minus unstretched length)
  Vec3 force = Vec3::Zero();  // on the body, world frame
  Real substep = 0;           // a lumped line's own time step, s; 0 for a spring law
  long long line_steps = 0;   // a lumped line's steps so far
};

struct EngineOptions {
  Real max_substep = 1e-4;     // s, longest internal step of advance()
  int solver_iterations = 10;  // Bullet constraint-solver iterations
};

class BodyEngine {
 public:
  virtual ~BodyEngine() = default;
  // Returns the body index 0, 1, 2, ... Throws std::invalid_argument for a
  // description that fails validate_body_description.
  virtual int add_body(const BodyDescription& body) = 0;
  virtual int add_mooring(const MooringLine& line) = 0;
  // Hinge to the ground or between two bodies; an engine without joints throws.
  virtual int add_hinge(const HingeDescription& hinge) = 0;
  // Tank walls and floor for collisions (world box min..max). In 2D give a y
  // range that covers [-0.5, 0.5]. An engine without contacts ignores them.
  virtual void add_static_box(const Vec3& min, const Vec3& max, const ContactParams& contact) {}
  // The engine applies m g to free bodies itself; the fluid side hands over
  // only the fluid wrench.
  virtual void set_gravity(const Vec3& g) = 0;
  // Fluid force and moment about the centre of mass, world frame; held until
  // changed.
  virtual void set_fluid_wrench(int body, const Vec3& force, const Vec3& moment_about_com) = 0;
  // Mass and principal moments (the body's own principal axes) added to a
  // free body's inertia in the equations of motion, held until changed: the
  // added-mass stabilisation (coupling/added_mass.h). Gravity still acts on
  // the body's own mass. Ignored for fixed and prescribed bodies.
  virtual void set_added_inertia(int body, Real mass, const Vec3& principal_moments) = 0;
  // Advance all bodies by dt in equal internal steps of at most max_substep.
  // Prescribed bodies follow their motion exactly, fixed bodies stay.
  virtual void advance(Real dt) = 0;
  virtual BodyState state(int body) const = 0;
  virtual MooringState mooring_state(int line) const = 0;
  virtual Real time() const = 0;
  virtual int body_count() const = 0;
  virtual int mooring_count() const = 0;

  // Checkpoint between advances: everything the engine carries from one
  // advance() to the next (poses, velocities, held wrenches, accelerations,
  // time, hinge angles, the lumped mooring lines' nodes). restore_state() expects an engine built
  // the same way (same bodies, moorings, hinges and walls, in the same order) and throws
  // BinaryFormatError otherwise.
  virtual void save_state(BinaryWriter& out) const = 0;
  virtual void restore_state(BinaryReader& in) = 0;
};

}  // namespace floatsph
