# Resolved by edem from configs/scenes/fig10_voronoi.yaml --set time.end=0.5 --set output.frame_interval=0.1 --set perturb.seed=1 --set perturb.amplitude=1e-05
# (fnv1a64:440579f3d6c82258). Every parameter is written out; `edem run` on this file repeats the run.
description: "Figs. 10-11 rebuilt on a random medium (issue 17): the same ground, back wall, toe wall, slope and Table 4 sets as fig10_irregular, but the medium is a seeded random packing of polydisperse disks (r from 0.2 to 0.3 m) cut into 22 Voronoi regions, each one CDE, instead of a hexagonal lattice cut by region growing."
time: {dt: 5e-05, end: 0.5, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.01, frame_interval: 0.1, vtk: false, contacts: false}
gravity:
  vector: [4.904999999999999, -8.495709211125344]
materials:
  table4: {rho: 2500, k_en: 9e+07, k_es: 4.5e+07, eta_en: 3000, eta_es: 700, mu: 1}
pore_spring_sets:
  inside: {k_pn: 4.5e+07, k_ps: 22500000, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1e+06, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
  between: {k_pn: 450000, k_ps: 225000, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 10000, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
generators:
  - element_line: {from: [-0.25, 0], to: [38.75, 0], r: 0.5, material: table4, group: ground}
  - element_line: {from: [-0.75, 0.75], to: [-0.75, 7.75], r: 0.5, material: table4, group: back_wall}
  - random_packing: {box: [[-0.25, 0.5], [5.0, 6.1]], radii: {range: [0.2, 0.3]}, fraction: 0.78, seed: 7, material: table4, group: medium, regions: {voronoi: 22, seed: 7, bond_gap: 0.02}}
planar_walls:
  - {type: segment, from: [20, 0], to: [20, 10], material: table4}
pore_springs:
  - {pairs: same_cde, gap: 0.02, set: inside}
  - {pairs: different_cde, gap: 0.02, set: between}
perturb:
  seed: 1
  amplitude: 1e-05
dimension: 2
damping:
  translational: 0
  rotational: 0
neighbor:
  skin: 0.08145510448604566
stability:
  energy_growth: 0.5
  overlap_tolerance: 0.01
  max_overlap: 0.5
  check_every: 10
