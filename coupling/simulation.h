// The driver of one run: owns the fluid solver, the bodies and the outputs,
// and advances them to the end time.
#pragma once

#include <memory>
#include <string>

#include "configs/scene_config.h"
#include "coupling/body_coupling.h"
#include "coupling/run_diagnostics.h"
#include "coupling/run_options.h"
#include "coupling/run_output.h"
#include "coupling/scene_builder.h"
#include "coupling/wave_flume.h"
#include "sph/fluid_solver.h"

namespace floatsph {

struct RunResult {
  // 0 ok, 1 the run failed (unstable), 2 bad input, 128 + N stopped by
  // signal N (130 SIGINT, 143 SIGTERM) after writing a checkpoint.
  int exit_code = 0;
  std::string message;
  long steps = 0;
  double sim_time = 0.0;
  double wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;
};

template <int Dim>
class Simulation {
 public:
  // Builds particles, bodies and probes. Throws ConfigError on a bad scene.
  Simulation(const SceneConfig& scene, const RunOptions& options);
  ~Simulation();

  // Runs to the end time writing every output; never throws for a run that
  // goes unstable (exit code 1, message says when and where).
  RunResult run();

  // Before run(): continue from a checkpoint file of this scene (particles,
  // bodies, the rows written so far and the output schedule); run() then
  // goes on from the checkpoint's time. Throws CheckpointError.
  void restore(const std::filesystem::path& checkpoint);
  // The resolved scene a checkpoint must match (scene_to_json).
  const std::string& scene_json() const { return scene_json_; }

  FluidSolver<Dim>& solver() { return *solver_; }
  // Null without waves or damping zones.
  const WaveFlume<Dim>* flume() const { return flume_.get(); }
  std::size_t count(ParticleKind k) const { return solver_->particles().count(k); }
  // Memory estimate of the particle data, bytes.
  std::size_t memory_estimate() const;

 private:
  void record(Real t);
  nlohmann::ordered_json summary(const RunResult& r, const std::string& status) const;
  // OUT/checkpoint/state.bin from the state between two steps.
  void write_checkpoint() const;

  // When the next probe row and snapshot are due (part of the checkpoint).
  struct Schedule {
    Real next_probe = 0.0, next_output = 0.0;
  };

  SceneConfig scene_;
  RunOptions options_;
  std::unique_ptr<FluidSolver<Dim>> solver_;
  std::vector<std::unique_ptr<Probe<Dim>>> probes_;
  std::unique_ptr<BodyCoupling<Dim>> bodies_;
  std::unique_ptr<WaveFlume<Dim>> flume_;  // waves and damping zones; null without
  std::unique_ptr<RunOutput> output_;
  std::unique_ptr<RunDiagnostics<Dim>> diagnostics_;  // summary.json's `diagnostics`
  int threads_ = 1;
  Schedule schedule_;
  std::string scene_json_;
  bool restored_ = false;
  std::string restored_output_;  // RunOutput's saved state, applied in run()
};

// Entry points of the command-line program; each returns the exit code.
int run_scene(const RunOptions& options);
int check_scene(const RunOptions& options);

}  // namespace floatsph
