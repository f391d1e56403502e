description: >-
  Fig. 2: an EDEM model going from a continuous to a fully discrete medium: one bonded
  block dropped onto the ground breaks its pore-springs and falls apart into elements.
# Choices the paper leaves open: a 12 x 8 hexagonal block of r = 0.25 m elements, all one
# CDE, bonded with Table 4's between-CDE pore-springs (the weak set) and Table 4's
# element-springs, dropped from 2 m onto a planar floor; 3 s.
time: {dt: 5.0e-5, end: 3.0}
output: {series_interval: 0.01, frame_interval: 0.25}
gravity: {magnitude: 9.81}
materials:
  table4: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  weak: {k_pn: 4.5e5, k_ps: 2.25e5, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 1.0e4, mu: 1.0}
generators:
  - lattice: {origin: [0.25, 2.25], nx: 12, ny: 8, r: 0.25, pattern: hexagonal,
              material: table4, group: block, cde: true}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: table4}
pore_springs:
  - {pairs: same_cde, set: weak}
