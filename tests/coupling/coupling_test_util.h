// Helpers for the coupling tests: a coupled run driven step by step (fluid
// solver + body coupling built from a YAML scene exactly as the driver
// builds them), whole runs through Simulation into a temporary folder, and
// bodies.csv / moorings.csv readers.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "configs/scene_loader.h"
#include "coupling/body_coupling_factory.h"
#include "coupling/rigid_body_coupling.h"
#include "coupling/scene_builder.h"
#include "coupling/simulation.h"
#include "sph/fluid_solver.h"

namespace floatsph::test {

namespace fs = std::filesystem;

// The fluid and the bodies of a scene, advanced one fluid step at a time as
// Simulation::run does (solver step, then the coupling's after_fluid_step,
// the shells placed at the step's end and the fluid exclusion).
template <int Dim>
struct CoupledRun {
  SceneConfig scene;
  std::unique_ptr<FluidSolver<Dim>> solver;
  std::unique_ptr<BodyCoupling<Dim>> coupling;
  RigidBodyCoupling<Dim>* bodies = nullptr;

  explicit CoupledRun(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
    scene = load_scene_from_string(yaml, overrides, "test_scene.yaml");
    FluidSetup<Dim> setup = build_fluid<Dim>(scene);
    coupling = make_body_coupling<Dim>(scene, setup);
    bodies = dynamic_cast<RigidBodyCoupling<Dim>*>(coupling.get());
    solver = std::make_unique<FluidSolver<Dim>>(setup.scheme, std::move(setup.particles));
    solver->set_bounds(setup.bounds_lo, setup.bounds_hi);
    if (coupling) attach_bodies(*solver, *coupling);
  }

  ParticleSet<Dim>& particles() { return solver->particles(); }
  Real time() const { return solver->time(); }

  // What the fluid exclusion did after the last step.
  ExclusionResult excluded;

  // One fluid step (capped at t_end) and the coupling after it (shells at
  // the step's end, fluid kept out of the bodies); returns dt.
  Real step(Real t_end = 1e30) {
    const Real dt = solver->step(t_end - solver->time());
    if (coupling) {
      coupling->after_fluid_step(solver->time(), dt, solver->particles(), solver->derivatives());
      coupling->place_shells(solver->time(), solver->particles());
      excluded =
          coupling->keep_fluid_out(solver->time(), solver->particles(), solver->options().dp);
    }
    return dt;
  }

  // Steps to t_end; `each` after every step. Fails the test on a fault.
  bool run_to(Real t_end, const std::function<void()>& each = {}) {
    while (solver->time() < t_end * (1.0 - 1e-12)) {
      step(t_end);
      if (each) each();
      if (solver->steps() % 50 == 0) {
        if (auto f = solver->check_health()) {
          ADD_FAILURE() << f->message;
          return false;
        }
      }
    }
    return true;
  }
};

// Linear momentum of the fluid particles, world frame.
template <int Dim>
Vec3 fluid_momentum(const ParticleSet<Dim>& ps) {
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == ParticleKind::Fluid) p += ps.mass[i] * to_world3<Dim>(ps.velocity[i]);
  return p;
}

// A fresh folder per test, removed at the end.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "floatsph_coupling_" + std::to_string(::getpid());
    if (info) name += std::string("_") + info->test_suite_name() + "_" + info->name();
    path_ = fs::temp_directory_path() / name;
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A CSV table with a header; text cells (names) kept apart from numbers.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // NaN where the cell is text
  std::vector<std::vector<std::string>> text;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  // Rows whose text column `key` equals `value`.
  Table where(const std::string& key, const std::string& value) const {
    Table t;
    t.columns = columns;
    const int c = col(key);
    for (std::size_t r = 0; r < rows.size(); ++r)
      if (text[r][c] == value) t.rows.push_back(rows[r]), t.text.push_back(text[r]);
    return t;
  }
  std::vector<double> column(const std::string& name) const {
    std::vector<double> v;
    const int c = col(name);
    for (const auto& r : rows) v.push_back(r[c]);
    return v;
  }
};

inline Table read_table(const fs::path& path) {
  Table t;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) {
    ADD_FAILURE() << "cannot read " << path;
    return t;
  }
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) t.columns.push_back(c);
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::vector<double> row;
    std::vector<std::string> txt;
    for (std::string c; std::getline(ls, c, ',');) {
      txt.push_back(c);
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      row.push_back(end != c.c_str() && *end == '\0' ? v : std::nan(""));
    }
    t.rows.push_back(row);
    t.text.push_back(txt);
  }
  return t;
}

// Runs a scene through Simulation (the driver of `floatsph run`) into `out`.
inline RunResult run_simulation(const std::string& yaml, const fs::path& out,
                                const std::vector<std::string>& overrides = {}) {
  const SceneConfig scene = load_scene_from_string(yaml, overrides, "test_scene.yaml");
  RunOptions o;
  o.out_dir = out;
  o.quiet = true;
  o.threads = 0;
  if (scene.dimension == 2) {
    Simulation<2> sim(scene, o);
    return sim.run();
  }
  Simulation<3> sim(scene, o);
  return sim.run();
}

// Mean of v over the entries whose time t[i] lies in [t0, t1].
inline double mean_over(const std::vector<double>& t, const std::vector<double>& v, double t0,
                        double t1) {
  double s = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1) s += v[i], ++n;
  return n ? s / n : std::nan("");
}

// The 2D floating box of the coupling tests: a box 0.2 x 0.1 m of density
// 500 released 0.02 m above its equilibrium draft in water 0.2 m deep
// (dp = 0.01 m, 0.6 m tank), with elevation probes near both walls.
inline constexpr const char* kFloatingBox2d = R"(
dimension: 2
time: {end: 1.5, output_interval: 1.5, probe_interval: 0.005}
fluid:
  dp: 0.01
  sound_speed: 15
  blocks:
    - box: {min: [0.0, 0.0], max: [0.6, 0.2]}
domain:
  tank: {min: [0.0, 0.0], max: [0.6, 0.35], open_top: true}
output: {particles: false}
bodies:
  - {name: box, shape: {type: box, size: [0.2, 0.1]}, position: [0.3, 0.22], density: 500}
probes:
  - {name: level_left, type: elevation, x: 0.05}
  - {name: level_right, type: elevation, x: 0.55}
)";

}  // namespace floatsph::test
