# Resolved by edem from configs/scenes/fig3_case2.yaml --set time.end=0.5 --set output.frame_interval=0.1 --set perturb.seed=1 --set perturb.amplitude=1e-05
# (fnv1a64:c0f71a0281449911). Every parameter is written out; `edem run` on this file repeats the run.
description: "Fig. 3 case 2 (Table 1): the same column, not connected to anything, an impulsive 10 G horizontal acceleration on the top element, no gravity (a space structure): it flies and spins as one body."
time: {dt: 5e-04, end: 0.5, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.01, frame_interval: 0.1, vtk: false, contacts: false}
materials:
  table1: {rho: 100, k_en: 3e+05, k_es: 150000, eta_en: 200, eta_es: 100, mu: 1}
pore_spring_sets:
  table1: {k_pn: 3e+05, k_ps: 150000, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 7e+06, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
elements:
  - {id: 1000, x: [1, 7], r: 0.5, material: table1, group: top, cde: 0}
generators:
  - lattice: {origin: [0, 1], nx: 3, ny: 6, r: 0.5, material: table1, group: column, cde: 0}
pore_springs:
  - {pairs: same_cde, set: table1}
loads:
  - {group: top, acceleration: [98.1, 0], from: 0, until: 0.25}
perturb:
  seed: 1
  amplitude: 1e-05
dimension: 2
gravity:
  vector: [0, 0]
damping:
  translational: 0
  rotational: 0
neighbor:
  skin: 0.125
stability:
  energy_growth: 0.5
  overlap_tolerance: 0.01
  max_overlap: 0.5
  check_every: 10
