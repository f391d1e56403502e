// The throughput benchmark's scene (bench/bench_settling.cpp), shared with the tests that
// hold the vector loops to the scalar ones: a dense hexagonal lattice of touching r = 0.1 m
// elements settling under gravity on a planar floor (Table 3 element-springs), with or
// without pore-springs between all touching elements.
#pragma once

#include <string>

namespace edem::test {

// The lattices' time step, gravity, Table 3 material and bond set.
inline const char* const kSettlingHead = R"(
time: {dt: 1.0e-4, end: 1.0}
gravity: {magnitude: 9.81}
materials:
  rock: {rho: 2500, k_en: 6.0e7, k_es: 1.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  bond: {k_pn: 1.2e7, k_ps: 3.0e6, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
)";

inline std::string settling_lattice_yaml(int side, bool bonded) {
  std::string yaml = std::string(kSettlingHead) + R"(generators:
  - lattice: {origin: [0.1, 0.1], nx: )" +
                     std::to_string(side) + ", ny: " + std::to_string(side) +
                     R"(, r: 0.1, spacing: 0.2,
               pattern: hexagonal, material: rock, cde: true}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: rock}
)";
  if (bonded) yaml += "pore_springs:\n  - {pairs: same_cde, gap: 0.001, set: bond}\n";
  return yaml;
}

// The 3-D twin: an nx x ny x nz simple cubic lattice of touching r = 0.1 m spheres on a
// floor (bench/bench_settling.cpp's BM_Settling3D builds the same in code); bonded: every
// touching pair.
inline std::string settling_cube_yaml(int nx, int ny, int nz, bool bonded) {
  std::string yaml =
      "dimension: 3" + std::string(kSettlingHead) +
      "generators:\n  - lattice: {origin: [0.1, 0.1, 0.1], nx: " + std::to_string(nx) +
      ", ny: " + std::to_string(ny) + ", nz: " + std::to_string(nz) +
      ", r: 0.1, material: rock, pattern: simple_cubic}\n"
      "planar_walls:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], "
      "material: rock}\n";
  if (bonded) yaml += "pore_springs:\n  - {pairs: any, gap: 0.001, set: bond}\n";
  return yaml;
}

}  // namespace edem::test
