description: >-
  Figs. 10-11 in 3-D (Table 4's ratios): 2,560 spherical elements cut into 330 irregular
  CDEs of 3 to 11 spheres and 230 single spheres, with pore-springs inside CDEs and
  (weaker) between CDEs, released on a 30-degree slope in a flume.
# Choices the paper leaves open (READING.md), as in 2-D (fig10_irregular.yaml) with spheres:
# - r = 0.125 m; the medium is a 16 x 8 x 20 FCC lattice (4 m x 1.7 m x 4.1 m) cut into
#   330 CDEs and 230 single elements by the seeded region growing (seed 7): the 2-D
#   medium's shares of CDEs and singles, about a quarter of the spheres of the first
#   3-D scene (10,000), which cost 140 s a run and barely moved in 2 s;
# - Table 4's ratios, not its numbers. Table 4's springs and strengths are those of the
#   2-D medium of disks of r = 0.25 m (490 kg per metre, a weight of 4.8 kN). A sphere of
#   r = 0.125 m weighs 200 N: with Table 4's numbers a between-CDE bond (cohesion 1e4 N)
#   holds 50 of its weights, against 2 in 2-D, and the medium stood. Each stiffness is
#   scaled by the weight per radius (m g / r: 0.0815 of the 2-D disk's), each force (the
#   cohesions) by the weight (0.041) and each dashpot by sqrt(k m) (0.058), so that the
#   static overlaps, the strengths against the weights and the damping ratios are the
#   2-D medium's; the ratios between the sets (k_pn / k_en, between / inside = 1/100,
#   beta 1.5 and 1.005, mu 1) are Table 4's;
# - the slope: a level model under gravity tilted by 30 degrees (downslope = +x);
# - the ground: a plane of wall elements of r = 0.25 m (twice the medium's, as in 2-D, so
#   that a resting sphere is held); a back wall of wall elements upslope; two smooth
#   planar side walls (a flume 2.25 m wide); a toe wall (a planar rectangle 6 m high) at
#   x = 20 m, as in 2-D;
# - 4 s of motion, as in 2-D. dt 1e-4 s is 0.29 of the critical step (edem check).
dimension: 3
time: {dt: 1.0e-4, end: 4.0}
output: {series_interval: 0.01, frame_interval: 0.25}
gravity: {magnitude: 9.81, slope_deg: 30}
materials:
  table4: {rho: 2500, k_en: 7.3e6, k_es: 3.65e6, eta_en: 175, eta_es: 41, mu: 1.0}
  smooth: {rho: 2500, k_en: 7.3e6, k_es: 3.65e6, eta_en: 175, eta_es: 41, mu: 0.0}
pore_spring_sets:
  inside: {k_pn: 3.65e6, k_ps: 1.825e6, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 4.1e4, mu: 1.0}
  between: {k_pn: 3.65e4, k_ps: 1.825e4, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 410, mu: 1.0}
generators:
  - element_plane: {origin: [-0.5, -0.5, -0.25], edges: [[26, 0, 0], [0, 2.75, 0]], r: 0.25,
                    material: table4, group: ground}
  - element_plane: {origin: [-0.75, -0.5, 0.25], edges: [[0, 2.75, 0], [0, 0, 4.5]], r: 0.25,
                    material: table4, group: back_wall}
  - irregular_blocks: {origin: [0, 0, 0.125], nx: 16, ny: 8, nz: 20, r: 0.125, pattern: fcc,
                       cdes: 330, sizes: [3, 11], singles: 230, seed: 7, material: table4,
                       group: medium}
planar_walls:
  - {type: plane, point: [0, -0.25, 0], normal: [0, 1, 0], material: smooth}
  - {type: plane, point: [0, 2.0, 0], normal: [0, -1, 0], material: smooth}
  - {type: rectangle, corner: [20, -0.25, 0], edges: [[0, 2.25, 0], [0, 0, 6]], material: table4}  # toe wall
pore_springs:
  - {pairs: same_cde, set: inside}
  - {pairs: different_cde, set: between}
