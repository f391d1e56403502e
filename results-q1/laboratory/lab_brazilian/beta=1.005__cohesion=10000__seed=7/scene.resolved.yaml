# Resolved by edem from configs/scenes/lab_brazilian.yaml --set time.end=6 --set generators.0.random_packing.seed=7 --set pore_spring_sets.between.beta=1.005 --set pore_spring_sets.between.cohesion=10000
# (fnv1a64:d65a1e7c0208c066). Every parameter is written out; `edem run` on this file repeats the run.
description: "Virtual laboratory: the Brazilian test. A disk of Table 4's medium (a random packing cut into Voronoi CDEs, inside and between pore-springs as lab_biaxial's) between two frictionless platens, the top one moving down at a constant rate; the tensile strength is sigma_t = 2 F / (pi D t) at the peak force F (D = 10 m, t = 1 m of thickness)."
time: {dt: 0.00025, end: 6, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.02, frame_interval: 0.6, vtk: false, contacts: false}
damping: {translational: 2, rotational: 0}
materials:
  table4: {rho: 2500, k_en: 9e+07, k_es: 4.5e+07, eta_en: 3000, eta_es: 700, mu: 1}
pore_spring_sets:
  inside: {k_pn: 4.5e+07, k_ps: 22500000, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1e+06, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
  between: {k_pn: 450000, k_ps: 225000, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 10000, mu: 1, k_pr: auto, eta_pr: 0, beta_bending: false, element_springs: true}
generators:
  - random_packing: {polygon: [[5.327016, 0.010705], [5.975452, 0.096074], [6.607197, 0.265349], [7.211443, 0.515636], [7.777851, 0.842652], [8.296729, 1.240801], [8.759199, 1.703271], [9.157348, 2.222149], [9.484364, 2.788557], [9.734651, 3.392803], [9.903926, 4.024548], [9.989295, 4.672984], [9.989295, 5.327016], [9.903926, 5.975452], [9.734651, 6.607197], [9.484364, 7.211443], [9.157348, 7.777851], [8.759199, 8.296729], [8.296729, 8.759199], [7.777851, 9.157348], [7.211443, 9.484364], [6.607197, 9.734651], [5.975452, 9.903926], [5.327016, 9.989295], [4.672984, 9.989295], [4.024548, 9.903926], [3.392803, 9.734651], [2.788557, 9.484364], [2.222149, 9.157348], [1.703271, 8.759199], [1.240801, 8.296729], [0.842652, 7.777851], [0.515636, 7.211443], [0.265349, 6.607197], [0.096074, 5.975452], [0.010705, 5.327016], [0.010705, 4.672984], [0.096074, 4.024548], [0.265349, 3.392803], [0.515636, 2.788557], [0.842652, 2.222149], [1.240801, 1.703271], [1.703271, 1.240801], [2.222149, 0.842652], [2.788557, 0.515636], [3.392803, 0.265349], [4.024548, 0.096074], [4.672984, 0.010705]], radii: {range: [0.2, 0.3]}, fraction: 0.8, seed: 7, material: table4, group: specimen, regions: {voronoi: 40, seed: 7, bond_gap: 0.02}}
pore_springs:
  - {pairs: same_cde, gap: 0.02, set: inside}
  - {pairs: different_cde, gap: 0.02, set: between}
planar_walls:
  - {type: plane, point: [0, 0.010705], normal: [0, 1], material: table4, mu: 0}
  - {type: plane, point: [0, 9.989295], normal: [0, -1], material: table4, mu: 0}
moving_walls:
  - {name: bottom, planar_wall: 0, velocity: 0, area: 1}
  - {name: top, planar_wall: 1, velocity: 0.05, area: 1}
measure:
  region: {box: [[0, 0], [10, 10]]}
  strains: {diametral: [top, bottom]}
dimension: 2
gravity:
  vector: [0, 0]
neighbor:
  skin: 0.0625894209788103
stability:
  energy_growth: 0.5
  overlap_tolerance: 0.01
  max_overlap: 0.5
  check_every: 10
perturb:
  seed: 0
  amplitude: 0
