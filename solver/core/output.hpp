// Output files are written under a temporary name and renamed into place only when the
// run has finished: a reader sees the previous complete outputs or the new ones, never
// half a file. Numbers are printed in their shortest round-trip form, so the same run
// gives the same bytes.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace edem {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::ostream& out() { return stream_; }
  // The bytes written so far, flushed to the temporary file (for checkpoints).
  const std::filesystem::path& flushed() {
    stream_.flush();
    return temp_;
  }
  void commit();

 private:
  std::filesystem::path final_, temp_;
  std::ofstream stream_;
  bool committed_ = false;
};

// Shortest decimal form that reads back to the same double.
std::string num(double v);

// A time on the step grid, t = n dt, written as the exact decimal product of n and dt's
// shortest form: 33000 steps of 2.5e-05 s are "0.825", where num(n * dt) would give
// "0.8250000000000001". A time off the grid is written by num().
std::string num_time(double t, double dt);

// A JSON string literal.
std::string json_string(const std::string& s);

}  // namespace edem
