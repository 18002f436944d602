#include "coupling/run_output.h"

#include <cstdio>

namespace floatsph {

namespace fs = std::filesystem;

const std::vector<std::string>& RunOutput::body_columns() {
  static const std::vector<std::string> c{"t",  "body", "x",  "y",  "z",  "qw", "qx",
                                          "qy", "qz",   "vx", "vy", "vz", "wx", "wy",
                                          "wz", "fx",   "fy", "fz", "mx", "my", "mz"};
  return c;
}

const std::vector<std::string>& RunOutput::mooring_columns() {
  static const std::vector<std::string> c{"t",       "line", "body", "tension",
                                          "stretch", "fx",   "fy",   "fz"};
  return c;
}

static std::vector<std::string> with_time(std::vector<std::string> names) {
  names.insert(names.begin(), "t");
  return names;
}

RunOutput::RunOutput(fs::path dir, std::vector<std::string> probe_names, bool with_bodies,
                     bool with_moorings, bool particles, VtuOptions vtu)
    : dir_(std::move(dir)),
      probes_(with_time(std::move(probe_names))),
      bodies_(body_columns()),
      moorings_(mooring_columns()),
      with_bodies_(with_bodies),
      with_moorings_(with_moorings),
      particles_(particles),
      vtu_(vtu) {
  fs::create_directories(dir_);
  if (particles_) {
    fs::create_directories(dir_ / "particles");
    pvd_ = std::make_unique<PvdCollection>(dir_ / "particles.pvd");
  }
}

template <int Dim>
void RunOutput::snapshot(double t, const ParticleSet<Dim>& ps) {
  if (!particles_) return;
  char name[64];
  std::snprintf(name, sizeof name, "particles_%05d.vtu", snapshots_++);
  VtuOptions o = vtu_;
  o.time = t;
  write_vtu<Dim>(dir_ / "particles" / name, ps, o);
  pvd_->add(t, std::string("particles/") + name);
}

void RunOutput::flush() const {
  probes_.flush(dir_ / "probes.csv");
  if (with_bodies_) bodies_.flush(dir_ / "bodies.csv");
  if (with_moorings_) moorings_.flush(dir_ / "moorings.csv");
}

void RunOutput::write_summary(const nlohmann::ordered_json& summary) const {
  write_json_file(dir_ / "summary.json", summary);
}

void RunOutput::save_state(BinaryWriter& out) const {
  for (const CsvSeries* c : {&probes_, &bodies_, &moorings_}) {
    out.put<std::uint64_t>(c->row_count());
    out.put_string(c->text());
  }
  out.put<std::int32_t>(snapshots_);
  const std::vector<PvdEntry> none;
  const std::vector<PvdEntry>& entries = pvd_ ? pvd_->entries() : none;
  out.put<std::uint64_t>(entries.size());
  for (const PvdEntry& e : entries) {
    out.put(e.time);
    out.put_string(e.file);
  }
}

void RunOutput::restore_state(BinaryReader& in) {
  for (CsvSeries* c : {&probes_, &bodies_, &moorings_}) {
    const auto rows = static_cast<std::size_t>(in.get<std::uint64_t>());
    try {
      c->restore(in.get_string(), rows);
    } catch (const std::invalid_argument&) {
      throw BinaryFormatError("a saved table has other columns than this scene's");
    }
  }
  snapshots_ = in.get<std::int32_t>();
  const std::uint64_t count = in.get<std::uint64_t>();
  if (count > in.remaining() / sizeof(double)) throw BinaryFormatError("truncated data");
  std::vector<PvdEntry> entries(count);
  for (PvdEntry& e : entries) {
    e.time = in.get<double>();
    e.file = in.get_string();
  }
  if (pvd_) {
    pvd_->restore(std::move(entries));
    pvd_->write();  // the collection as at the checkpoint
  }
}

template void RunOutput::snapshot<2>(double, const ParticleSet<2>&);
template void RunOutput::snapshot<3>(double, const ParticleSet<3>&);

}  // namespace floatsph
