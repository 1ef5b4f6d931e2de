#pragma once
// A ParaView collection file (.pvd) listing the snapshots of a run with their times, so that
// ParaView opens the whole series as one time-dependent dataset.
#include <filesystem>
#include <string>
#include <vector>

namespace houle {

class PvdSeries {
public:
  struct Entry {
    double time;
    std::string file; ///< relative to the directory of the .pvd file
  };

  /// Starts a new, empty series and writes it at once (so the .pvd is valid from the start);
  /// an existing file at `pvd_path` is replaced. Throws IoError.
  explicit PvdSeries(std::filesystem::path pvd_path);

  /// Reopens a series written by this class for a restart at `restart_time`: datasets with a
  /// time greater than `restart_time` are dropped and the file is rewritten. Throws IoError if
  /// the file cannot be read or is not in the format this class writes.
  static PvdSeries resume(std::filesystem::path pvd_path, double restart_time);

  /// Recreates a series from its entries (a checkpoint's) and writes it. Throws IoError.
  static PvdSeries restore(std::filesystem::path pvd_path, std::vector<Entry> entries) {
    return PvdSeries(std::move(pvd_path), std::move(entries));
  }

  /// Adds a dataset and rewrites the .pvd atomically. `relative_vtu_name` is relative to the
  /// directory of the .pvd (ParaView resolves it so), e.g. "particles_000012.vtu".
  void add(double time, const std::string& relative_vtu_name);

  const std::vector<Entry>& entries() const { return entries_; }
  const std::filesystem::path& path() const { return path_; }

private:
  PvdSeries(std::filesystem::path pvd_path, std::vector<Entry> entries);
  void write() const;

  std::filesystem::path path_;
  std::vector<Entry> entries_;
};

/// A collection of two parts per instant (docs/running.md, "The tank in ParaView"): part 0 the
/// particles of `particles`, part 1 the file `walls[k]` at the time of particles[k]; written
/// atomically. ParaView opens it as one multiblock data set a time step. Throws IoError.
void write_scene_pvd(const std::filesystem::path& path,
                     const std::vector<PvdSeries::Entry>& particles,
                     const std::vector<std::string>& walls);

} // namespace houle
