description: >-
  Fig. 3 case 1 (Table 1): a bonded column whose base is bonded to the ground, 5 G
  horizontal acceleration on the single top element (m = 78.5 kg), gravity on.
# Choices the paper leaves open (READING.md):
# - r = 0.5 m so that rho = 100 kg/m^3 gives the top element's m = 78.5 kg;
# - the column: 3 elements wide, 6 high (square packing), plus one top element resting
#   on the middle one; all 19 are one CDE (label 0). (2 x 8 is too slender for Table 1's
#   soft springs: under 5 G it bends over past 45 degrees, shape misfit 0.46 m, even with
#   the rotational pore-spring; without it, 0.53 m, as a mechanism);
# - the ground: a line of wall elements under it, bonded to the column's base;
# - the 5 G load is constant from t = 0; the run lasts 3 s.
time: {dt: 5.0e-4, end: 3.0}
output: {series_interval: 0.01, frame_interval: 0.1}
gravity: {magnitude: 9.81}
materials:
  table1: {rho: 100, k_en: 3.0e5, k_es: 1.5e5, eta_en: 2.0e2, eta_es: 1.0e2, mu: 1.0}
pore_spring_sets:
  table1: {k_pn: 3.0e5, k_ps: 1.5e5, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
elements:
  - {id: 1000, x: [1, 7], r: 0.5, material: table1, group: top, cde: 0}
generators:
  - element_line: {from: [-4, 0], to: [5, 0], r: 0.5, material: table1, group: ground}
  - lattice: {origin: [0, 1], nx: 3, ny: 6, r: 0.5, material: table1, group: column, cde: 0}
pore_springs:
  - {pairs: same_cde, set: table1}
  - {pairs: any, groups: [column, ground], set: table1}
loads:
  - {group: top, acceleration: [49.05, 0]}
