// The throughput benchmark's scene (bench/bench_settling.cpp), shared with the tests that
// hold the vector loops to the scalar ones: a dense hexagonal lattice of touching r = 0.1 m
// elements settling under gravity on a planar floor (Table 3 element-springs), with or
// without pore-springs between all touching elements.
#pragma once

#include <string>

namespace edem::test {

inline std::string settling_lattice_yaml(int side, bool bonded) {
  std::string yaml = R"(
time: {dt: 1.0e-4, end: 1.0}
gravity: {magnitude: 9.81}
materials:
  rock: {rho: 2500, k_en: 6.0e7, k_es: 1.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  bond: {k_pn: 1.2e7, k_ps: 3.0e6, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
generators:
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

}  // namespace edem::test
