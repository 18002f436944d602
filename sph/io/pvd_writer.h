// ParaView collection file (particles.pvd) listing the snapshots in time.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace floatsph {

struct PvdEntry {
  double time;
  std::string file;  // relative to the folder of the .pvd file
};

class PvdCollection {
 public:
  explicit PvdCollection(std::filesystem::path pvd_path) : path_(std::move(pvd_path)) {}

  // Remembers the snapshot and rewrites the .pvd file atomically.
  void add(double time, std::string relative_file);

  const std::vector<PvdEntry>& entries() const { return entries_; }
  const std::filesystem::path& path() const { return path_; }

  // The .pvd file's text; entries in the order they were added.
  std::string to_string() const;

  // Replaces the entries (a checkpoint's) without writing the file.
  void restore(std::vector<PvdEntry> entries) { entries_ = std::move(entries); }

  // Rewrites the .pvd file atomically (add does this already).
  void write() const;

 private:
  std::filesystem::path path_;
  std::vector<PvdEntry> entries_;
};

}  // namespace floatsph
