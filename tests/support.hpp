// Helpers shared by the tests: scenes from inline YAML, and running the edem binary.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "scene/reader.hpp"

namespace edem::test {

// The shipped scenes (configs/scenes/), and the one the run-file tests use.
inline const std::string kScenes = std::string(EDEM_CONFIGS) + "/scenes/";
inline const std::string kFig10 = kScenes + "fig10_irregular.yaml";

// 5 x 5 elements 1 % apart (no contacts) bonded into one CDE by undamped pore-springs
// over the gap: the lattice of the energy and stepping tests.
inline const char* kBondedLattice = R"(
time: {dt: 1.0e-5, end: 1.0}
materials:
  m: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 3.0e5, k_ps: 1.5e5, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
generators:
  - lattice: {origin: [0, 0], nx: 5, ny: 5, r: 0.5, spacing: 1.01, material: m, cde: true}
pore_springs:
  - {pairs: same_cde, gap: 0.02, set: inside}
)";

inline Scene<2> scene_from(const std::string& yaml, const std::vector<std::string>& set = {}) {
  return parse_scene(yaml, "test.yaml", set);
}

// A number as YAML, to the last bit.
inline std::string yaml_number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// An empty, not yet existing directory under the temporary directory, unique per process.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() /
                 ("edem_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

// Two runs in the same state, bit for bit (the same operations in the same order).
template <int D>
void expect_identical(const Simulation<D>& a, const Simulation<D>& b) {
  ASSERT_EQ(a.steps(), b.steps());
  const auto &sa = a.state(), &sb = b.state();
  for (std::size_t i = 0; i < sa.size(); ++i) {
    // Bitwise: the same operations in the same order.
    ASSERT_EQ(sa.x[i], sb.x[i]) << "element " << i;
    ASSERT_EQ(sa.v[i], sb.v[i]) << "element " << i;
    ASSERT_EQ(sa.omega[i], sb.omega[i]) << "element " << i;
    if constexpr (D == 2)
      ASSERT_EQ(sa.rotation[i], sb.rotation[i]) << "element " << i;
    else
      ASSERT_EQ(sa.rotation[i].coeffs(), sb.rotation[i].coeffs()) << "element " << i;
  }
  const auto &ea = a.energy(), &eb = b.energy();
  EXPECT_EQ(ea.kinetic_translational, eb.kinetic_translational);
  EXPECT_EQ(ea.kinetic_rotational, eb.kinetic_rotational);
  EXPECT_EQ(ea.elastic_element, eb.elastic_element);
  EXPECT_EQ(ea.elastic_pore, eb.elastic_pore);
  EXPECT_EQ(ea.dissipated, eb.dissipated);
  EXPECT_EQ(ea.dissipated_rolling, eb.dissipated_rolling);
  EXPECT_EQ(ea.dissipated_twisting, eb.dissipated_twisting);
  EXPECT_EQ(ea.external_work, eb.external_work);
  ASSERT_EQ(a.breaks().size(), b.breaks().size());
  for (std::size_t k = 0; k < a.breaks().size(); ++k)
    EXPECT_EQ(a.breaks()[k].spring, b.breaks()[k].spring);
}

// `scene` run `steps` steps with the vector loops and with the scalar ones, on `threads`:
// the same bits are expected. Returns the vector run's energies.
template <int D>
inline EnergyLedger expect_vector_loops_match(const Scene<D>& scene, int steps, int threads,
                                              int lanes = 4) {
  Simulation<D> vector(scene), scalar(scene);
  scalar.use_simd_kernels(false);
  vector.use_lanes(lanes);
  EXPECT_TRUE(vector.simd_kernels());
  EXPECT_EQ(vector.lanes(), lanes);
  EXPECT_FALSE(scalar.simd_kernels());
  vector.set_threads(threads);
  scalar.set_threads(threads);
  vector.advance(steps);
  scalar.advance(steps);
  expect_identical(vector, scalar);
  return vector.energy();
}

// The discrete beam of a cantilever chain of n bonds of length d under a tip load P
// (test_rotational_bond.cpp derives it): each bond carries the shear P through its
// tangential spring and the moment P d (n - k + 1/2) at its common point through its
// rotational (bending) spring k_rot. Element k's turn and deflection, k = 0 .. n.
struct DiscreteBeam {
  std::vector<double> theta, y;
};
inline DiscreteBeam discrete_beam(int n, double d, double P, double k_rot, double k_ps) {
  DiscreteBeam b{std::vector<double>(n + 1, 0.0), std::vector<double>(n + 1, 0.0)};
  for (int k = 1; k <= n; ++k) {
    b.theta[k] = b.theta[k - 1] + P * d * (n - k + 0.5) / k_rot;
    b.y[k] = b.y[k - 1] + P / k_ps + 0.5 * d * (b.theta[k - 1] + b.theta[k]);
  }
  return b;
}

struct Cli {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

inline Cli run_edem(const std::string& args) {
  Cli r;
  const std::string cmd = std::string(EDEM_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Total linear and angular momentum (about the origin) of the mobile elements.
struct Momentum {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double l = 0;
};
inline Momentum momentum(const State<2>& s) {
  Momentum m;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.wall[i]) continue;
    m.p += s.mass[i] * s.v[i];
    m.l += s.mass[i] * cross(s.x[i], s.v[i]) + s.omega[i] / s.inv_inertia[i];
  }
  return m;
}

}  // namespace edem::test
