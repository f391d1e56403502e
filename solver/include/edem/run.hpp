// Runs a simulation to its end time and writes its outputs into a directory:
// series.csv, frames.csv, breaks.csv, metrics.csv, cdes.csv, elements.csv,
// pore_springs.csv, scene.resolved.yaml, vtk/ (when output.vtk is on) and, last,
// summary.json (see README, "Outputs").
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "edem/simulation.hpp"

namespace edem {

struct RunOptions {
  std::filesystem::path out_dir;
  std::string scene_path;
  std::vector<std::string> overrides;
  bool quiet = false;
  bool terminal = false;      // the log is a terminal: a live progress line
  std::string scene_hash;     // provenance (see ResolvedScene)
  std::string resolved_yaml;  // written as scene.resolved.yaml when not empty
  std::string resolved_json;  // written into summary.json when not empty
};

struct RunResult {
  std::int64_t steps = 0;
  double wall_seconds = 0;
  double max_balance_error = 0;
  int bodies = 0;
  std::size_t breaks = 0;
};

// Throws StabilityError (and leaves no new outputs) when the run goes unstable.
RunResult run_to_directory(Simulation<2>& sim, const RunOptions& options, std::ostream& log);

}  // namespace edem
