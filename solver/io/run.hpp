// Runs a simulation to its end time and writes its outputs into a directory:
// series.csv, frames.csv, breaks.csv, metrics.csv, cdes.csv, elements.csv,
// pore_springs.csv, scene.resolved.yaml, contacts.csv (output.contacts), vtk/
// (output.vtk) and, last, summary.json (docs/scene-reference.md, "Outputs").
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "engine/simulation.hpp"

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
  // Checkpoints into out_dir/checkpoint/ every this many simulated seconds (0: only when
  // stopped by a signal or by stop_at).
  double checkpoint_every = 0;
  // > 0: checkpoint at this simulated time and stop there, with the outputs so far and
  // stopped.json in place of summary.json.
  double stop_at = 0;
  bool resume = false;  // continue from out_dir/checkpoint/ (see read_checkpoint_run)
  // Keep the finished run's final state in out_dir/checkpoint/, so that a later stage can
  // continue it (--resume --set time.end=...); off: a finished run leaves no checkpoint.
  bool final_checkpoint = false;
  // A fresh run removes an earlier run's outputs from out_dir, instead of moving them to
  // out_dir/previous/.
  bool overwrite = false;
};

struct RunResult {
  bool stopped = false;  // ended at stop_at or by a signal: a checkpoint, stopped.json
  bool at_rest = false;  // finished before time.end: the medium came to rest (stop_at_rest)
  std::int64_t steps = 0;
  double wall_seconds = 0;
  double step_seconds = 0;  // of them, in the steps (the rest: outputs and checkpoints)
  double max_balance_error = 0;
  int bodies = 0;
  std::size_t breaks = 0;
};

// A fresh run first moves an earlier run's outputs to out_dir/previous/ (or removes them,
// `overwrite`). Throws StabilityError (and leaves no new outputs) when the run goes
// unstable, and Interrupted (after writing a checkpoint and the outputs so far, with
// stopped.json) when SIGINT or SIGTERM arrived. The outputs appear together at the end:
// summary.json, renamed into place last, marks a finished run.
template <int D>
RunResult run_to_directory(Simulation<D>& sim, const RunOptions& options, std::ostream& log);

// What `edem run --resume DIR` needs to rebuild the run: the options it was started with
// (resolved scene included) and its thread count. Throws std::runtime_error naming the
// problem when DIR holds no usable checkpoint.
struct CheckpointedRun {
  RunOptions options;
  int threads = 1;
  double time = 0;  // the simulated time the checkpoint holds, s
};
CheckpointedRun read_checkpoint_run(const std::filesystem::path& out_dir);

// SIGINT and SIGTERM ask the run loop to checkpoint and stop after the current step.
void install_stop_handlers();

}  // namespace edem
