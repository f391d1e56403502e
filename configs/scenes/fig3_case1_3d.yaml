description: >-
  Fig. 3 case 1 in 3-D (Table 1): a bonded column of spheres whose base is bonded to the
  ground, 5 G horizontal acceleration on the single top element (m = 78.5 kg), gravity on.
# Choices the paper leaves open (READING.md), as in 2-D (fig3_case1.yaml) with spheres:
# - r = 0.5 m, rho = 150 kg/m^3 so that the top sphere's m = 78.5 kg as in the paper;
# - the column: the 2-D column of spheres, 3 wide, 1 deep and 6 high (simple cubic), plus
#   one top element resting on the middle one; all 19 are one CDE (label 0): the 2-D
#   model with spheres, so that the two columns compare directly;
# - the ground: a plane of wall elements under it, bonded to the column's base;
# - k_pb and k_pt: the circular-bond defaults; the run lasts 3 s.
dimension: 3
time: {dt: 5.0e-4, end: 3.0}
output: {series_interval: 0.01, frame_interval: 0.1}
gravity: {magnitude: 9.81}
materials:
  table1: {rho: 150, k_en: 3.0e5, k_es: 1.5e5, eta_en: 2.0e2, eta_es: 1.0e2, mu: 1.0}
pore_spring_sets:
  table1: {k_pn: 3.0e5, k_ps: 1.5e5, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
elements:
  - {id: 1000, x: [1, 0, 7], r: 0.5, material: table1, group: top, cde: 0}
generators:
  - element_plane: {origin: [-3, -2, 0], edges: [[8, 0, 0], [0, 4, 0]], r: 0.5,
                    material: table1, group: ground}
  - lattice: {origin: [0, 0, 1], nx: 3, ny: 1, nz: 6, r: 0.5, material: table1,
              group: column, cde: 0}
pore_springs:
  - {pairs: same_cde, set: table1}
  - {pairs: any, groups: [column, ground], set: table1}
loads:
  - {group: top, acceleration: [49.05, 0, 0]}
