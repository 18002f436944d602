// The files of one run, per the output contract in ARCHITECTURE.md:
// probes.csv, bodies.csv, moorings.csv, particles/*.vtu + particles.pvd and
// summary.json, each written whole (temporary file, then rename).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sph/io/binary_stream.h"
#include "sph/io/csv_series.h"
#include "sph/io/json_file.h"
#include "sph/io/pvd_writer.h"
#include "sph/io/vtu_writer.h"
#include "sph/particle_set.h"

namespace floatsph {

class RunOutput {
 public:
  RunOutput(std::filesystem::path dir, std::vector<std::string> probe_names, bool with_bodies,
            bool with_moorings, bool particles, VtuOptions vtu);

  CsvSeries& probes() { return probes_; }
  CsvSeries& bodies() { return bodies_; }
  CsvSeries& moorings() { return moorings_; }
  const std::filesystem::path& dir() const { return dir_; }

  template <int Dim>
  void snapshot(double t, const ParticleSet<Dim>& ps);
  // Rewrites the time-series files whole.
  void flush() const;
  void write_summary(const nlohmann::ordered_json& summary) const;

  // Checkpoint: the rows of the three tables as written (their exact text),
  // the snapshot count and the .pvd entries, so that a restart continues
  // every file exactly where the checkpoint left it (restore_state rewrites
  // particles.pvd as it was then; flush() rewrites the tables).
  void save_state(BinaryWriter& out) const;
  void restore_state(BinaryReader& in);

  static const std::vector<std::string>& body_columns();
  static const std::vector<std::string>& mooring_columns();

 private:
  std::filesystem::path dir_;
  CsvSeries probes_, bodies_, moorings_;
  bool with_bodies_, with_moorings_, particles_;
  VtuOptions vtu_;
  std::unique_ptr<PvdCollection> pvd_;
  int snapshots_ = 0;
};

}  // namespace floatsph
