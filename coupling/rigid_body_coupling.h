// Couples body shells to a BodyEngine: every coupling interval of N fluid
// steps the fluid wrench, averaged over the interval, goes to the engine,
// which advances and returns poses; within the interval the shells follow
// the rigid motion extrapolated from the pose at the interval's start.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bodies/body_engine.h"
#include "coupling/body_coupling.h"
#include "coupling/body_shell.h"

namespace floatsph {

enum class WrenchMethod { Pairwise, PressureIntegration };

struct Wrench {
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();  // about the centre of mass
};

template <int Dim>
class RigidBodyCoupling final : public BodyCoupling<Dim> {
 public:
  RigidBodyCoupling(std::unique_ptr<BodyEngine> engine, std::vector<std::string> body_names,
                    std::vector<std::string> mooring_names, std::vector<int> mooring_bodies,
                    std::vector<BodyShell> shells, WrenchMethod method, int interval_steps);

  void place_shells(Real t, ParticleSet<Dim>& ps) override;
  void after_fluid_step(Real t, Real dt, const ParticleSet<Dim>& ps,
                        const Derivatives<Dim>& d) override;
  void record(Real t, CsvSeries& bodies, CsvSeries& moorings) const override;
  int body_count() const override { return static_cast<int>(names_.size()); }
  int mooring_count() const override { return static_cast<int>(mooring_names_.size()); }
  double body_seconds() const override { return seconds_; }

  // The fluid wrench on body b over the last fluid step.
  const Wrench& last_wrench(int b) const { return last_[b]; }
  const BodyEngine& engine() const { return *engine_; }
  const BodyShell& shell(int b) const { return shells_[b]; }
  // Computes the fluid wrench on every body from the current derivatives.
  std::vector<Wrench> fluid_wrenches(const ParticleSet<Dim>& ps, const Derivatives<Dim>& d) const;

 private:
  std::unique_ptr<BodyEngine> engine_;
  std::vector<std::string> names_, mooring_names_;
  std::vector<int> mooring_bodies_;
  std::vector<BodyShell> shells_;
  WrenchMethod method_;
  int interval_steps_;
  std::vector<BodyState> start_;  // state at the start of the interval
  Real interval_start_ = 0.0;
  std::vector<Wrench> accumulated_, last_;
  Real accumulated_dt_ = 0.0;
  int steps_in_interval_ = 0;
  double seconds_ = 0.0;
};

}  // namespace floatsph
