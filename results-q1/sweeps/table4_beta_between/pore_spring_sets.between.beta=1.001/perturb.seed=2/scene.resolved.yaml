# Resolved by edem from configs/scenes/fig10_irregular.yaml --set time.end=0.5 --set output.frame_interval=0.1 --set pore_spring_sets.between.beta=1.001 --set perturb.seed=2 --set perturb.amplitude=1e-05
# (fnv1a64:194f58a714eb2c97). Every parameter is written out; `edem run` on this file repeats the run.
description: "Figs. 10-11 (Table 4): 130 circular elements and 48 wall elements; 22 irregular CDEs of 3 to 11 elements and 19 single elements, on a 30-degree slope, with pore-springs inside CDEs and (weaker) between CDEs."
time: {dt: 5e-05, end: 0.5, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.01, frame_interval: 0.1, contacts: true, vtk: false}
gravity:
  vector: [4.904999999999999, -8.495709211125344]
materials:
  table4: {rho: 2500, k_en: 9e+07, k_es: 4.5e+07, eta_en: 3000, eta_es: 700, mu: 1}
pore_spring_sets:
  inside: {k_pn: 4.5e+07, k_ps: 22500000, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1e+06, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
  between: {k_pn: 450000, k_ps: 225000, eta_pn: 0, eta_ps: 0, beta: 1.001, cohesion: 10000, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
generators:
  - element_line: {from: [-0.25, 0], to: [38.75, 0], r: 0.5, material: table4, group: ground}
  - element_line: {from: [-0.75, 0.75], to: [-0.75, 7.75], r: 0.5, material: table4, group: back_wall}
  - irregular_blocks: {origin: [0, 0.75], nx: 10, ny: 13, r: 0.25, pattern: hexagonal, cdes: 22, sizes: [3, 11], singles: 19, seed: 7, material: table4, group: medium}
planar_walls:
  - {type: segment, from: [20, 0], to: [20, 10], material: table4}
pore_springs:
  - {pairs: same_cde, set: inside}
  - {pairs: different_cde, set: between}
perturb:
  seed: 2
  amplitude: 1e-05
dimension: 2
damping:
  translational: 0
  rotational: 0
neighbor:
  skin: 0.07935393258426966
stability:
  energy_growth: 0.5
  overlap_tolerance: 0.01
  max_overlap: 0.5
  check_every: 10
