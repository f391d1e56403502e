// Checkpoint files: the exact bytes of a run's dynamic state (doubles as stored, so a
// resumed run continues bit for bit). A checkpoint is for the binary that wrote it: it
// starts with a format tag and the build's git commit, and a reader refuses any other.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace edem {

class CheckpointWriter {
 public:
  explicit CheckpointWriter(std::ostream& out) : out_(out) {}
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_standard_layout_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  // Element types are plain aggregates of numbers (Eigen's fixed-size vectors included).
  template <class T, class A>
  void vec(const std::vector<T, A>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    out_.write(reinterpret_cast<const char*>(v.data()),
               static_cast<std::streamsize>(v.size() * sizeof(T)));
  }
  void str(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }

 private:
  std::ostream& out_;
};

class CheckpointReader {
 public:
  explicit CheckpointReader(std::istream& in) : in_(in) {}
  template <class T>
  void pod(T& v) {
    static_assert(std::is_standard_layout_v<T>);
    read(reinterpret_cast<char*>(&v), sizeof(T));
  }
  template <class T>
  T pod() {
    T v;
    pod(v);
    return v;
  }
  // `expected`: the size the scene implies (a checkpoint of another scene is refused).
  template <class T, class A>
  void vec(std::vector<T, A>& v, std::uint64_t limit) {
    const auto n = pod<std::uint64_t>();
    if (n > limit) throw std::runtime_error("checkpoint does not match the scene");
    v.resize(n);
    read(reinterpret_cast<char*>(v.data()), n * sizeof(T));
  }
  std::string str(std::uint64_t limit = std::uint64_t{1} << 34) {
    const auto n = pod<std::uint64_t>();
    if (n > limit) throw std::runtime_error("checkpoint is corrupt (string length)");
    std::string s(n, '\0');
    read(s.data(), n);
    return s;
  }

 private:
  void read(char* p, std::uint64_t n) {
    in_.read(p, static_cast<std::streamsize>(n));
    if (static_cast<std::uint64_t>(in_.gcount()) != n)
      throw std::runtime_error("checkpoint is truncated");
  }
  std::istream& in_;
};

}  // namespace edem
