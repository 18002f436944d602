#include "coupling/body_coupling_factory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "bodies/analytic_engine.h"
#include "bodies/bullet_engine.h"
#include "configs/config_error.h"
#include "coupling/rigid_body_coupling.h"
#include "sph/equation_of_state.h"
#include "sph/lattice.h"

namespace floatsph {
namespace {

Shape shape_from(const ShapeConfig& c, int dim) {
  switch (c.type) {
    case ShapeType::Box:
      return dim == 2 ? Shape::box_2d(c.size[0], c.size[2]) : Shape::box_3d(c.size);
    case ShapeType::Circle:
      return Shape::circle_2d(c.radius);
    case ShapeType::Wedge:
      return Shape::wedge_2d(c.breadth, c.deadrise_deg);
    case ShapeType::Polygon: {
      Polygon2 poly;
      for (const auto& p : c.points) poly.push_back(Vec<2>(p[0], p[2]));
      return Shape::polygon_2d(poly);
    }
    case ShapeType::Sphere:
      return Shape::sphere(c.radius);
    case ShapeType::Cylinder:
      return Shape::cylinder(c.radius, c.length);
  }
  return Shape();
}

PrescribedMotion motion_from(const BodyConfig& b) {
  const auto& p = b.prescribed;
  switch (p.type) {
    case PrescribedKind::ConstantVelocity:
      return PrescribedMotion::constant_velocity(b.velocity, b.angular_velocity);
    case PrescribedKind::Sinusoid:
      return PrescribedMotion::sinusoid(p.amplitude, p.period, p.phase, b.angular_velocity);
    case PrescribedKind::VelocityTable: {
      std::vector<Real> t;
      std::vector<Vec3> v;
      for (const auto& row : p.table) t.push_back(row.t), v.push_back(row.velocity);
      return PrescribedMotion::velocity_table(t, v, b.angular_velocity);
    }
  }
  return PrescribedMotion();
}

BodyDescription description_from(const SceneConfig& s, const BodyConfig& b) {
  const Shape shape = shape_from(b.shape, s.dimension);
  BodyDescription d = b.mass_given ? make_body_with_mass(b.name, shape, b.mass)
                                   : make_body(b.name, shape, b.density);
  if (b.center_of_mass_given) {
    d.center_of_mass = b.center_of_mass;
    d.inertia = uniform_inertia_about(shape, d.mass, b.center_of_mass);
  }
  if (b.inertia) d.inertia = *b.inertia;
  d.position = b.position;
  d.orientation = b.orientation;
  d.motion = b.motion;
  if (d.motion == MotionKind::Prescribed) d.prescribed = motion_from(b);
  d.initial_linear_velocity = b.velocity;
  d.initial_angular_velocity = b.angular_velocity;
  const auto& f = b.dofs;
  if (s.dimension == 2) {
    d.linear_factor = Vec3(f.x, 0, f.z);
    d.angular_factor = Vec3(0, f.ry, 0);
  } else {
    d.linear_factor = Vec3(f.x, f.y, f.z);
    d.angular_factor = Vec3(f.rx, f.ry, f.rz);
  }
  d.contact.restitution = b.contact.restitution;
  d.contact.friction = b.contact.friction;
  return d;
}

MooringLine mooring_from(const MooringConfig& m, int body) {
  MooringLine l;
  l.name = m.name;
  l.body = body;
  l.anchor = m.anchor;
  l.fairlead = m.fairlead;
  l.law = m.law;
  l.k1 = m.k1, l.k2 = m.k2, l.d1 = m.d1;
  l.rest_length = m.rest_length;
  l.damping = m.damping;
  l.two_sided = m.two_sided;
  return l;
}

// Static boxes around the tank interior for body-tank contacts.
void add_tank_to_engine(const SceneConfig& s, BodyEngine& e) {
  const Vec3 lo = s.domain.tank.min, hi = s.domain.tank.max;
  const Real t = std::max(0.1, 0.1 * (hi - lo).maxCoeff());
  Vec3 LO = lo - Vec3::Constant(t), HI = hi + Vec3::Constant(t);
  if (s.dimension == 2) LO[1] = -1.0, HI[1] = 1.0;
  ContactParams c;
  const int axes[] = {0, 1, 2};
  for (int a : axes) {
    if (s.dimension == 2 && a == 1) continue;
    Vec3 bmin = LO, bmax = HI;
    bmax[a] = lo[a];
    e.add_static_box(bmin, bmax, c);  // the low face
    if (a == 2 && s.domain.tank.open_top) continue;
    bmin = LO, bmax = HI;
    bmin[a] = hi[a];
    e.add_static_box(bmin, bmax, c);
  }
}

// Still-water level of each lattice column (its top fluid particle + dp/2),
// taken before the bodies displace any fluid: shell particles below it start
// at the hydrostatic density, like the tank walls (DBC reads its pressure
// from the density; at rho0 a submerged shell would first suck fluid in).
template <int Dim>
class ColumnLevels {
 public:
  ColumnLevels(const ParticleSet<Dim>& ps, const Vec3& origin, Real dp) : origin_(origin), dp_(dp) {
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] != ParticleKind::Fluid) continue;
      const Vec3 x = to_world3<Dim>(ps.position[i]);
      const Real top = x[2] + 0.5 * dp;
      auto [it, added] = level_.emplace(key(x), top);
      if (!added && it->second < top) it->second = top;
    }
  }
  // Depth of world point x below the level of its column or of the nearest
  // column with fluid (within 8 columns); 0 where none or above the level.
  Real depth(const Vec3& x) const {
    const auto k = key(x);
    for (long r = 0; r <= 8; ++r)
      for (long i = -r; i <= r; ++i)
        for (long j = (Dim == 3 ? -r : 0); j <= (Dim == 3 ? r : 0); ++j) {
          if (std::max(std::abs(i), std::abs(j)) != r) continue;
          auto it = level_.find({k[0] + i, k[1] + j});
          if (it != level_.end()) return std::max(0.0, it->second - x[2]);
        }
    return 0.0;
  }

 private:
  std::array<long, 2> key(const Vec3& x) const {
    return {static_cast<long>(std::floor((x[0] - origin_[0]) / dp_)),
            Dim == 3 ? static_cast<long>(std::floor((x[1] - origin_[1]) / dp_)) : 0L};
  }
  Vec3 origin_;
  Real dp_;
  std::map<std::array<long, 2>, Real> level_;
};

}  // namespace

template <int Dim>
std::unique_ptr<BodyCoupling<Dim>> make_body_coupling(const SceneConfig& s, FluidSetup<Dim>& setup) {
  if (s.bodies.empty()) return nullptr;
  EngineOptions eo;
  std::unique_ptr<BodyEngine> engine;
  if (s.coupling.engine == BodyEngineKind::Analytic)
    engine = std::make_unique<AnalyticEngine>(eo);
  else
    engine = std::make_unique<BulletEngine>(eo);
  engine->set_gravity(s.gravity);
  if (s.collisions.enabled) add_tank_to_engine(s, *engine);

  auto& ps = setup.particles;
  const auto& o = setup.scheme;
  const ColumnLevels<Dim> levels(ps, s.domain.tank.min, o.dp);
  const TaitEquationOfState eos{o.rho0, o.c0, o.gamma};
  const Real g_down = -s.gravity[2];
  std::map<std::string, int> index;
  std::vector<std::string> names;
  std::vector<BodyShell> shells;
  std::vector<BodyDescription> descs;
  std::vector<char> remove(ps.size(), 0);  // fluid displaced by a body
  for (const auto& b : s.bodies) {
    BodyDescription d;
    try {
      d = description_from(s, b);
      index[b.name] = engine->add_body(d);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(s.source_file, 0, "bodies." + b.name, e.what());
    }
    names.push_back(b.name);
    ShellPlacement p;
    p.layout = b.shell.placement;
    p.dp = o.dp;
    p.layers = b.shell.layers > 0 ? b.shell.layers : layers_for_support(o.h, o.dp);
    p.lattice_origin = s.domain.tank.min;
    p.dimension = Dim;
    // Mark the fluid the body displaces (body_shell.h: displaced_fluid);
    // only nodes in the body's world bounding box (+ dp) can be.
    const Eigen::Quaterniond Rinv = d.orientation.conjugate();
    const BoundingBox bb = d.shape.bounding_box();
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner((k & 1) ? bb.max[0] : bb.min[0], (k & 2) ? bb.max[1] : bb.min[1],
                        (k & 4) ? bb.max[2] : bb.min[2]);
      const Vec3 w = d.position + d.orientation * (corner - d.center_of_mass);
      lo = lo.cwiseMin(w), hi = hi.cwiseMax(w);
    }
    lo.array() -= o.dp, hi.array() += o.dp;
    std::vector<Real> dist;
    std::vector<std::size_t> fluid_index;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] != ParticleKind::Fluid || remove[i]) continue;
      const Vec3 x = to_world3<Dim>(ps.position[i]);
      bool outside = false;
      for (int a = 0; a < 3; ++a)
        if ((Dim == 3 || a != 1) && (x[a] < lo[a] || x[a] > hi[a])) outside = true;
      if (outside) continue;
      dist.push_back(d.shape.signed_distance(Rinv * (x - d.position) + d.center_of_mass));
      fluid_index.push_back(i);
    }
    const std::vector<char> displaced = displaced_fluid(dist, p);
    for (std::size_t k = 0; k < fluid_index.size(); ++k)
      if (displaced[k]) remove[fluid_index[k]] = 1;
    shells.push_back(build_shell(d.shape, d.center_of_mass, d.position, d.orientation, p));
    if (shells.back().local.empty())
      throw ConfigError(s.source_file, 0, "bodies." + b.name + ".shape",
                        "the body is too small for dp: its shell holds no particle");
    descs.push_back(d);
  }
  {
    ParticleSet<Dim> kept;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (remove[i]) continue;
      kept.add(ps.position[i], ps.velocity[i], ps.density[i], ps.mass[i], ps.kind[i], ps.body[i],
               ps.boundary_normal[i]);
    }
    ps = std::move(kept);
  }
  // Shell particles go after all fluid and walls; their ids are stable.
  const Real m = o.rho0 * std::pow(o.dp, Dim);
  for (std::size_t b = 0; b < shells.size(); ++b) {
    BodyShell& sh = shells[b];
    const Mat3 R = descs[b].orientation.toRotationMatrix();
    for (std::size_t k = 0; k < sh.local.size(); ++k) {
      sh.ids.push_back(static_cast<int>(ps.size()));
      const Vec3 x = descs[b].position + R * sh.local[k];
      const Real rho = g_down > 0.0 ? eos.density(o.rho0 * g_down * levels.depth(x)) : o.rho0;
      ps.add(from_world3<Dim>(x), Vec<Dim>::Zero(), rho, m, ParticleKind::Body,
             static_cast<int>(b), from_world3<Dim>(R * sh.normal[k]));
    }
  }
  std::vector<std::string> mooring_names;
  std::vector<int> mooring_bodies;
  for (const auto& mc : s.moorings) {
    const int body = index.at(mc.body);
    try {
      engine->add_mooring(mooring_from(mc, body));
    } catch (const std::invalid_argument& e) {
      throw ConfigError(s.source_file, 0, "moorings." + mc.name, e.what());
    }
    mooring_names.push_back(mc.name);
    mooring_bodies.push_back(body);
  }
  for (const auto& j : s.joints) {
    HingeDescription h;
    h.name = j.name;
    h.body_a = index.at(j.body);
    h.body_b = j.other == "ground" ? -1 : index.at(j.other);
    h.pivot = j.pivot;
    h.axis = j.axis;
    h.stiffness = j.stiffness;
    h.damping = j.damping;
    h.rest_angle = j.rest_angle_deg * std::numbers::pi / 180.0;
    try {
      engine->add_hinge(h);
    } catch (const std::exception& e) {
      throw ConfigError(s.source_file, 0, "joints." + j.name, e.what());
    }
  }
  CouplingSettings cs;
  cs.method = s.coupling.force;
  cs.interval_steps = s.coupling.interval_steps;
  cs.body_substeps = s.coupling.body_substeps;
  cs.rho0 = o.rho0;
  cs.gravity = s.gravity;
  cs.kernel = o.kernel;
  cs.h = o.h;
  return std::make_unique<RigidBodyCoupling<Dim>>(std::move(engine), names, mooring_names,
                                                  mooring_bodies, std::move(shells), cs);
}

template std::unique_ptr<BodyCoupling<2>> make_body_coupling<2>(const SceneConfig&, FluidSetup<2>&);
template std::unique_ptr<BodyCoupling<3>> make_body_coupling<3>(const SceneConfig&, FluidSetup<3>&);

}  // namespace floatsph
