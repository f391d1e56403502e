description: >-
  Figs. 10-11 rebuilt on a random medium (issue 17): the same ground, back wall, toe wall,
  slope and Table 4 sets as fig10_irregular, but the medium is a seeded random packing of
  polydisperse disks (r from 0.2 to 0.3 m) cut into 22 Voronoi regions, each one CDE,
  instead of a hexagonal lattice cut by region growing.
# Choices:
# - the box of the lattice medium ([-0.25, 5.0] x [0.5, 6.1] m, as the 10 x 13 lattice of
#   r = 0.25 m fills it), packed to a fraction of 0.78 (the lattice's is 0.91), 114
#   disks against the lattice's 130;
# - 22 Voronoi cells, as fig10_irregular's 22 CDEs; pore-springs within 0.02 m of contact
#   (the packing leaves small gaps where the lattice touches), inside cells and between
#   them; no single elements beyond the strays the cut leaves (see `edem check`).
time: {dt: 5.0e-5, end: 4.0}
output: {series_interval: 0.01, frame_interval: 0.25}
gravity: {magnitude: 9.81, slope_deg: 30}
materials:
  table4: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 4.5e7, k_ps: 2.25e7, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1.0e6, mu: 1.0}
  between: {k_pn: 4.5e5, k_ps: 2.25e5, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 1.0e4, mu: 1.0}
generators:
  - element_line: {from: [-0.25, 0], to: [38.75, 0], r: 0.5, material: table4, group: ground}
  - element_line: {from: [-0.75, 0.75], to: [-0.75, 7.75], r: 0.5, material: table4,
                   group: back_wall}
  - random_packing: {box: [[-0.25, 0.5], [5.0, 6.1]], radii: {range: [0.2, 0.3]},
                     fraction: 0.78, seed: 7, material: table4, group: medium,
                     regions: {voronoi: 22, seed: 7, bond_gap: 0.02}}
planar_walls:
  - {type: segment, from: [20, 0], to: [20, 10], material: table4}  # toe wall downslope, 10 m high
pore_springs:
  - {pairs: same_cde, gap: 0.02, set: inside}
  - {pairs: different_cde, gap: 0.02, set: between}
