#include "coupling/simulation.h"

#include <omp.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "configs/config_error.h"
#include "configs/scene_loader.h"
#include "configs/scene_writer.h"
#include "coupling/body_coupling_factory.h"
#include "coupling/checkpoint.h"
#include "coupling/progress_reporter.h"
#include "coupling/stop_signal.h"

namespace floatsph {

namespace fs = std::filesystem;

namespace {

VtuOptions vtu_options_from(const OutputConfig& o) {
  VtuOptions v;
  auto has = [&](const char* f) {
    for (const auto& x : o.fields)
      if (x == f) return true;
    return false;
  };
  v.velocity = has("velocity");
  v.pressure = has("pressure");
  v.density = has("density");
  v.mass = has("mass");
  v.kind = has("kind");
  v.body = has("body");
  v.id = has("id");
  v.normal = has("normal");
  return v;
}

// The OpenMP thread count of the calling thread for the span of a run,
// and the caller's own count back afterwards: a run must not change the
// process's parallel regions outside it.
class ThreadCountScope {
 public:
  explicit ThreadCountScope(int threads) : saved_(omp_get_max_threads()), active_(threads > 0) {
    if (active_) omp_set_num_threads(threads);
  }
  ~ThreadCountScope() {
    if (active_) omp_set_num_threads(saved_);
  }
  ThreadCountScope(const ThreadCountScope&) = delete;
  ThreadCountScope& operator=(const ThreadCountScope&) = delete;

 private:
  int saved_;
  bool active_;
};

std::vector<std::string> probe_names(const SceneConfig& s) {
  std::vector<std::string> n;
  for (const auto& p : s.probes) n.push_back(p.name);
  // Active absorption's own columns (coupling/wave_flume.h).
  if (s.waves.enabled && s.waves.absorption == WaveAbsorption::Active)
    for (const char* c : {"absorption_eta", "absorption_target", "absorption_stroke"})
      n.push_back(c);
  return n;
}

}  // namespace

template <int Dim>
Simulation<Dim>::Simulation(const SceneConfig& scene, const RunOptions& options)
    : scene_(scene), options_(options) {
  FluidSetup<Dim> setup = build_fluid<Dim>(scene_);
  flume_ = make_wave_flume<Dim>(scene_);
  bodies_ = make_body_coupling<Dim>(scene_, setup, flume_ ? flume_->paddle() : PaddleAttachment{});
  probes_ = std::move(setup.probes);
  solver_ = std::make_unique<FluidSolver<Dim>>(setup.scheme, std::move(setup.particles));
  solver_->set_bounds(setup.bounds_lo, setup.bounds_hi);
  solver_->set_outflow(scene_.domain.outflow);
  if (bodies_) attach_bodies(*solver_, *bodies_);
  if (flume_) flume_->start(*solver_);
  if (solver_->particles().count(ParticleKind::Fluid) == 0)
    throw ConfigError(scene_.source_file, scene_.fluid.blocks_line, "fluid.blocks",
                      "no fluid particles: the blocks hold no lattice node");
  threads_ = options_.threads > 0 ? options_.threads : omp_get_max_threads();
  scene_json_ = scene_to_json(scene_);
  schedule_.next_probe = scene_.time.probe_interval;
  schedule_.next_output = scene_.time.output_interval;
  const TankConfig& tank = scene_.domain.tank;
  diagnostics_ = std::make_unique<RunDiagnostics<Dim>>(
      scene_.fluid.density, scene_.fluid.dp, from_world3<Dim>(scene_.gravity),
      from_world3<Dim>(tank.min), from_world3<Dim>(tank.max), tank.open_top);
}

template <int Dim>
Simulation<Dim>::~Simulation() = default;

template <int Dim>
std::size_t Simulation<Dim>::memory_estimate() const {
  // Particle fields, the saved integrator state, derivatives and grid.
  const std::size_t per = sizeof(Vec<Dim>) * 9 + sizeof(Real) * 8 + 16;
  return solver_->particles().size() * per;
}

template <int Dim>
void Simulation<Dim>::record(Real t) {
  solver_->rebuild_grid();
  diagnostics_->observe(t, solver_->particles());
  if (bodies_)
    diagnostics_->observe_bodies(t, solver_->particles(), solver_->grid(), bodies_->outlines(t));
  std::vector<double> row{t};
  for (const auto& p : probes_) row.push_back(p->measure(solver_->particles(), solver_->grid()));
  if (flume_)
    for (const double v : flume_->absorption_row(t)) row.push_back(v);
  output_->probes().add_row(row);
  if (bodies_) bodies_->record(t, output_->bodies(), output_->moorings());
}

template <int Dim>
nlohmann::ordered_json Simulation<Dim>::summary(const RunResult& r,
                                                const std::string& status) const {
  const auto& ps = solver_->particles();
  const auto& o = solver_->options();
  const auto& tm = solver_->timings();
  nlohmann::ordered_json s;
  s["status"] = status;
  s["message"] = r.message;
  s["warnings"] = scene_.warnings;
  s["dimension"] = Dim;
  const OutflowCounts& out = solver_->outflow();
  nlohmann::ordered_json through;
  for (int f = 0; f < 2 * Dim; ++f) through[outflow_face_name(Dim, f)] = out.through[f];
  s["particles"] = {{"fluid", ps.count(ParticleKind::Fluid)},
                    {"wall", ps.count(ParticleKind::Wall)},
                    {"body", ps.count(ParticleKind::Body)},
                    {"removed", out.removed},
                    {"removed_through", through}};
  s["steps"] = r.steps;
  s["sim_time"] = r.sim_time;
  s["wall_seconds"] = r.wall_seconds;
  s["particle_steps_per_second"] = r.particle_steps_per_second;
  s["threads"] = threads_;
  s["dp"] = o.dp;
  s["h"] = o.h;
  s["sound_speed"] = o.c0;
  s["timings"] = {{"neighbor_search", tm.neighbor_search},
                  {"forces", tm.forces},
                  {"update", tm.update},
                  {"boundary_motion", tm.boundary_motion},
                  {"bodies", bodies_ ? bodies_->body_seconds() : 0.0}};
  if (bodies_ && bodies_->mooring_count() > 0) {
    nlohmann::ordered_json lines = nlohmann::ordered_json::array();
    for (const MooringReport& m : bodies_->mooring_reports())
      lines.push_back({{"name", m.name}, {"substep", m.substep}, {"line_steps", m.steps}});
    s["moorings"] = lines;
  }
  if (flume_) s["waves"] = flume_->summary();
  s["diagnostics"] = diagnostics_->to_json();
  // The resolved scene, as configs/ writes it.
  s["scene"] = nlohmann::ordered_json::parse(scene_json_);
  return s;
}

template <int Dim>
RunResult Simulation<Dim>::run() {
  const ThreadCountScope thread_count(options_.threads);
  output_ = std::make_unique<RunOutput>(options_.out_dir, probe_names(scene_), bodies_ != nullptr,
                                        bodies_ && bodies_->mooring_count() > 0,
                                        scene_.output.particles, vtu_options_from(scene_.output));
  RunResult r;
  const auto& tc = scene_.time;
  const double wall0 = omp_get_wtime();
  const std::size_t n = solver_->particles().size();
  const long steps0 = solver_->steps();
  ProgressReporter progress(tc.end, options_.quiet);
  Real& next_probe = schedule_.next_probe;
  Real& next_output = schedule_.next_output;
  std::string fault;
  if (restored_) {
    // The rows and snapshots up to the checkpoint, as they were written.
    try {
      BinaryReader in(restored_output_);
      in.get(next_probe);
      in.get(next_output);
      output_->restore_state(in);
      if (!in.at_end()) throw BinaryFormatError("trailing bytes after the outputs");
    } catch (const BinaryFormatError& e) {
      throw CheckpointError("damaged checkpoint (" + std::string(e.what()) + ")");
    }
  } else {
    try {
      record(0.0);
    } catch (const ParticleFault& e) {
      fault = e.what();  // a runaway from the start (a scene's initial velocity)
    }
    output_->snapshot<Dim>(0.0, solver_->particles());
  }
  output_->flush();
  // Checkpoints: at the first step end at or after each multiple of
  // checkpoint_every (simulated), or checkpoint_every_wall after the last.
  const double every = options_.checkpoint_every, every_wall = options_.checkpoint_every_wall;
  Real next_checkpoint =
      every > 0 ? (std::floor(solver_->time() / every + 1e-9) + 1.0) * every : 0.0;
  double last_checkpoint_wall = wall0;
  int stopped_by = 0;
  while (fault.empty() && solver_->time() < tc.end * (1.0 - 1e-12)) {
    const Real cap = std::min(tc.end - solver_->time(), tc.dt_max > 0 ? tc.dt_max : 1e30);
    const Real t_before = solver_->time();
    Real dt = 0.0;
    try {
      dt = solver_->step(cap);
      // Damping zones and the paddle's absorption before the bodies advance:
      // the paddle's state at the step's end comes from the corrected drive.
      if (flume_ && std::isfinite(dt)) flume_->after_fluid_step(solver_->time(), dt, *solver_);
      if (bodies_) {
        bodies_->after_fluid_step(solver_->time(), dt, solver_->particles(),
                                  solver_->derivatives());
        // Shells at the end of the step, from the engine's new pose when the
        // interval just ended: probes and snapshots see the bodies where they are.
        bodies_->place_shells(solver_->time(), solver_->particles());
        // Fluid the step carried into a body goes back onto its outline.
        diagnostics_->observe_exclusion(
            solver_->time(),
            bodies_->keep_fluid_out(solver_->time(), solver_->particles(), solver_->options().dp),
            solver_->particles());
      }
      // Fluid that left the domain box is removed (or a fault), after a
      // guard that no particle is NaN or a runaway.
      if (auto f = solver_->apply_outflow()) fault = f->message;
    } catch (const ParticleFault& e) {
      // A NaN or runaway particle, caught before a grid was built from it.
      fault = e.what();
    } catch (const GridTooLarge& e) {
      fault = "unstable at t = " + std::to_string(solver_->time()) + " s (step " +
              std::to_string(solver_->steps()) + "): " + e.what();
    }
    if (!fault.empty()) break;
    const Real t = solver_->time();
    const bool last = t >= tc.end * (1.0 - 1e-12);
    if (!std::isfinite(dt) || !std::isfinite(t)) {
      // A NaN step would also end the loop (NaN < end is false) as if done.
      char m[256];
      std::snprintf(m, sizeof m,
                    "unstable at t = %.6g s (step %ld): the time step is not finite (dt = %g s)",
                    t_before, solver_->steps(), dt);
      fault = m;
      if (auto f = solver_->check_health()) fault += "; " + f->message;
    } else if (dt < tc.dt_min && !last) {
      char m[256];
      std::snprintf(m, sizeof m,
                    "unstable at t = %.6g s (step %ld): the time step fell to %.3g s, below "
                    "time.dt_min = %.3g s",
                    t, solver_->steps(), dt, tc.dt_min);
      fault = m;
    }
    if (fault.empty() && (solver_->steps() % 10 == 0 || last || t >= next_output)) {
      if (auto f = solver_->check_health()) fault = f->message;
      diagnostics_->observe(t, solver_->particles());
    }
    if (tc.max_steps > 0 && solver_->steps() >= tc.max_steps && fault.empty()) {
      r.message = "stopped at time.max_steps";
      break;
    }
    if (!fault.empty()) break;
    if (t >= next_probe - 1e-12 || last) {
      record(t);
      while (next_probe <= t + 1e-12) next_probe += tc.probe_interval;
    }
    if (t >= next_output - 1e-12 || last) {
      output_->snapshot<Dim>(t, solver_->particles());
      output_->flush();
      while (next_output <= t + 1e-12) next_output += tc.output_interval;
    }
    const double now = omp_get_wtime();
    if (!last && (stopped_by = stop_signal()) != 0) break;
    if (!last && ((every > 0 && t >= next_checkpoint - 1e-12) ||
                  (every_wall > 0 && now - last_checkpoint_wall >= every_wall))) {
      write_checkpoint();
      last_checkpoint_wall = now;
      while (every > 0 && next_checkpoint <= t + 1e-12) next_checkpoint += every;
    }
    const double wall = now - wall0;
    const long done = solver_->steps() - steps0;
    progress.update(t, solver_->steps(), dt, wall > 0 ? n * done / wall : 0.0,
                    solver_->outflow().removed);
  }
  progress.finish();
  r.steps = solver_->steps();
  r.sim_time = solver_->time();
  r.wall_seconds = omp_get_wtime() - wall0;
  r.particle_steps_per_second = r.wall_seconds > 0 ? n * (r.steps - steps0) / r.wall_seconds : 0.0;
  if (stopped_by != 0) {
    // Between two steps: the rows and snapshots so far are written below.
    write_checkpoint();
    r.exit_code = 128 + stopped_by;
    char m[512];
    std::snprintf(m, sizeof m,
                  "stopped by %s at t = %.6g s (step %ld); checkpoint written to %s: continue with "
                  "floatsph run SCENE.yaml --restart %s",
                  stopped_by == SIGINT    ? "SIGINT"
                  : stopped_by == SIGTERM ? "SIGTERM"
                                          : "a signal",
                  r.sim_time, r.steps, checkpoint_file(options_.out_dir).c_str(),
                  options_.out_dir.c_str());
    r.message = m;
  }
  if (!fault.empty()) {
    r.exit_code = 1;
    r.message = fault;
    diagnostics_->observe(solver_->time(), solver_->particles());
    // Keep what was written, and the state at the failure for diagnosis.
    output_->snapshot<Dim>(solver_->time(), solver_->particles());
  }
  output_->flush();
  output_->write_summary(summary(r, !fault.empty()    ? "error"
                                    : stopped_by != 0 ? "interrupted"
                                                      : "ok"));
  return r;
}

template class Simulation<2>;
template class Simulation<3>;

namespace {

bool non_empty_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && !fs::is_empty(p, ec);
}

template <int Dim>
int run_dim(const SceneConfig& scene, RunOptions options, const fs::path& checkpoint) {
  // Build everything first: a scene that fails here (no fluid node, a bad
  // body) must leave an existing output folder as it was, even with --force.
  Simulation<Dim> sim(scene, options);
  if (!checkpoint.empty())
    sim.restore(checkpoint);
  else if (options.force && fs::exists(options.out_dir))
    fs::remove_all(options.out_dir);
  const auto& ps = sim.solver().particles();
  if (!options.quiet)
    std::fprintf(stderr,
                 "floatsph: %s, %dD, %zu fluid + %zu wall + %zu body particles, dp = %g m, h = %g "
                 "m, c0 = %g m/s -> %s\n",
                 scene.name.c_str(), Dim, ps.count(ParticleKind::Fluid),
                 ps.count(ParticleKind::Wall), ps.count(ParticleKind::Body),
                 sim.solver().options().dp, sim.solver().options().h, sim.solver().options().c0,
                 options.out_dir.c_str());
  RunResult r = sim.run();
  // A failed run is an error: its message goes to stderr too (the summary
  // below is on stdout).
  if (r.exit_code != 0) std::fprintf(stderr, "floatsph: %s\n", r.message.c_str());
  const auto& tm = sim.solver().timings();
  const double total = tm.neighbor_search + tm.forces + tm.update + tm.boundary_motion;
  std::printf("%s: %s\n", scene.name.c_str(),
              r.exit_code == 0    ? "finished"
              : r.exit_code > 128 ? "interrupted"
                                  : "FAILED");
  if (!r.message.empty()) std::printf("  %s\n", r.message.c_str());
  if (const OutflowCounts& out = sim.solver().outflow(); out.removed > 0) {
    std::printf("  %ld fluid particles left the domain and were removed (through", out.removed);
    for (int f = 0; f < 2 * Dim; ++f)
      if (out.through[f] > 0) std::printf(" %s: %ld", outflow_face_name(Dim, f), out.through[f]);
    std::printf(")\n");
  }
  std::printf("  simulated %.6g s in %ld steps, %.2f s wall, %.3g particle-steps/s on %d threads\n",
              r.sim_time, r.steps, r.wall_seconds, r.particle_steps_per_second,
              options.threads > 0 ? options.threads : omp_get_max_threads());
  if (total > 0)
    std::printf(
        "  time split: neighbour search %.0f%%, forces %.0f%%, update %.0f%%, body shells %.0f%%, "
        "other %.1f s\n",
        100 * tm.neighbor_search / total, 100 * tm.forces / total, 100 * tm.update / total,
        100 * tm.boundary_motion / total, std::max(0.0, r.wall_seconds - total));
  std::printf("  outputs in %s\n", options.out_dir.c_str());
  return r.exit_code;
}

template <int Dim>
int check_dim(const SceneConfig& scene, const RunOptions& options) {
  Simulation<Dim> sim(scene, options);
  auto& s = sim.solver();
  // The loader has checked it against time.dt_min (configs/validate_resolution).
  const Real dt = estimated_first_dt(scene);
  std::printf("%s: %dD scene is valid\n", scene.name.c_str(), Dim);
  std::printf("  particles: %zu fluid, %zu wall, %zu body (%zu in all)\n",
              sim.count(ParticleKind::Fluid), sim.count(ParticleKind::Wall),
              sim.count(ParticleKind::Body), s.particles().size());
  std::printf("  dp = %g m, h = %g m, sound speed c0 = %g m/s\n", s.options().dp, s.options().h,
              s.options().c0);
  std::printf("  estimated dt = %.3g s, about %.3g steps to t = %g s\n", dt, scene.time.end / dt,
              scene.time.end);
  std::printf("  estimated memory: %.1f MiB\n", sim.memory_estimate() / 1048576.0);
  if (const auto* flume = sim.flume(); flume && scene.waves.enabled) {
    const nlohmann::ordered_json w = flume->summary();
    if (w.at("period").is_number())
      std::printf(
          "  waves: %s, H = %g m, T = %g s, h = %g m: L = %.4g m, kh = %.3f, H/L = %.4f, "
          "stroke %.4g m\n",
          w.at("type").get<std::string>().c_str(), w.at("height").get<double>(),
          w.at("period").get<double>(), w.at("depth").get<double>(),
          w.at("wavelength").get<double>(), w.at("kh").get<double>(),
          w.at("steepness").get<double>(), w.at("stroke").get<double>());
    else
      std::printf("  waves: %s, stroke from %s\n", w.at("type").get<std::string>().c_str(),
                  scene.waves.file.c_str());
  }
  return 0;
}

}  // namespace

int run_scene(const RunOptions& options_in) {
  RunOptions options = options_in;
  SceneConfig scene;
  try {
    scene = load_scene(options.scene_file.string(), options.overrides);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "floatsph: %s\n", e.what());
    return 2;
  }
  fs::path checkpoint;
  if (!options.restart_dir.empty()) {
    // The restarted run continues in the folder of the checkpointed one.
    if (!options.out_dir.empty()) {
      std::fprintf(
          stderr,
          "floatsph: --restart continues in the folder of the checkpointed run; drop --out\n");
      return 2;
    }
    try {
      const CheckpointLocation loc = locate_checkpoint(options.restart_dir);
      options.out_dir = loc.out_dir;
      checkpoint = loc.file;
    } catch (const CheckpointError& e) {
      std::fprintf(stderr, "floatsph: %s\n", e.what());
      return 2;
    }
  }
  if (options.out_dir.empty()) options.out_dir = fs::path("out") / scene.name;
  {
    std::error_code ec;
    if (fs::exists(options.out_dir, ec) && !fs::is_directory(options.out_dir, ec)) {
      std::fprintf(stderr, "floatsph: the output path %s exists and is not a folder\n",
                   options.out_dir.c_str());
      return 2;
    }
  }
  if (checkpoint.empty() && non_empty_dir(options.out_dir) && !options.force) {
    std::fprintf(
        stderr,
        "floatsph: the output folder %s exists and is not empty; use --force to overwrite it\n",
        options.out_dir.c_str());
    return 2;
  }
  for (const std::string& w : scene.warnings)
    std::fprintf(stderr, "floatsph: warning: %s\n", w.c_str());
  try {
    install_stop_handlers();
    return scene.dimension == 2 ? run_dim<2>(scene, options, checkpoint)
                                : run_dim<3>(scene, options, checkpoint);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "floatsph: %s\n", e.what());
    return 2;
  } catch (const CheckpointError& e) {
    std::fprintf(stderr, "floatsph: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "floatsph: error: %s\n", e.what());
    return 1;
  }
}

int check_scene(const RunOptions& options) {
  try {
    SceneConfig scene = load_scene(options.scene_file.string(), options.overrides);
    for (const std::string& w : scene.warnings)
      std::fprintf(stderr, "floatsph: warning: %s\n", w.c_str());
    return scene.dimension == 2 ? check_dim<2>(scene, options) : check_dim<3>(scene, options);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "floatsph: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "floatsph: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace floatsph
