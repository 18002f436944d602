#include "bodies/bullet_engine.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bodies/body_frame.h"
#include "bodies/bullet_include.h"
#include "bodies/bullet_shapes.h"
#include "bodies/engine_common.h"
#include "bodies/hinge_spring.h"
#include "bodies/mooring_set.h"
#include "bodies/prescribed_state.h"

namespace floatsph {

struct BulletEngine::Impl {
  struct Body {
    BodyDescription description;
    BodyFrame frame;
    BulletShape shape;
    std::unique_ptr<btRigidBody> rigid;
    Vec3 fluid_force = Vec3::Zero();
    Vec3 fluid_moment = Vec3::Zero();
    Vec3 linear_acceleration = Vec3::Zero();
    Vec3 angular_acceleration = Vec3::Zero();
  };
  struct Mooring {
    int body = 0;
    Vec3 fairlead_principal;  // fairlead in the body's principal frame
  };
  struct Hinge {
    HingeDescription description;
    std::unique_ptr<btHingeConstraint> constraint;
    HingeSpring spring;
  };
  struct Wall {
    BulletShape shape;
    std::unique_ptr<btRigidBody> rigid;
  };

  explicit Impl(EngineOptions opts) : options(opts) {
    if (!(options.max_substep > 0)) throw std::invalid_argument("max_substep must be positive");
    config = std::make_unique<btDefaultCollisionConfiguration>();
    // Full contact manifold on first touch (BULLET.md: a flat box flips otherwise).
    config->setPlaneConvexMultipointIterations(3, 3);
    config->setConvexConvexMultipointIterations(3, 3);
    dispatcher = std::make_unique<btCollisionDispatcher>(config.get());
    broadphase = std::make_unique<btDbvtBroadphase>();
    solver = std::make_unique<btSequentialImpulseConstraintSolver>();
    world = std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                      solver.get(), config.get());
    world->setGravity(btVector3(0, 0, 0));  // gravity is applied per body in pre_tick
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_splitImpulse = 1;
    info.m_splitImpulsePenetrationThreshold = 0;  // all penetration recovery by split impulse
    info.m_numIterations = options.solver_iterations;
    world->setInternalTickCallback(&Impl::pre_tick, this, true);
  }

  ~Impl() {
    for (auto& h : hinges) world->removeConstraint(h.constraint.get());
    for (auto& b : bodies) world->removeRigidBody(b.rigid.get());
    for (auto& w : walls) world->removeRigidBody(w.rigid.get());
  }

  static void pre_tick(btDynamicsWorld* w, btScalar step) {
    static_cast<Impl*>(w->getWorldUserInfo())->apply_forces(step);
  }

  // Forces for the coming internal step of length h, from the current poses.
  void apply_forces(Real h) {
    for (Body& b : bodies) {
      if (b.description.motion != MotionKind::Free) continue;
      b.rigid->applyCentralForce(to_bt(b.description.mass * gravity + b.fluid_force));
      b.rigid->applyTorque(to_bt(b.fluid_moment));
    }
    for (int i = 0; i < mooring_set.size(); ++i) {
      const Mooring& m = moorings[static_cast<std::size_t>(i)];
      Body& b = bodies[static_cast<std::size_t>(m.body)];
      if (b.description.motion != MotionKind::Free) {
        // A lumped line on a fixed or prescribed body still moves; the body
        // stands where it was at the step's start (time is not yet advanced).
        const PointMotion f = body_point_motion(mooring_set.line(i).fairlead, b.description,
                                                *kinematic_state(b.description, time));
        mooring_set.step(i, f.position, f.velocity, h);
        continue;
      }
      const btTransform& t = b.rigid->getCenterOfMassTransform();
      const Vec3 arm = from_bt(t.getBasis() * to_bt(m.fairlead_principal));
      const Vec3 v = from_bt(b.rigid->getLinearVelocity());
      const Vec3 w = from_bt(b.rigid->getAngularVelocity());
      const Vec3 pull = mooring_set.step(i, from_bt(t.getOrigin()) + arm, v + w.cross(arm), h);
      // The offset is the world-oriented vector from the centre of mass.
      b.rigid->applyForce(to_bt(pull), to_bt(arm));
    }
    for (Hinge& h : hinges) {
      btRigidBody* a = bodies[static_cast<std::size_t>(h.description.body_a)].rigid.get();
      btRigidBody* b = h.description.body_b >= 0
                           ? bodies[static_cast<std::size_t>(h.description.body_b)].rigid.get()
                           : nullptr;
      const Eigen::Quaterniond qa = from_bt(a->getCenterOfMassTransform().getRotation());
      const Eigen::Quaterniond qb =
          b ? from_bt(b->getCenterOfMassTransform().getRotation()) : Eigen::Quaterniond::Identity();
      const Vec3 wa = from_bt(a->getAngularVelocity());
      const Vec3 wb = b ? from_bt(b->getAngularVelocity()) : Vec3::Zero();
      const Vec3 torque = h.spring.torque(qa, qb, wa, wb);
      a->applyTorque(to_bt(torque));
      if (b && !b->isStaticOrKinematicObject()) b->applyTorque(to_bt(-torque));
    }
  }

  Body& body_at(int index) {
    if (index < 0 || index >= static_cast<int>(bodies.size())) {
      throw std::out_of_range("no body with index " + std::to_string(index));
    }
    return bodies[static_cast<std::size_t>(index)];
  }

  btTransform principal_transform(const Body& b, const BodyState& s) const {
    return to_bt(s.position, b.frame.principal_orientation(s.orientation));
  }

  EngineOptions options;
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::vector<Body> bodies;
  std::vector<Mooring> moorings;  // each line's body and fairlead, as mooring_set
  MooringSet mooring_set;
  std::vector<Hinge> hinges;
  std::vector<Wall> walls;
  Vec3 gravity = Vec3::Zero();
  Real time = 0;
};

BulletEngine::BulletEngine(EngineOptions options) : impl_(std::make_unique<Impl>(options)) {}

BulletEngine::~BulletEngine() = default;

int BulletEngine::add_body(const BodyDescription& description) {
  validate_body_description(description);
  Impl::Body b;
  b.description = description;
  b.description.orientation.normalize();
  if (description.shape.is_2d()) {
    b.description.orientation = planar_orientation(description.orientation);
  }
  b.frame = body_frame(b.description);
  b.shape = make_bullet_shape(b.description.shape, b.frame);
  const bool free = description.motion == MotionKind::Free;
  const btScalar mass = free ? description.mass : 0.0;
  const btVector3 inertia = free ? to_bt(b.frame.axes.moments) : btVector3(0, 0, 0);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, b.shape.root, inertia);
  info.m_startWorldTransform =
      to_bt(description.position, b.frame.principal_orientation(b.description.orientation));
  info.m_friction = description.contact.friction;
  info.m_restitution = description.contact.restitution;
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  b.rigid = std::make_unique<btRigidBody>(info);
  btRigidBody& rb = *b.rigid;
  rb.setContactProcessingThreshold(0);  // no speculative contacts (they swallow restitution)
  if (description.motion == MotionKind::Prescribed) {
    rb.setCollisionFlags(rb.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  }
  if (description.motion != MotionKind::Fixed) rb.setActivationState(DISABLE_DEACTIVATION);
  if (free) {
    rb.setFlags(BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
    rb.setLinearFactor(to_bt(description.linear_factor));
    rb.setAngularFactor(to_bt(description.angular_factor));
    rb.setLinearVelocity(
        to_bt(description.initial_linear_velocity.cwiseProduct(description.linear_factor)));
    rb.setAngularVelocity(
        to_bt(description.initial_angular_velocity.cwiseProduct(description.angular_factor)));
  }
  impl_->world->addRigidBody(b.rigid.get());
  impl_->bodies.push_back(std::move(b));
  return static_cast<int>(impl_->bodies.size()) - 1;
}

int BulletEngine::add_mooring(const MooringLine& line) {
  const Impl::Body& b = impl_->body_at(line.body);
  validate_mooring_line(line);
  check_lumped_coupling(line, b.description, impl_->options.max_substep);
  const int index = impl_->mooring_set.add(
      line, body_point_motion(line.fairlead, b.description, state(line.body)).position);
  impl_->moorings.push_back({line.body, b.frame.to_principal(line.fairlead)});
  return index;
}

int BulletEngine::add_hinge(const HingeDescription& hinge) {
  Impl::Body& a = impl_->body_at(hinge.body_a);
  if (a.description.motion != MotionKind::Free) {
    throw std::invalid_argument("hinge '" + hinge.name + "': body_a must be a free body");
  }
  if (hinge.body_b == hinge.body_a) {
    throw std::invalid_argument("hinge '" + hinge.name + "': a body cannot be hinged to itself");
  }
  if (!(hinge.axis.norm() > 0) || !hinge.pivot.allFinite()) {
    throw std::invalid_argument("hinge '" + hinge.name +
                                "': needs a finite pivot and non-zero axis");
  }
  const Vec3 axis = hinge.axis.normalized();
  const btTransform ta = a.rigid->getCenterOfMassTransform();
  const btVector3 pivot_a = ta.inverse() * to_bt(hinge.pivot);
  const btVector3 axis_a = ta.getBasis().transpose() * to_bt(axis);
  std::unique_ptr<btHingeConstraint> c;
  Eigen::Quaterniond qb0 = Eigen::Quaterniond::Identity();
  if (hinge.body_b < 0) {
    c = std::make_unique<btHingeConstraint>(*a.rigid, pivot_a, axis_a);
  } else {
    Impl::Body& b = impl_->body_at(hinge.body_b);
    const btTransform tb = b.rigid->getCenterOfMassTransform();
    c = std::make_unique<btHingeConstraint>(*a.rigid, *b.rigid, pivot_a,
                                            tb.inverse() * to_bt(hinge.pivot), axis_a,
                                            tb.getBasis().transpose() * to_bt(axis));
    qb0 = from_bt(tb.getRotation());
  }
  impl_->world->addConstraint(c.get(), true);
  impl_->hinges.push_back(
      {hinge, std::move(c), HingeSpring(hinge, from_bt(ta.getRotation()), qb0)});
  return static_cast<int>(impl_->hinges.size()) - 1;
}

void BulletEngine::add_static_box(const Vec3& min, const Vec3& max, const ContactParams& contact) {
  if (!((max - min).minCoeff() > 0)) throw std::invalid_argument("static box: max must exceed min");
  Impl::Wall w;
  w.shape = make_bullet_box(0.5 * (max - min));
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, w.shape.root);
  info.m_startWorldTransform = to_bt(0.5 * (max + min), Eigen::Quaterniond::Identity());
  info.m_friction = contact.friction;
  info.m_restitution = contact.restitution;
  w.rigid = std::make_unique<btRigidBody>(info);
  w.rigid->setContactProcessingThreshold(0);
  impl_->world->addRigidBody(w.rigid.get());
  impl_->walls.push_back(std::move(w));
}

void BulletEngine::set_gravity(const Vec3& g) {
  impl_->gravity = g;
}

void BulletEngine::set_fluid_wrench(int body, const Vec3& force, const Vec3& moment) {
  Impl::Body& b = impl_->body_at(body);
  b.fluid_force = force;
  b.fluid_moment = moment;
}

void BulletEngine::set_added_inertia(int body, Real mass, const Vec3& principal_moments) {
  Impl::Body& b = impl_->body_at(body);
  if (b.description.motion != MotionKind::Free) return;
  // Gravity is applied from description.mass (apply_forces), so only the
  // inertia grows.
  b.rigid->setMassProps(b.description.mass + mass,
                        to_bt(Vec3(b.frame.axes.moments + principal_moments)));
  b.rigid->updateInertiaTensor();
}

void BulletEngine::advance(Real dt) {
  Impl& m = *impl_;
  const Substeps steps = plan_substeps(dt, m.options.max_substep);
  std::vector<Vec3> v0(m.bodies.size()), w0(m.bodies.size());
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    v0[i] = from_bt(m.bodies[i].rigid->getLinearVelocity());
    w0[i] = from_bt(m.bodies[i].rigid->getAngularVelocity());
  }
  const Real t0 = m.time;
  for (int k = 0; k < steps.count; ++k) {
    const Real t_next = (k + 1 == steps.count) ? t0 + dt : t0 + (k + 1) * steps.length;
    // Kinematic bodies are put at their pose at the end of the step; Bullet
    // gives them the matching velocity, so they push free bodies correctly.
    for (Impl::Body& b : m.bodies) {
      if (b.description.motion != MotionKind::Prescribed) continue;
      b.rigid->setWorldTransform(m.principal_transform(b, prescribed_state(b.description, t_next)));
    }
    m.world->stepSimulation(steps.length, 0);
    m.time = t_next;
  }
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    Impl::Body& b = m.bodies[i];
    b.linear_acceleration = (from_bt(b.rigid->getLinearVelocity()) - v0[i]) / dt;
    b.angular_acceleration = (from_bt(b.rigid->getAngularVelocity()) - w0[i]) / dt;
  }
}

BodyState BulletEngine::state(int index) const {
  const Impl::Body& b = impl_->body_at(index);
  if (auto k = kinematic_state(b.description, impl_->time)) return *k;
  const btTransform& t = b.rigid->getCenterOfMassTransform();
  BodyState s;
  s.position = from_bt(t.getOrigin());
  s.orientation = b.frame.shape_orientation(from_bt(t.getRotation()));
  s.linear_velocity = from_bt(b.rigid->getLinearVelocity());
  s.angular_velocity = from_bt(b.rigid->getAngularVelocity());
  s.linear_acceleration = b.linear_acceleration;
  s.angular_acceleration = b.angular_acceleration;
  return s;
}

MooringState BulletEngine::mooring_state(int line) const {
  if (line < 0 || line >= mooring_count()) {
    throw std::out_of_range("no mooring with index " + std::to_string(line));
  }
  const MooringLine& l = impl_->mooring_set.line(line);
  const PointMotion f =
      body_point_motion(l.fairlead, impl_->body_at(l.body).description, state(l.body));
  return impl_->mooring_set.state(line, f.position, f.velocity);
}

Real BulletEngine::time() const {
  return impl_->time;
}
int BulletEngine::body_count() const {
  return static_cast<int>(impl_->bodies.size());
}
int BulletEngine::mooring_count() const {
  return static_cast<int>(impl_->moorings.size());
}

namespace {

void put_bt(BinaryWriter& out, const btVector3& v) {
  out.put(v.x()), out.put(v.y()), out.put(v.z());
}

btVector3 get_bt_vector(BinaryReader& in) {
  const btScalar x = in.get<btScalar>(), y = in.get<btScalar>(), z = in.get<btScalar>();
  return btVector3(x, y, z);
}

void put_bt(BinaryWriter& out, const btTransform& t) {
  for (int r = 0; r < 3; ++r) put_bt(out, t.getBasis().getRow(r));
  put_bt(out, t.getOrigin());
}

btTransform get_bt_transform(BinaryReader& in) {
  btMatrix3x3 basis;
  for (int r = 0; r < 3; ++r) basis[r] = get_bt_vector(in);
  const btVector3 origin = get_bt_vector(in);
  return btTransform(basis, origin);
}

void put_point(BinaryWriter& out, const btManifoldPoint& p) {
  for (const btVector3* v :
       {&p.m_localPointA, &p.m_localPointB, &p.m_positionWorldOnB, &p.m_positionWorldOnA,
        &p.m_normalWorldOnB, &p.m_lateralFrictionDir1, &p.m_lateralFrictionDir2})
    put_bt(out, *v);
  for (btScalar x :
       {p.m_distance1, p.m_combinedFriction, p.m_combinedRollingFriction,
        p.m_combinedSpinningFriction, p.m_combinedRestitution, p.m_appliedImpulse, p.m_prevRHS,
        p.m_appliedImpulseLateral1, p.m_appliedImpulseLateral2, p.m_contactMotion1,
        p.m_contactMotion2, p.m_contactCFM, p.m_contactERP, p.m_frictionCFM})
    out.put(x);
  for (int i :
       {p.m_partId0, p.m_partId1, p.m_index0, p.m_index1, p.m_contactPointFlags, p.m_lifeTime})
    out.put<std::int32_t>(i);
}

btManifoldPoint get_point(BinaryReader& in) {
  btManifoldPoint p;
  for (btVector3* v :
       {&p.m_localPointA, &p.m_localPointB, &p.m_positionWorldOnB, &p.m_positionWorldOnA,
        &p.m_normalWorldOnB, &p.m_lateralFrictionDir1, &p.m_lateralFrictionDir2})
    *v = get_bt_vector(in);
  for (btScalar* x :
       {&p.m_distance1, &p.m_combinedFriction, &p.m_combinedRollingFriction,
        &p.m_combinedSpinningFriction, &p.m_combinedRestitution, &p.m_appliedImpulse, &p.m_prevRHS,
        &p.m_appliedImpulseLateral1, &p.m_appliedImpulseLateral2, &p.m_contactMotion1,
        &p.m_contactMotion2, &p.m_contactCFM, &p.m_contactERP, &p.m_frictionCFM})
    *x = in.get<btScalar>();
  for (int* i : {&p.m_partId0, &p.m_partId1, &p.m_index0, &p.m_index1, &p.m_contactPointFlags,
                 &p.m_lifeTime})
    *i = in.get<std::int32_t>();
  return p;
}

int object_index(const btCollisionWorld& w, const btCollisionObject* o) {
  const btCollisionObjectArray& all = w.getCollisionObjectArray();
  for (int i = 0; i < all.size(); ++i)
    if (all[i] == o) return i;
  return -1;
}

// The contact manifolds (their points with the impulses that warm-start the
// next step's contact solver), each named by its two objects' indices.
void save_manifolds(BinaryWriter& out, btCollisionWorld& w) {
  btDispatcher& d = *w.getDispatcher();
  out.put<std::int32_t>(d.getNumManifolds());
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold& pm = *d.getManifoldByIndexInternal(m);
    out.put<std::int32_t>(object_index(w, pm.getBody0()));
    out.put<std::int32_t>(object_index(w, pm.getBody1()));
    out.put<std::int32_t>(pm.getNumContacts());
    for (int k = 0; k < pm.getNumContacts(); ++k) put_point(out, pm.getContactPoint(k));
  }
}

// Recreates the manifolds by one collision pass on the restored poses,
// then puts the saved points into those of the same object pairs (in the
// saved order; several manifolds of one pair, as of compound shapes, in
// turn). A manifold the pass does not recreate is lost.
void restore_manifolds(BinaryReader& in, btCollisionWorld& w) {
  const int n = in.get<std::int32_t>();
  w.performDiscreteCollisionDetection();
  btDispatcher& d = *w.getDispatcher();
  const btCollisionObjectArray& all = w.getCollisionObjectArray();
  std::vector<char> used(static_cast<std::size_t>(d.getNumManifolds()), 0);
  for (int m = 0; m < d.getNumManifolds(); ++m) d.getManifoldByIndexInternal(m)->clearManifold();
  for (int s = 0; s < n; ++s) {
    const int a = in.get<std::int32_t>(), b = in.get<std::int32_t>(),
              count = in.get<std::int32_t>();
    if (a < 0 || b < 0 || a >= all.size() || b >= all.size() || count < 0 ||
        count > MANIFOLD_CACHE_SIZE)
      throw BinaryFormatError("a contact manifold names no object of this scene");
    btPersistentManifold* target = nullptr;
    for (int m = 0; m < d.getNumManifolds() && !target; ++m) {
      btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
      if (!used[m] && pm->getBody0() == all[a] && pm->getBody1() == all[b])
        target = pm, used[m] = 1;
    }
    for (int k = 0; k < count; ++k) {
      const btManifoldPoint p = get_point(in);
      if (target) target->addManifoldPoint(p);
    }
  }
}

}  // namespace

// What a btRigidBody carries from one stepSimulation to the next without
// contacts: its transforms, velocities and split-impulse velocities (forces
// are cleared after each step; the inertia tensor follows from the pose).
// The contact manifolds are saved too (restore_manifolds above).
void BulletEngine::save_state(BinaryWriter& out) const {
  const Impl& m = *impl_;
  out.put(m.time);
  out.put<std::uint64_t>(m.bodies.size());
  for (const Impl::Body& b : m.bodies) {
    const btRigidBody& r = *b.rigid;
    put_bt(out, r.getWorldTransform());
    put_bt(out, r.getInterpolationWorldTransform());
    put_bt(out, r.getLinearVelocity());
    put_bt(out, r.getAngularVelocity());
    put_bt(out, r.getInterpolationLinearVelocity());
    put_bt(out, r.getInterpolationAngularVelocity());
    put_bt(out, r.getPushVelocity());
    put_bt(out, r.getTurnVelocity());
    out.put(b.fluid_force);
    out.put(b.fluid_moment);
    out.put(b.linear_acceleration);
    out.put(b.angular_acceleration);
  }
  out.put<std::uint64_t>(m.hinges.size());
  for (const Impl::Hinge& h : m.hinges) out.put(h.spring.tracked_angle());
  m.mooring_set.save_state(out);
  save_manifolds(out, *m.world);
}

void BulletEngine::restore_state(BinaryReader& in) {
  Impl& m = *impl_;
  const Real time = in.get<Real>();
  if (in.get<std::uint64_t>() != m.bodies.size())
    throw BinaryFormatError("the Bullet engine holds another number of bodies");
  for (Impl::Body& b : m.bodies) {
    btRigidBody& r = *b.rigid;
    r.setWorldTransform(get_bt_transform(in));
    r.setInterpolationWorldTransform(get_bt_transform(in));
    r.setLinearVelocity(get_bt_vector(in));
    r.setAngularVelocity(get_bt_vector(in));
    r.setInterpolationLinearVelocity(get_bt_vector(in));
    r.setInterpolationAngularVelocity(get_bt_vector(in));
    r.setPushVelocity(get_bt_vector(in));
    r.setTurnVelocity(get_bt_vector(in));
    r.updateInertiaTensor();
    in.get(b.fluid_force);
    in.get(b.fluid_moment);
    in.get(b.linear_acceleration);
    in.get(b.angular_acceleration);
  }
  if (in.get<std::uint64_t>() != m.hinges.size())
    throw BinaryFormatError("the Bullet engine holds another number of hinges");
  for (Impl::Hinge& h : m.hinges) h.spring.set_tracked_angle(in.get<Real>());
  m.mooring_set.restore_state(in);
  m.time = time;
  restore_manifolds(in, *m.world);
}

Real BulletEngine::hinge_angle(int hinge) const {
  if (hinge < 0 || hinge >= static_cast<int>(impl_->hinges.size())) {
    throw std::out_of_range("no hinge with index " + std::to_string(hinge));
  }
  const Impl::Hinge& h = impl_->hinges[static_cast<std::size_t>(hinge)];
  const btRigidBody* a = impl_->bodies[static_cast<std::size_t>(h.description.body_a)].rigid.get();
  const Eigen::Quaterniond qa = from_bt(a->getCenterOfMassTransform().getRotation());
  Eigen::Quaterniond qb = Eigen::Quaterniond::Identity();
  if (h.description.body_b >= 0) {
    qb = from_bt(impl_->bodies[static_cast<std::size_t>(h.description.body_b)]
                     .rigid->getCenterOfMassTransform()
                     .getRotation());
  }
  return h.spring.angle(qa, qb);
}

}  // namespace floatsph
