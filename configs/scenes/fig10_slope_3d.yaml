description: >-
  Figs. 10-11 in 3-D (Table 4): about 10,000 spherical elements cut into irregular CDEs
  of 3 to 11 spheres and single spheres, with pore-springs inside CDEs and (weaker)
  between CDEs, released on a 30-degree slope in a flume.
# Choices the paper leaves open (READING.md), as in 2-D (fig10_irregular.yaml) with spheres:
# - r = 0.125 m; the medium is a 20 x 20 x 25 FCC lattice (5 m x 4.3 m x 5.1 m) cut into
#   1,300 CDEs and 900 single elements by the seeded region growing (seed 7);
# - the slope: a level model under gravity tilted by 30 degrees (downslope = +x);
# - the ground: a plane of wall elements of r = 0.25 m (twice the medium's, as in 2-D, so
#   that a resting sphere is held); a back wall of wall elements upslope; two smooth
#   planar side walls (a flume); a planar toe wall at x = 25 m stops the debris;
# - 2 s of motion.
dimension: 3
time: {dt: 5.0e-5, end: 2.0}
output: {series_interval: 0.01, frame_interval: 0.25}
gravity: {magnitude: 9.81, slope_deg: 30}
materials:
  table4: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
  smooth: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 0.0}
pore_spring_sets:
  inside: {k_pn: 4.5e7, k_ps: 2.25e7, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1.0e6, mu: 1.0}
  between: {k_pn: 4.5e5, k_ps: 2.25e5, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 1.0e4, mu: 1.0}
generators:
  - element_plane: {origin: [-0.5, -0.5, -0.25], edges: [[26, 0, 0], [0, 5.5, 0]], r: 0.25,
                    material: table4, group: ground}
  - element_plane: {origin: [-0.75, -0.5, 0.25], edges: [[0, 5.5, 0], [0, 0, 5.5]], r: 0.25,
                    material: table4, group: back_wall}
  - irregular_blocks: {origin: [0, 0, 0.125], nx: 20, ny: 20, nz: 25, r: 0.125, pattern: fcc,
                       cdes: 1300, sizes: [3, 11], singles: 900, seed: 7, material: table4,
                       group: medium}
planar_walls:
  - {type: plane, point: [0, -0.25, 0], normal: [0, 1, 0], material: smooth}
  - {type: plane, point: [0, 4.75, 0], normal: [0, -1, 0], material: smooth}
  - {type: plane, point: [25, 0, 0], normal: [-1, 0, 0], material: table4}  # toe wall
pore_springs:
  - {pairs: same_cde, set: inside}
  - {pairs: different_cde, set: between}
