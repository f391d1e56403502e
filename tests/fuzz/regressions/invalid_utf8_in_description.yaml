description: >-
  Fig. 5 (Table 4 parameters): a medium of CDEs with pore-springs inside each CDE and
  weaker ones between CDEs, settling under iïåﬂêwn weight on a level floor.
# Choices the paper leaves open: an illustration scene; 3 x 2 blocks (r = 0.25 m) in
# running bond, 4 rows, on a planar floor; 1 s of settling.
time: {dt: 5.0e-5, end: 1.0}
output: {series_interval: 0.01, frame_interval: 0.25}
gravity: {magnitude: 9.81}
materials:
  table4: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 4.5e7, k_ps: 2.25e7, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1.0e6, mu: 1.0}
  between: {k_pn: 4.5e5, k_ps: 2.25e5, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 1.0e4, mu: 1.0}
generators:
  - assembly: {pattern: running_bond, origin: [0.25, 0.25], rows: 4, columns: 4,
               block: {shape: rectangle, nx: 3, ny: 2}, r: 0.25, material: table4, group: medium}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: table4}
pore_springs:
  - {pairs: same_cde, set: inside}
  - {pairs: different_cde, set: between}
