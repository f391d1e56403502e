# Resolved by edem from configs/scenes/fig2_continuous_to_discrete.yaml --set time.end=0.8 --set output.frame_interval=0.2 --set output.frame_interval=0.2
# (fnv1a64:96e9944c9e607383). Every parameter is written out; `edem run` on this file repeats the run.
description: "Fig. 2: an EDEM model going from a continuous to a fully discrete medium: one bonded block dropped onto the ground breaks its pore-springs and falls apart into elements."
time: {dt: 5e-05, end: 0.8, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.01, frame_interval: 0.2, vtk: false, contacts: false}
gravity:
  vector: [0, -9.81]
materials:
  table4: {rho: 2500, k_en: 9e+07, k_es: 4.5e+07, eta_en: 3000, eta_es: 700, mu: 1}
pore_spring_sets:
  weak: {k_pn: 450000, k_ps: 225000, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 10000, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
generators:
  - lattice: {origin: [0.25, 2.25], nx: 12, ny: 8, r: 0.25, pattern: hexagonal, material: table4, group: block, cde: true}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: table4}
pore_springs:
  - {pairs: same_cde, set: weak}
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
