description: >-
  Fig. 3 case 3 in 3-D (Table 1): as case 2 with gravity: the column of spheres stands
  free on the ground, the 10 G pulse on its top element topples it, and it hits the ground.
# Choices the paper leaves open: the column and pulse of case 2 in 3-D; the ground is a
# plane of wall elements, not bonded to the column; the run lasts 6 s.
dimension: 3
time: {dt: 5.0e-4, end: 6.0}
output: {series_interval: 0.01, frame_interval: 0.25}
gravity: {magnitude: 9.81}
materials:
  table1: {rho: 150, k_en: 3.0e5, k_es: 1.5e5, eta_en: 2.0e2, eta_es: 1.0e2, mu: 1.0}
pore_spring_sets:
  table1: {k_pn: 3.0e5, k_ps: 1.5e5, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
elements:
  - {id: 1000, x: [1, 0, 7], r: 0.5, material: table1, group: top, cde: 0}
generators:
  - element_plane: {origin: [-3, -2, 0], edges: [[17, 0, 0], [0, 4, 0]], r: 0.5,
                    material: table1, group: ground}
  - lattice: {origin: [0, 0, 1], nx: 3, ny: 1, nz: 6, r: 0.5, material: table1,
              group: column, cde: 0}
pore_springs:
  - {pairs: same_cde, set: table1}
loads:
  - {group: top, acceleration: [98.1, 0, 0], from: 0, until: 0.25}
