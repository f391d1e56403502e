description: >-
  Figs. 10-11 (Table 4): 130 circular elements and 48 wall elements; 22 irregular CDEs
  of 3 to 11 elements and 19 single elements, on a 30-degree slope, with pore-springs
  inside CDEs and (weaker) between CDEs.
# Choices the paper leaves open (READING.md):
# - r = 0.25 m; the medium is a 10 x 13 hexagonal lattice cut into CDEs by the seeded
#   region-growing partition (irregular_blocks, seed 7);
# - the slope: a level model under gravity tilted by 30 degrees (downslope = +x);
# - 48 wall elements of r = 0.5 m: a 40-element ground (40 m) and an 8-element back wall
#   upslope. Their dips meet an element at 41.8 degrees, more than the slope, so a
#   resting element is held (ground circles of the elements' own size would make dips of
#   exactly 30 degrees: everything at its tipping point). The medium is free on its
#   downslope side and collapses down the slope;
# - a toe wall at x = 20 m (a planar wall segment 10 m high, not a wall element) stops
#   the debris; singles are not bonded; 4 s of motion.
time: {dt: 5.0e-5, end: 4.0}
output: {series_interval: 0.01, frame_interval: 0.25, contacts: true}  # contacts: the force chains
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
  - irregular_blocks: {origin: [0, 0.75], nx: 10, ny: 13, r: 0.25,
                       pattern: hexagonal, cdes: 22, sizes: [3, 11], singles: 19, seed: 7,
                       material: table4, group: medium}
planar_walls:
  - {type: segment, from: [20, 0], to: [20, 10], material: table4}  # toe wall downslope, 10 m high
pore_springs:
  - {pairs: same_cde, set: inside}
  - {pairs: different_cde, set: between}
