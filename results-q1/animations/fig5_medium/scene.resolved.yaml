# Resolved by edem from configs/scenes/fig5_medium.yaml --set time.end=0.2 --set output.frame_interval=0.1 --set output.frame_interval=0.05
# (fnv1a64:2452dc8d4fa9458d). Every parameter is written out; `edem run` on this file repeats the run.
description: "Fig. 5 (Table 4 parameters): a medium of CDEs with pore-springs inside each CDE and weaker ones between CDEs, settling under its own weight on a level floor."
time: {dt: 5e-05, end: 0.2, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.01, frame_interval: 0.05, vtk: false, contacts: false}
gravity:
  vector: [0, -9.81]
materials:
  table4: {rho: 2500, k_en: 9e+07, k_es: 4.5e+07, eta_en: 3000, eta_es: 700, mu: 1}
pore_spring_sets:
  inside: {k_pn: 4.5e+07, k_ps: 22500000, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1e+06, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
  between: {k_pn: 450000, k_ps: 225000, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 10000, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
generators:
  - assembly: {pattern: running_bond, origin: [0.25, 0.25], rows: 4, columns: 4, block: {shape: rectangle, nx: 3, ny: 2}, r: 0.25, material: table4, group: medium}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: table4}
pore_springs:
  - {pairs: same_cde, set: inside}
  - {pairs: different_cde, set: between}
dimension: 2
damping:
  translational: 0
  rotational: 0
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
