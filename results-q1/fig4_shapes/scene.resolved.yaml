# Resolved by edem from configs/scenes/fig4_shapes.yaml
# (fnv1a64:3173e1fe13cb6ae7). Every parameter is written out; `edem run` on this file repeats the run.
description: "Fig. 4: CDEs of several shapes made of circular elements of one or several radii."
time: {dt: 5e-05, end: 0.005, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.001, frame_interval: 0.005, vtk: false, contacts: false}
materials:
  table4: {rho: 2500, k_en: 9e+07, k_es: 4.5e+07, eta_en: 3000, eta_es: 700, mu: 1}
pore_spring_sets:
  inside: {k_pn: 4.5e+07, k_ps: 22500000, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1e+06, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
generators:
  - polygon: {vertices: [[0, 0], [2, 0], [2.6, 1.8], [1, 2.9], [-0.6, 1.8]], radii: [0.3, 0.15], material: table4}
  - polygon: {vertices: [[3.5, 0], [6, 0], [6, 1], [4.5, 1], [4.5, 3], [3.5, 3]], radii: [0.25, 0.12, 0.06], material: table4}
  - polygon: {vertices: [[7, 0], [9.5, 0], [8.25, 2.2]], radii: [0.2, 0.1], material: table4}
  - hollow_square: {origin: [10.5, 0.25], n: 3, r: 0.25, material: table4}
  - lattice: {origin: [10.5, 2.25], nx: 3, ny: 2, r: 0.25, material: table4, cde: true}
pore_springs:
  - {pairs: same_cde, gap: 0.03, set: inside}
dimension: 2
gravity:
  vector: [0, 0]
damping:
  translational: 0
  rotational: 0
neighbor:
  skin: 0.04326576576576575
stability:
  energy_growth: 0.5
  overlap_tolerance: 0.01
  max_overlap: 0.5
  check_every: 10
perturb:
  seed: 0
  amplitude: 0
