description: >-
  Fig. 3 case 2 in 3-D (Table 1): the same column of spheres, not connected to anything,
  an impulsive 10 G horizontal acceleration on the top element, no gravity (a space
  structure): it flies and spins as one body.
# Choices the paper leaves open: the column of case 1 in 3-D (3 x 1 x 6 + 1 top sphere,
# r = 0.5 m, one CDE); the pulse lasts 0.25 s from t = 0; the run lasts 5 s.
dimension: 3
time: {dt: 5.0e-4, end: 5.0}
output: {series_interval: 0.01, frame_interval: 0.25}
materials:
  table1: {rho: 150, k_en: 3.0e5, k_es: 1.5e5, eta_en: 2.0e2, eta_es: 1.0e2, mu: 1.0}
pore_spring_sets:
  table1: {k_pn: 3.0e5, k_ps: 1.5e5, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
elements:
  - {id: 1000, x: [1, 0, 7], r: 0.5, material: table1, group: top, cde: 0}
generators:
  - lattice: {origin: [0, 0, 1], nx: 3, ny: 1, nz: 6, r: 0.5, material: table1,
              group: column, cde: 0}
pore_springs:
  - {pairs: same_cde, set: table1}
loads:
  - {group: top, acceleration: [98.1, 0, 0], from: 0, until: 0.25}
