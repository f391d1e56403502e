description: >-
  Virtual laboratory: 3-D triaxial compression of a bonded sphere specimen between six
  frictionless planar walls: the four sides servo-confined at sigma_3 = 20 kPa, the top
  platen moving in at a constant rate to the peak and past it, the bottom fixed. Table 4's
  sets: spheres of its element-springs bonded by its weak `between` pore-springs.
# Choices the paper leaves open:
# - a 4 m x 4 m x 8 m specimen of spheres with r from 0.2 to 0.3 m packed to a volume
#   fraction of 0.55, one CDE bonded within 0.02 m of contact: 3-D random packings are
#   not cut into CDEs (no Voronoi regions in 3-D), so every bond is the weak set, the
#   strength that fails first in the 2-D media;
# - sigma_3 = 20 kPa and the platen at 0.05 m/s (axial strain rate 6.3e-3 /s), light damping
#   (2 /s), as lab_biaxial's.
dimension: 3
time: {dt: 2.0e-4, end: 6.0}
output: {series_interval: 0.05, frame_interval: 1.0}
damping: {translational: 2}
materials:
  table4: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  between: {k_pn: 4.5e5, k_ps: 2.25e5, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 1.0e4, mu: 1.0}
generators:
  - random_packing: {box: [[0, 0, 0], [4, 4, 8]], radii: {range: [0.2, 0.3]}, fraction: 0.55,
                     seed: 7, material: table4, group: specimen, cde: true}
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
  - {name: west, planar_wall: 2, servo: {stress: 2.0e4, max_speed: 0.5},
     span: [[bottom, top], [south, north]]}
  - {name: east, planar_wall: 3, servo: {stress: 2.0e4, max_speed: 0.5},
     span: [[bottom, top], [south, north]]}
  - {name: south, planar_wall: 4, servo: {stress: 2.0e4, max_speed: 0.5},
     span: [[bottom, top], [west, east]]}
  - {name: north, planar_wall: 5, servo: {stress: 2.0e4, max_speed: 0.5},
     span: [[bottom, top], [west, east]]}
measure:
  region: {walls: [bottom, top, west, east, south, north]}
  strains: {axial: [top, bottom], lateral_x: [west, east], lateral_y: [south, north]}
