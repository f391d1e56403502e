description: >-
  Virtual laboratory: 2-D biaxial compression of the paper's Table 4 medium (a random
  packing of disks cut into Voronoi CDEs, strong `inside` pore-springs in each CDE and weak
  `between` ones joining them) between four frictionless planar walls. The sides are
  servo-confined at sigma_3 = 20 kPa; the top platen moves in at a constant rate to the
  peak and past it; the bottom is fixed.
# Choices the paper leaves open:
# - a 9 m x 16 m specimen (height / width 1.8) of disks with r from 0.2 to 0.3 m (Table 4's
#   0.25 m on average), packed to 0.8, cut into 100 Voronoi CDEs; pore-springs within 0.02 m
#   of contact, as fig10_voronoi's;
# - sigma_3 = 20 kPa, the order of the between-springs' strength (C = 1e4 N per bond of about
#   0.5 m);
# - the platen at 0.05 m/s: an axial strain rate of 3.1e-3 /s, an inertial number of about
#   2e-4 at the peak (quasi-static; the loading-rate study halves it until the peak moves
#   by less than 2 %);
# - frictionless walls (planar_walls[].mu: 0), the servos' speed capped at 0.5 m/s (the
#   sides must be able to follow the specimen's dilation past the peak);
# - light mass-proportional damping (2 /s) so that the platens' start waves die out;
# - dt 2.5e-4 s, a third of the critical step: at half the critical step the balance
#   error reaches 1.3e-3 in the violent failure after the peak.
time: {dt: 2.5e-4, end: 15.0}
output: {series_interval: 0.05, frame_interval: 1.5}
damping: {translational: 2}
materials:
  table4: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 4.5e7, k_ps: 2.25e7, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1.0e6, mu: 1.0}
  between: {k_pn: 4.5e5, k_ps: 2.25e5, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 1.0e4, mu: 1.0}
generators:
  - random_packing: {box: [[0, 0], [9, 16]], radii: {range: [0.2, 0.3]}, fraction: 0.8,
                     seed: 7, material: table4, group: specimen,
                     regions: {voronoi: 100, seed: 7, bond_gap: 0.02}}
pore_springs:
  - {pairs: same_cde, gap: 0.02, set: inside}
  - {pairs: different_cde, gap: 0.02, set: between}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: table4, mu: 0}
  - {type: plane, point: [0, 16], normal: [0, -1], material: table4, mu: 0}
  - {type: plane, point: [0, 0], normal: [1, 0], material: table4, mu: 0}
  - {type: plane, point: [9, 0], normal: [-1, 0], material: table4, mu: 0}
moving_walls:
  - {name: bottom, planar_wall: 0, velocity: 0, span: [left, right]}
  - {name: top, planar_wall: 1, velocity: 0.05, span: [left, right]}
  - {name: left, planar_wall: 2, servo: {stress: 2.0e4, max_speed: 0.5}, span: [bottom, top]}
  - {name: right, planar_wall: 3, servo: {stress: 2.0e4, max_speed: 0.5}, span: [bottom, top]}
measure:
  region: {walls: [bottom, top, left, right]}
  strains: {axial: [top, bottom], lateral: [left, right]}
