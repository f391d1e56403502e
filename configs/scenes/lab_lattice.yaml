description: >-
  Virtual laboratory, the elastic reference: a 20 x 20 hexagonal lattice of Table 4's
  elements bonded at touching by its `inside` pore-springs (element-springs off between
  bonded pairs), between four frictionless planar walls. The sides are servo-confined at
  10 kPa, the top platen pressed in by 1 mm and held; damped to rest. Its interior's E
  and nu against the closed forms E t = 2 sqrt(3) k_n (k_n + k_s) / (3 k_n + k_s) and
  nu = (k_n - k_s) / (3 k_n + k_s) (tests/engine/test_laboratory.cpp derives them).
# Choices: the lattice of the exact test (r = 0.25 m, Table 4's), scaled up from it; the
# measurement region is the interior, four elements clear of the walls (the lattice's
# zigzag sides are not affine); damping 5 /s, so that the lattice is at rest by the end.
time: {dt: 5.0e-4, end: 10.0}
output: {series_interval: 0.1, frame_interval: 5.0}
damping: {translational: 5}
materials:
  table4: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 4.5e7, k_ps: 2.25e7, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1.0e6, mu: 1.0,
           element_springs: false}
generators:
  - lattice: {origin: [0.25, 0.25], nx: 20, ny: 20, r: 0.25, spacing: 0.5, pattern: hexagonal,
              material: table4, cde: true}
pore_springs:
  - {pairs: same_cde, set: inside}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: table4, mu: 0}
  - {type: plane, point: [0, 8.727241335952167], normal: [0, -1], material: table4, mu: 0}
  - {type: plane, point: [0, 0], normal: [1, 0], material: table4, mu: 0}
  - {type: plane, point: [10.25, 0], normal: [-1, 0], material: table4, mu: 0}
moving_walls:
  - {name: bottom, planar_wall: 0, velocity: 0, span: [left, right]}
  - {name: top, planar_wall: 1, velocity: [[0, 2.5e-4], [4, 2.5e-4], [4.0005, 0]],
     span: [left, right]}
  - {name: left, planar_wall: 2, servo: {stress: 1.0e4, max_speed: 0.05}, span: [bottom, top]}
  - {name: right, planar_wall: 3, servo: {stress: 1.0e4, max_speed: 0.05}, span: [bottom, top]}
measure:
  region: {box: [[2.25, 1.5], [8.25, 7.25]]}
  strains: {axial: [top, bottom], lateral: [left, right]}
