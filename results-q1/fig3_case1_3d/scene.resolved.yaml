# Resolved by edem from configs/scenes/fig3_case1_3d.yaml --set time.end=0.5 --set output.frame_interval=0.1
# (fnv1a64:809393ea753c6084). Every parameter is written out; `edem run` on this file repeats the run.
description: "Fig. 3 case 1 in 3-D (Table 1): a bonded column of spheres whose base is bonded to the ground, 5 G horizontal acceleration on the single top element (m = 78.5 kg), gravity on."
dimension: 3
time: {dt: 5e-04, end: 0.5, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.01, frame_interval: 0.1, vtk: false, contacts: false}
gravity:
  vector: [0, 0, -9.81]
materials:
  table1: {rho: 150, k_en: 3e+05, k_es: 150000, eta_en: 200, eta_es: 100, mu: 1}
pore_spring_sets:
  table1: {k_pn: 3e+05, k_ps: 150000, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 7e+06, mu: 1, k_pb: auto, k_pt: auto, eta_pr: 0, element_springs: true}
elements:
  - {id: 1000, x: [1, 0, 7], r: 0.5, material: table1, group: top, cde: 0}
generators:
  - element_plane: {origin: [-3, -2, 0], edges: [[8, 0, 0], [0, 4, 0]], r: 0.5, material: table1, group: ground}
  - lattice: {origin: [0, 0, 1], nx: 3, ny: 1, nz: 6, r: 0.5, material: table1, group: column, cde: 0}
pore_springs:
  - {pairs: same_cde, set: table1}
  - {pairs: any, groups: [column, ground], set: table1}
loads:
  - {group: top, acceleration: [49.05, 0, 0]}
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
perturb:
  seed: 0
  amplitude: 0
