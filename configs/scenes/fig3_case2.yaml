description: >-
  Fig. 3 case 2 (Table 1): the same column, not connected to anything, an impulsive
  10 G horizontal acceleration on the top element, no gravity (a space structure): it
  flies and spins as one body.
# Choices the paper leaves open: the column of case 1 (3 x 6 + 1 top element, r = 0.5 m,
# one CDE); the pulse lasts 0.25 s from t = 0 (impulse 78.5 kg x 98.1 m/s^2 x 0.25 s
# = 1926 N s: enough to topple the column in case 3); the run lasts 5 s.
time: {dt: 5.0e-4, end: 5.0}
output: {series_interval: 0.01, frame_interval: 0.25}
materials:
  table1: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, eta_en: 2.0e2, eta_es: 1.0e2, mu: 1.0}
pore_spring_sets:
  table1: {k_pn: 3.0e5, k_ps: 1.5e5, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
elements:
  - {id: 1000, x: [1, 7], r: 0.5, material: table1, group: top, cde: 0}
generators:
  - lattice: {origin: [0, 1], nx: 3, ny: 6, r: 0.5, material: table1, group: column, cde: 0}
pore_springs:
  - {pairs: same_cde, set: table1}
loads:
  - {group: top, acceleration: [98.1, 0], from: 0, until: 0.25}
