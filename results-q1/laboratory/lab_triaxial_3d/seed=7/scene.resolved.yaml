# Resolved by edem from configs/scenes/lab_triaxial_3d.yaml --set time.end=3 --set generators.0.random_packing.seed=7
# (fnv1a64:750380433cc5113c). Every parameter is written out; `edem run` on this file repeats the run.
description: "Virtual laboratory: 3-D triaxial compression of a bonded sphere specimen between six frictionless planar walls: the four sides servo-confined at sigma_3 = 20 kPa, the top platen moving in at a constant rate to the peak and past it, the bottom fixed. Table 4's sets: spheres of its element-springs bonded by its weak `between` pore-springs."
dimension: 3
time: {dt: 2e-04, end: 3, safety: 1, force_dt: false, dashpots: half_step}
output: {series_interval: 0.05, frame_interval: 1, vtk: false, contacts: false}
damping: {translational: 2, rotational: 0}
materials:
  table4: {rho: 2500, k_en: 9e+07, k_es: 4.5e+07, eta_en: 3000, eta_es: 700, mu: 1}
pore_spring_sets:
  between: {k_pn: 450000, k_ps: 225000, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 10000, mu: 1, k_pb: auto, k_pt: auto, eta_pr: 0, element_springs: true}
generators:
  - random_packing: {box: [[0, 0, 0], [4, 4, 8]], radii: {range: [0.2, 0.3]}, fraction: 0.55, seed: 7, material: table4, group: specimen, cde: true}
pore_springs:
  - {pairs: same_cde, gap: 0.02, set: between}
planar_walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: table4, mu: 0}
  - {type: plane, point: [0, 0, 8], normal: [0, 0, -1], material: table4, mu: 0}
  - {type: plane, point: [0, 0, 0], normal: [1, 0, 0], material: table4, mu: 0}
  - {type: plane, point: [4, 0, 0], normal: [-1, 0, 0], material: table4, mu: 0}
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: table4, mu: 0}
  - {type: plane, point: [0, 4, 0], normal: [0, -1, 0], material: table4, mu: 0}
moving_walls:
  - {name: bottom, planar_wall: 0, velocity: 0, span: [[west, east], [south, north]]}
  - {name: top, planar_wall: 1, velocity: 0.05, span: [[west, east], [south, north]]}
  - {name: west, planar_wall: 2, servo: {stress: 2.0e4, max_speed: 0.5}, span: [[bottom, top], [south, north]]}
  - {name: east, planar_wall: 3, servo: {stress: 2.0e4, max_speed: 0.5}, span: [[bottom, top], [south, north]]}
  - {name: south, planar_wall: 4, servo: {stress: 2.0e4, max_speed: 0.5}, span: [[bottom, top], [west, east]]}
  - {name: north, planar_wall: 5, servo: {stress: 2.0e4, max_speed: 0.5}, span: [[bottom, top], [west, east]]}
measure:
  region: {walls: [bottom, top, west, east, south, north]}
  strains: {axial: [top, bottom], lateral_x: [west, east], lateral_y: [south, north]}
gravity:
  vector: [0, 0, 0]
neighbor:
  skin: 0.06225928192566587
stability:
  energy_growth: 0.5
  overlap_tolerance: 0.01
  max_overlap: 0.5
  check_every: 10
perturb:
  seed: 0
  amplitude: 0
