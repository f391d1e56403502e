# A dense hexagonal lattice of 10,000 unbonded elements settling under gravity on a
# planar floor: the throughput reference scene (no pore-springs, no wall elements).
description: 10,000 elements settling under gravity (Table 3 element-springs)
time: {dt: 1.0e-4, end: 0.2}
output: {series_interval: 0.01, frame_interval: 0.1}
gravity: {magnitude: 9.81}
materials:
  rock: {rho: 2500, k_en: 6.0e7, k_es: 1.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
generators:
  - lattice: {origin: [0.1, 0.1], nx: 100, ny: 100, r: 0.1, spacing: 0.2002, pattern: hexagonal, material: rock}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: rock}
