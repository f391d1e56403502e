# Resolved by edem from configs/scenes/fig8_model1.yaml --set time.end=0.5 --set output.frame_interval=0.1 --set perturb.seed=2 --set perturb.amplitude=1e-05
# (fnv1a64:96a0de0260b0410e). Every parameter is written out; `edem run` on this file repeats the run.
description: "Figs. 7-9, Model 1 (Table 3): square CDEs of 4 elements stacked in columns on a 30-degree slope; no pore-springs between CDEs."
time: {dt: 1e-04, end: 0.5, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.01, frame_interval: 0.1, vtk: false, contacts: false}
gravity:
  vector: [4.904999999999999, -8.495709211125344]
materials:
  table3: {rho: 2500, k_en: 6e+07, k_es: 1.5e+07, eta_en: 3000, eta_es: 700, mu: 1}
pore_spring_sets:
  table3: {k_pn: 1.2e+07, k_ps: 3e+06, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 7e+06, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
generators:
  - assembly: {pattern: stacked, origin: [0.25, 0.25], rows: 6, columns: 4, block: {shape: rectangle, nx: 2, ny: 2}, r: 0.25, material: table3, group: blocks}
planar_walls:
  - {type: segment, from: [14, 0], to: [14, 12], material: table3}
  - {type: plane, point: [0, 0], normal: [0, 1], material: table3}
pore_springs:
  - {pairs: same_cde, set: table3}
perturb:
  seed: 2
  amplitude: 1e-05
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
