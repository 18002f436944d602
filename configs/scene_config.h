// SceneConfig: the whole scene as plain C++ structs, every default filled in.
//
// Filled by load_scene() (configs/scene_loader.h), the one place that reads
// YAML. Nothing here depends on yaml-cpp. the README (Scene keys) lists the YAML
// key behind every field.
//
// Conventions (see shared/design/ARCHITECTURE.md):
// - SI units. Points and vectors are always 3D (x, y, z) here. 2D scenes live
//   in the x-z plane: the YAML [x, z] becomes (x, 0, z); y components are 0.
// - Orientation is a unit quaternion. In 2D a body turns about the y axis
//   only; YAML angles in 2D are counter-clockwise in the x-z view (x right,
//   z up), which is a positive rotation about -y.
// - Angular velocities are world vectors in rad/s (in 2D: (0, -w, 0) for a
//   counter-clockwise rate w).
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "configs/config_enums.h"
#include "sph/real.h"

namespace floatsph {

using Quat = Eigen::Quaternion<Real>;

struct TimeConfig {
  Real end = 0;              // required, > 0
  Real output_interval = 0;  // particle snapshots; default end / 50
  Real probe_interval = 0;   // probes.csv, bodies.csv, moorings.csv; default output_interval / 10
  Real dt_min = 1e-9;        // a time step below this is a fault
  Real dt_max = 0;           // 0 = no upper limit
  long long max_steps = 0;   // 0 = no limit
};

struct FluidBlock {
  FluidBlockKind kind = FluidBlockKind::Box;
  // Box: its corners. Polygon: the bounding box of `points`.
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  std::vector<Vec3> points;      // polygon (2D only), (x, 0, z), as written
  Vec3 velocity = Vec3::Zero();  // initial velocity of the block's particles
};

struct FluidConfig {
  Real density = 1000;  // rest density rho0, kg/m^3
  Real dp = 0;          // particle spacing, required, > 0
  // Numerical sound speed c0 (m/s). Always filled: when sound_speed_auto the
  // loader derives c0 = 10 * max(sqrt(2 |g| H_max), largest body or fluid
  // speed, see configs/scene_resolve.h), H_max = highest block top above the
  // tank floor. Use this value; there is nothing left to derive.
  Real sound_speed = 0;
  bool sound_speed_auto = true;
  Real gamma = 7;                  // Tait exponent
  std::vector<FluidBlock> blocks;  // at least one
  int blocks_line = 0;             // line of fluid.blocks in the scene file (0 when built in code)
};

struct TankConfig {
  // The fluid-side interior; wall particles are placed outside [min, max].
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  bool open_top = false;
  int layers = 0;  // wall particle layers; resolved (never 0 after loading)
};

// A 2D wall along a polyline. Walking along the points, the fluid side is on
// the left and the wall layers go to the right.
struct WallConfig {
  std::vector<Vec3> points;  // at least 2, (x, 0, z)
  bool closed = false;       // join the last point back to the first
  int layers = 0;            // resolved like the tank's
};

struct DomainConfig {
  TankConfig tank;
  std::vector<WallConfig> walls;  // 2D only
  // The domain box is the tank box with its wall layers, 2 h and this margin
  // around it (an open top: the tank's height + 1 m more above); a fluid
  // particle outside it has left the domain. Default: half the largest tank
  // extent.
  Real bounds_margin = 0;
  // What happens to a fluid particle that leaves the domain box.
  OutflowMode outflow = OutflowMode::Remove;
};

// The scheme section: the solver's settings (sph/scheme_options.h, handed
// over whole) and the scene-only ones. Filled first from the preset, then
// overridden key by key; every key is declared once in
// configs/scene_options.cpp. Particle shifting (shifting, shifting_settings):
// Lind et al. 2012, D = A h |v| dt after Skillen et al. 2013.
struct SchemeConfig : SchemeSettings {
  Preset preset = Preset::Modern;
  Real h_over_dp = 1.5;  // h = h_over_dp * dp; YAML `coefh` c gives c * sqrt(dimension)
};

struct ProbeConfig {
  std::string name;  // probes.csv column
  ProbeKind type = ProbeKind::Pressure;
  // pressure: the point. elevation: the vertical line at x = at.x() (and in
  // 3D y = at.y()); at.z() is 0 and unused. front, kinetic_energy, mass: unused.
  Vec3 at = Vec3::Zero();
  int axis = 0;       // front: 0 = x, 1 = y, 2 = z
  int direction = 1;  // front: +1 largest coordinate, -1 smallest
};

struct OutputConfig {
  bool particles = true;  // write particles/*.vtu and particles.pvd
  // Particle fields in the snapshots, from: velocity, pressure, density,
  // mass, kind, body, id, normal (positions are always written).
  std::vector<std::string> fields{"velocity", "pressure", "density", "kind", "body"};
};

// Shape coordinates are the shape's own: box, circle, sphere and cylinder are
// centred on their origin; a wedge has its keel (apex) at the origin pointing
// down (-z) and its top edge at height (breadth/2) tan(deadrise); polygon
// points are as written (counter-clockwise).
struct ShapeConfig {
  ShapeType type = ShapeType::Box;
  Vec3 size = Vec3::Zero();  // box: full side lengths; 2D (sx, 0, sz)
  Real radius = 0;           // circle, sphere, cylinder
  Real breadth = 0;          // wedge: full width of the top edge
  Real deadrise_deg = 0;     // wedge: angle between each side and the horizontal
  Real length = 0;           // 3D cylinder: length along the body's y axis
  std::vector<Vec3> points;  // polygon (2D), (x, 0, z)
};

// One row of a prescribed-motion table: the velocity of the centre of mass
// at time t; linear in between rows, the end rows held outside the table.
struct VelocitySample {
  Real t = 0;
  Vec3 velocity = Vec3::Zero();
};

// The centre of mass moves as below; the body turns at the constant
// BodyConfig::angular_velocity in every case.
// constant: velocity = BodyConfig::velocity.
// sinusoid: displacement from `position` = r(t) amplitude * sin(2 pi t / period + phase),
//   r = (1 - cos(pi t / ramp)) / 2 until t = ramp, then 1 (ramp 0: r = 1)
//   (BodyConfig::velocity is zero: the loader refuses one).
// table: velocity from `table` (BodyConfig::velocity is zero).
struct PrescribedMotionConfig {
  PrescribedKind type = PrescribedKind::ConstantVelocity;
  Vec3 amplitude = Vec3::Zero();  // m
  Real period = 0;                // s
  Real phase = 0;                 // rad
  Real ramp = 0;                  // s
  std::vector<VelocitySample> table;
};

// Free degrees of freedom of a free body (world axes).
struct DofMask {
  bool x = true, y = true, z = true, rx = true, ry = true, rz = true;
};

struct ContactConfig {
  Real restitution = 0;
  Real friction = 0.5;
};

struct ShellConfig {
  // Default: lattice for the paper preset, surface for modern.
  ShellLayout placement = ShellLayout::Surface;
  int layers = 0;  // resolved like the tank's
};

struct BodyConfig {
  std::string name;
  int line = 0;  // of the entry in the scene file, for messages (0 when built in code)
  ShapeConfig shape;
  Vec3 position = Vec3::Zero();         // world position of the centre of mass
  Real angle_deg = 0;                   // 2D: as given (counter-clockwise); 3D: 0
  Quat orientation = Quat::Identity();  // resolved in 2D and 3D
  // Both filled: the one not given is derived from the shape's exact area
  // (2D, per metre) or volume (3D). mass_given says which one was input.
  Real density = 0;
  Real mass = 0;
  bool mass_given = false;
  Vec3 center_of_mass = Vec3::Zero();  // in shape coordinates; default the centroid
  bool center_of_mass_given = false;
  // About the centre of mass, body axes. Only when given: 2D gives I_yy per
  // metre (I_yy times the identity: x and z never turn); 3D a full symmetric matrix.
  std::optional<Mat3> inertia;
  MotionKind motion = MotionKind::Free;
  Vec3 velocity = Vec3::Zero();          // initial (free) or constant part (prescribed)
  Vec3 angular_velocity = Vec3::Zero();  // world, rad/s
  PrescribedMotionConfig prescribed;
  DofMask dofs;  // 2D default: x, z, ry
  ContactConfig contact;
  ShellConfig shell;
};

// A lumped line's seabed: the plane z = level (bodies/lumped_line.h).
struct SeabedConfig {
  Real level = 0;                 // m, required
  Real stiffness = 3e6;           // Pa/m on d l
  Real damping = 3e5;             // Pa s/m on d l
  Real friction = 0;              // Coulomb coefficient
  Real friction_velocity = 0.01;  // m/s, regularisation
};

// Spring laws: tension along the line toward the anchor; stretch
// d = |anchor - fairlead| - rest_length.
// study: T = k1 d (d <= d1), k2 d (d > d1). bilinear: k1 d, then k1 d1 + k2 (d - d1).
// linear: k1 d (k2, d1 unused, 0). d < 0: no tension unless two_sided.
// lumped: a line with mass (bodies/lumped_line.h), the keys from segments on.
struct MooringConfig {
  std::string name;
  int line = 0;  // of the entry in the scene file, for messages (0 when built in code)
  std::string body;
  Vec3 anchor = Vec3::Zero();    // world
  Vec3 fairlead = Vec3::Zero();  // on the body, in its shape coordinates
  MooringLaw law = MooringLaw::Bilinear;
  Real k1 = 0, k2 = 0, d1 = 0;  // N/m (per metre of depth in 2D), m
  Real rest_length = 0;
  Real damping = 0;  // N s/m along the line
  bool two_sided = false;
  // lumped
  int segments = 20;
  Real length = 0;           // unstretched, m
  Real diameter = 0;         // volume-equivalent, m
  Real mass_per_length = 0;  // in air, kg/m
  Real ea = 0;               // N
  Real axial_damping = 0;    // N s
  Real damping_ratio = 0;    // of a segment's axial mode
  Real cd_normal = 1.2, cd_axial = 0.008;
  Real ca_normal = 1.0, ca_axial = 0.0;
  LineStart start = LineStart::Catenary;
  bool seabed_given = false;
  SeabedConfig seabed;
};

// A hinge; angles are right-handed about `axis`. In 2D axis is (0, -1, 0) so
// that angles are counter-clockwise in the x-z view, like angle_deg.
struct JointConfig {
  std::string name;
  int line = 0;  // of the entry in the scene file, for messages (0 when built in code)
  JointType type = JointType::Hinge;
  std::string body;
  std::string other = "ground";  // a body name or "ground"
  Vec3 pivot = Vec3::Zero();     // world, at the start
  Vec3 axis = Vec3(0, 1, 0);     // world, unit
  Real stiffness = 0;            // N m/rad
  Real damping = 0;              // N m s/rad
  Real rest_angle_deg = 0;
};

struct CouplingConfig {
  int interval_steps = 1;                       // fluid steps per body advance (paper preset: 10)
  WrenchMethod force = WrenchMethod::Pairwise;  // paper preset: pressure_integration
  int body_substeps = 1;                        // body-engine steps per coupling interval
  BodyEngineKind engine = BodyEngineKind::Bullet;
  // Added-mass stabilisation of the body update (coupling/added_mass.h).
  AddedMassModel added_mass = AddedMassModel::Auto;
  Real added_mass_coefficient = 1.0;
  // A body lighter than a quarter of the fluid is compensated with its
  // acceleration lagged over memory * reach / c0 (coupling/added_mass.h).
  Real added_mass_memory = 1.0;
  // Fluid carried into a body is moved back onto its outline after each
  // step (coupling/fluid_exclusion.h); paper preset: false.
  bool exclude_fluid = true;
};

struct CollisionsConfig {
  bool enabled = true;
};

// One sample of a paddle's stroke from waves.file.
struct StrokeSample {
  Real t = 0;
  Real x = 0;  // m at the still-water line
};

// The wavemaker (the `waves` section): one paddle body, moved by linear
// wavemaker theory for a regular wave, or by a table of its stroke, with
// optional active absorption (coupling/wave_flume.h). Waves travel toward +x.
struct WavesConfig {
  bool enabled = false;  // the scene has a `waves` section
  std::string paddle;    // the body (motion: prescribed, nothing else given)
  PaddleKind type = PaddleKind::Piston;
  Real hinge = 0;             // flap: hinge height above the tank floor, m
  Real depth = 0;             // still-water depth at the paddle, m (default: the highest block top)
  Real height = 0;            // H, m; 0 = none (a table without a design wave)
  Real period = 0;            // T, s; 0 = none
  Real ramp = 0;              // s; default 2 T (0 with a table and no period)
  bool second_order = false;  // Madsen (1971), piston only
  std::string file;           // CSV of (t, stroke), as written (relative to the scene's folder)
  std::vector<StrokeSample> table;  // read from `file`
  WaveAbsorption absorption = WaveAbsorption::None;
  // Active absorption's elevation probe, from the paddle's face at rest, m;
  // 0 in the file = auto: half the stroke plus 2 h plus dp.
  Real probe_distance = 0;
};

// Velocity relaxation of the fluid between x = start (none) and x = end
// (full), toward the far side of `end` (sph/damping_zone.h); either order.
struct DampingZoneConfig {
  Real start = 0, end = 0;  // m along x
  Real strength = 10;       // beta, 1/s
};

struct SceneConfig {
  std::string name;  // default: the file name without extension
  int dimension = 2;
  Vec3 gravity = Vec3(0, 0, -9.81);
  TimeConfig time;
  FluidConfig fluid;
  DomainConfig domain;
  SchemeConfig scheme;
  std::vector<ProbeConfig> probes;
  OutputConfig output;
  std::vector<BodyConfig> bodies;
  std::vector<MooringConfig> moorings;
  std::vector<JointConfig> joints;
  CouplingConfig coupling;
  CollisionsConfig collisions;
  WavesConfig waves;
  std::vector<DampingZoneConfig> damping_zones;

  // Where it came from (not YAML keys): the file as given and the --set list.
  std::string source_file;
  std::vector<std::string> overrides;
  // Outside the range found stable or accurate (configs/scene_warnings.h).
  std::vector<std::string> warnings;
};

// h = h_over_dp * dp.
inline Real smoothing_length(const SceneConfig& s) {
  return s.scheme.h_over_dp * s.fluid.dp;
}

// First time step before any force is known: CFL x min(h / c0, sqrt(h / |g|))
// (c0 as resolved by the loader).
inline Real estimated_first_dt(const SceneConfig& s) {
  const Real h = smoothing_length(s);
  const Real g = s.gravity.norm();
  Real dt = h / s.fluid.sound_speed;
  if (g > 0.0) dt = std::min(dt, std::sqrt(h / g));
  return s.scheme.cfl * dt;
}

}  // namespace floatsph
