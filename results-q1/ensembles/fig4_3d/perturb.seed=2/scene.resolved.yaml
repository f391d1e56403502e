# Resolved by edem from configs/scenes/fig4_3d.yaml --set time.end=0.1 --set output.frame_interval=0.025 --set perturb.seed=2 --set perturb.amplitude=1e-05
# (fnv1a64:4e724bd7deec104b). Every parameter is written out; `edem run` on this file repeats the run.
description: "Fig. 4 in 3-D: CDEs of spherical elements of one or several radii (a box, a tetrahedron, a triangular prism, an octahedron and an FCC brick), dropped together onto a plane: each turns and bounces as one body."
dimension: 3
time: {dt: 2e-05, end: 0.1, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.005, frame_interval: 0.025, vtk: false, contacts: false}
gravity:
  vector: [0, 0, -9.81]
materials:
  table4: {rho: 2500, k_en: 9e+07, k_es: 4.5e+07, eta_en: 3000, eta_es: 700, mu: 0.5}
pore_spring_sets:
  inside: {k_pn: 4.5e+07, k_ps: 22500000, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1e+06, mu: 1, k_pb: auto, k_pt: auto, eta_pr: 0, element_springs: true}
generators:
  - polyhedron: {box: [[0, 0, 0.1], [1.2, 0.8, 0.7]], radii: [0.15, 0.075], material: table4}
  - polyhedron: {vertices: [[1.8, 0, 0.1], [3.0, 0, 0.1], [2.4, 1.04, 0.1], [2.4, 0.35, 1.08]], radii: [0.12, 0.06], material: table4}
  - polyhedron: {vertices: [[3.6, 0, 0.1], [4.6, 0, 0.1], [4.1, 0.87, 0.1], [3.6, 0, 1.3], [4.6, 0, 1.3], [4.1, 0.87, 1.3]], radii: [0.12, 0.06], material: table4}
  - polyhedron: {vertices: [[6.0, 0.5, 0.1], [5.4, 0.5, 0.7], [6.6, 0.5, 0.7], [6.0, -0.1, 0.7], [6.0, 1.1, 0.7], [6.0, 0.5, 1.3]], radii: [0.1, 0.05], material: table4}
  - lattice: {origin: [7.4, 0.1, 0.2], nx: 5, ny: 3, nz: 3, r: 0.1, pattern: fcc, material: table4, cde: true}
planar_walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: table4}
pore_springs:
  - {pairs: same_cde, gap: 0.03, set: inside}
perturb:
  seed: 2
  amplitude: 1e-05
damping:
  translational: 0
  rotational: 0
neighbor:
  skin: 0.017739234449760846
stability:
  energy_growth: 0.5
  overlap_tolerance: 0.01
  max_overlap: 0.5
  check_every: 10
