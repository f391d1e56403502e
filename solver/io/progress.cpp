#include "io/progress.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>

namespace edem {

namespace {

std::string clock_text(double seconds) {
  const auto s = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lld:%02lld", s / 60, s % 60);
  return buf;
}

}  // namespace

Progress::Progress(std::ostream& log, bool terminal, std::int64_t total_steps, double dt,
                   double pipe_interval)
    : log_(log),
      terminal_(terminal),
      total_(total_steps),
      dt_(dt),
      interval_(terminal ? 0.25 : pipe_interval),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::report(std::int64_t steps, bool last) {
  const auto now = std::chrono::steady_clock::now();
  if (start_steps_ < 0) start_steps_ = steps;  // a resumed run starts part way
  if (!last && std::chrono::duration<double>(now - last_).count() < interval_) return;
  if (last && !drawn_) return;  // a run shorter than one interval prints nothing
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(steps - start_steps_) / elapsed : 0.0;
  const double left = rate > 0 ? static_cast<double>(total_ - steps) / rate : 0.0;
  char line[160];
  std::snprintf(line, sizeof line, "edem: %5.1f %% of %g s simulated, %.3g steps/s, %s left",
                total_ ? 100.0 * static_cast<double>(steps) / static_cast<double>(total_) : 100.0,
                static_cast<double>(total_) * dt_, rate, clock_text(left).c_str());
  if (terminal_)
    log_ << '\r' << line << "\033[K" << (last ? "\n" : "") << std::flush;
  else
    log_ << line << '\n' << std::flush;
  drawn_ = true;
}

void Progress::finish(std::int64_t steps) {
  if (terminal_) report(steps, true);
}

}  // namespace edem
