# Resolved by edem from configs/scenes/lab_ucs.yaml --set time.end=6 --set generators.0.random_packing.seed=7
# (fnv1a64:1c7d42236e7d5899). Every parameter is written out; `edem run` on this file repeats the run.
description: "Virtual laboratory: unconfined compression (UCS) of the lab_biaxial specimen of Table 4's medium: sigma_3 = 0, no side walls; the top platen moves in at a constant rate to the peak (the UCS) and past it."
time: {dt: 0.00025, end: 6, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.05, frame_interval: 1.5, vtk: false, contacts: false}
damping: {translational: 2, rotational: 0}
materials:
  table4: {rho: 2500, k_en: 9e+07, k_es: 4.5e+07, eta_en: 3000, eta_es: 700, mu: 1}
pore_spring_sets:
  inside: {k_pn: 4.5e+07, k_ps: 22500000, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1e+06, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
  between: {k_pn: 450000, k_ps: 225000, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 10000, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
generators:
  - random_packing: {box: [[0, 0], [9, 16]], radii: {range: [0.2, 0.3]}, fraction: 0.8, seed: 7, material: table4, group: specimen, regions: {voronoi: 100, seed: 7, bond_gap: 0.02}}
pore_springs:
  - {pairs: same_cde, gap: 0.02, set: inside}
  - {pairs: different_cde, gap: 0.02, set: between}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: table4, mu: 0}
  - {type: plane, point: [0, 16], normal: [0, -1], material: table4, mu: 0}
moving_walls:
  - {name: bottom, planar_wall: 0, velocity: 0, area: 9}
  - {name: top, planar_wall: 1, velocity: 0.05, area: 9}
measure:
  region: {box: [[0, 0], [9, 16]]}
  strains: {axial: [top, bottom]}
dimension: 2
gravity:
  vector: [0, 0]
neighbor:
  skin: 0.06235110693579034
stability:
  energy_growth: 0.5
  overlap_tolerance: 0.01
  max_overlap: 0.5
  check_every: 10
perturb:
  seed: 0
  amplitude: 0
