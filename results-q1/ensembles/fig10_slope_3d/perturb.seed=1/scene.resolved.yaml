# Resolved by edem from configs/scenes/fig10_slope_3d.yaml --set time.end=0.02 --set output.frame_interval=0.005 --set perturb.seed=1 --set perturb.amplitude=1e-05
# (fnv1a64:9002c754566e01cf). Every parameter is written out; `edem run` on this file repeats the run.
description: "Figs. 10-11 in 3-D (Table 4's ratios): 2,560 spherical elements cut into 330 irregular CDEs of 3 to 11 spheres and 230 single spheres, with pore-springs inside CDEs and (weaker) between CDEs, released on a 30-degree slope in a flume."
dimension: 3
time: {dt: 1e-04, end: 0.02, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.01, frame_interval: 0.005, vtk: false, contacts: false}
gravity:
  vector: [4.904999999999999, 0, -8.495709211125344]
materials:
  table4: {rho: 2500, k_en: 7300000, k_es: 3650000, eta_en: 175, eta_es: 41, mu: 1}
  smooth: {rho: 2500, k_en: 7300000, k_es: 3650000, eta_en: 175, eta_es: 41, mu: 0}
pore_spring_sets:
  inside: {k_pn: 3650000, k_ps: 1825000, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 41000, mu: 1, k_pb: auto, k_pt: auto, eta_pr: 0, element_springs: true}
  between: {k_pn: 36500, k_ps: 18250, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 410, mu: 1, k_pb: auto, k_pt: auto, eta_pr: 0, element_springs: true}
generators:
  - element_plane: {origin: [-0.5, -0.5, -0.25], edges: [[26, 0, 0], [0, 2.75, 0]], r: 0.25, material: table4, group: ground}
  - element_plane: {origin: [-0.75, -0.5, 0.25], edges: [[0, 2.75, 0], [0, 0, 4.5]], r: 0.25, material: table4, group: back_wall}
  - irregular_blocks: {origin: [0, 0, 0.125], nx: 16, ny: 8, nz: 20, r: 0.125, pattern: fcc, cdes: 330, sizes: [3, 11], singles: 230, seed: 7, material: table4, group: medium}
planar_walls:
  - {type: plane, point: [0, -0.25, 0], normal: [0, 1, 0], material: smooth}
  - {type: plane, point: [0, 2.0, 0], normal: [0, -1, 0], material: smooth}
  - {type: rectangle, corner: [20, -0.25, 0], edges: [[0, 2.25, 0], [0, 0, 6]], material: table4}
pore_springs:
  - {pairs: same_cde, set: inside}
  - {pairs: different_cde, set: between}
perturb:
  seed: 1
  amplitude: 1e-05
damping:
  translational: 0
  rotational: 0
neighbor:
  skin: 0.03584221926024658
stability:
  energy_growth: 0.5
  overlap_tolerance: 0.01
  max_overlap: 0.5
  check_every: 10
