# Resolved by edem from configs/scenes/lab_biaxial.yaml --set time.end=11 --set generators.0.random_packing.seed=7
# (fnv1a64:7410f91dbae68473). Every parameter is written out; `edem run` on this file repeats the run.
description: "Virtual laboratory: 2-D biaxial compression of the paper's Table 4 medium (a random packing of disks cut into Voronoi CDEs, strong `inside` pore-springs in each CDE and weak `between` ones joining them) between four frictionless planar walls. The sides are servo-confined at sigma_3 = 20 kPa; the top platen moves in at a constant rate to the peak and past it; the bottom is fixed."
time: {dt: 0.00025, end: 11, safety: 1, force_dt: false, dashpots: half_step}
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
  - {type: plane, point: [0, 0], normal: [1, 0], material: table4, mu: 0}
  - {type: plane, point: [9, 0], normal: [-1, 0], material: table4, mu: 0}
moving_walls:
  - {name: bottom, planar_wall: 0, velocity: 0, span: [left, right]}
  - {name: top, planar_wall: 1, velocity: 0.05, span: [left, right]}
  - {name: left, planar_wall: 2, servo: {stress: 2.0e4, max_speed: 0.5}, span: [bottom, top]}
  - {name: right, planar_wall: 3, servo: {stress: 2.0e4, max_speed: 0.5}, span: [bottom, top]}
measure:
  region: {walls: [bottom, top, left, right]}
  strains: {axial: [top, bottom], lateral: [left, right]}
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
