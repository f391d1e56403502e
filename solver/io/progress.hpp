// Progress of a run: on a terminal a live line (percent of simulated time, steps per
// second, time left) redrawn a few times a second; in a pipe or a log (Snakemake, a
// cluster job) one line every `pipe_interval` seconds at most, so a long run never looks
// frozen and a short one prints nothing.
#pragma once

#include <chrono>
#include <cstdint>
#include <iosfwd>

namespace edem {

class Progress {
 public:
  Progress(std::ostream& log, bool terminal, std::int64_t total_steps, double dt,
           double pipe_interval = 5.0);
  // Cheap to call every step: the clock is read every 64 steps.
  void update(std::int64_t steps) {
    if ((steps & 63) == 0) report(steps, false);
  }
  void finish(std::int64_t steps);  // ends the terminal line

 private:
  void report(std::int64_t steps, bool last);

  std::ostream& log_;
  bool terminal_;
  std::int64_t total_;
  double dt_, interval_;
  std::chrono::steady_clock::time_point start_, last_;
  std::int64_t start_steps_ = -1;
  bool drawn_ = false;
};

}  // namespace edem
