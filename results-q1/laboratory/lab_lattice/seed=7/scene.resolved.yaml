# Resolved by edem from configs/scenes/lab_lattice.yaml
# (fnv1a64:2ba2b07dedb2ad2f). Every parameter is written out; `edem run` on this file repeats the run.
description: "Virtual laboratory, the elastic reference: a 20 x 20 hexagonal lattice of Table 4's elements bonded at touching by its `inside` pore-springs (element-springs off between bonded pairs), between four frictionless planar walls. The sides are servo-confined at 10 kPa, the top platen pressed in by 1 mm and held; damped to rest. Its interior's E and nu against the closed forms E t = 2 sqrt(3) k_n (k_n + k_s) / (3 k_n + k_s) and nu = (k_n - k_s) / (3 k_n + k_s) (tests/engine/test_laboratory.cpp derives them)."
time: {dt: 5e-04, end: 10, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.1, frame_interval: 5, vtk: false, contacts: false}
damping: {translational: 5, rotational: 0}
materials:
  table4: {rho: 2500, k_en: 9e+07, k_es: 4.5e+07, eta_en: 3000, eta_es: 700, mu: 1}
pore_spring_sets:
  inside: {k_pn: 4.5e+07, k_ps: 22500000, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1e+06, mu: 1, element_springs: false, k_pr: auto, eta_pr: 0, beta_bending: false}
generators:
  - lattice: {origin: [0.25, 0.25], nx: 20, ny: 20, r: 0.25, spacing: 0.5, pattern: hexagonal, material: table4, cde: true}
pore_springs:
  - {pairs: same_cde, set: inside}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: table4, mu: 0}
  - {type: plane, point: [0, 8.727241335952167], normal: [0, -1], material: table4, mu: 0}
  - {type: plane, point: [0, 0], normal: [1, 0], material: table4, mu: 0}
  - {type: plane, point: [10.25, 0], normal: [-1, 0], material: table4, mu: 0}
moving_walls:
  - {name: bottom, planar_wall: 0, velocity: 0, span: [left, right]}
  - {name: top, planar_wall: 1, velocity: [[0, 2.5e-4], [4, 2.5e-4], [4.0005, 0]], span: [left, right]}
  - {name: left, planar_wall: 2, servo: {stress: 1.0e4, max_speed: 0.05}, span: [bottom, top]}
  - {name: right, planar_wall: 3, servo: {stress: 1.0e4, max_speed: 0.05}, span: [bottom, top]}
measure:
  region: {box: [[2.25, 1.5], [8.25, 7.25]]}
  strains: {axial: [top, bottom], lateral: [left, right]}
dimension: 2
gravity:
  vector: [0, 0]
neighbor:
  skin: 0.0625
stability:
  energy_growth: 0.5
  overlap_tolerance: 0.01
  max_overlap: 0.5
  check_every: 10
perturb:
  seed: 0
  amplitude: 0
