// The two ways a run can fail that the user must tell apart: bad input (exit 2) and a
// numerically unstable run (exit 3). Both carry one line saying where and why.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace edem {

// Where in the scene file a value came from, for error messages (1-based; 0 = unknown).
struct SourceMark {
  int line = 0;
  int column = 0;
};

// Where a value came from: the scene file and the value's place in it, or the --set
// argument that gave it (mark unknown).
struct ValueOrigin {
  std::string file;
  SourceMark mark;
};

inline constexpr int kExitBadInput = 2;
inline constexpr int kExitUnstable = 3;

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, SourceMark mark, const std::string& key,
              const std::string& message)
      : std::runtime_error(format(file, mark, key, message)) {}

 private:
  static std::string format(const std::string& file, SourceMark mark, const std::string& key,
                            const std::string& message) {
    std::ostringstream out;
    // A path of any length gives a message of one readable line.
    if (file.size() > 240)
      out << file.substr(0, 120) << "...(" << file.size() << " characters)..."
          << file.substr(file.size() - 80);
    else
      out << file;
    if (mark.line > 0) out << ':' << mark.line << ':' << mark.column;
    out << ": ";
    if (!key.empty()) out << "key '" << key << "': ";
    out << message;
    return out.str();
  }
};

class StabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// SIGINT or SIGTERM stopped a run; a checkpoint was written. Exit 128 + signal.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& message)
      : std::runtime_error(message), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace edem
