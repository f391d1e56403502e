description: >-
  Figs. 7-9, Model 2 (Table 3): square CDEs of 8 elements (3 x 3 without its centre)
  laid in running bond on a 30-degree slope; no pore-springs between CDEs.
# Choices the paper leaves open: as Model 1 (fig8_model1), but hollow 3 x 3 squares
# (1.5 m) in running bond, 3 blocks in even rows and 2 in odd rows, 6 rows (9 m high,
# 4.5 m wide: taller than a rigid block can stand on a 30-degree slope, h/w > 1.73).
time: {dt: 1.0e-4, end: 4.0}
output: {series_interval: 0.01, frame_interval: 0.5}
gravity: {magnitude: 9.81, slope_deg: 30}
materials:
  table3: {rho: 2500, k_en: 6.0e7, k_es: 1.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  table3: {k_pn: 1.2e7, k_ps: 3.0e6, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
generators:
  - assembly: {pattern: running_bond, origin: [0.25, 0.25], rows: 6, columns: 3,
               block: {shape: hollow_square, n: 3}, r: 0.25, material: table3, group: blocks}
planar_walls:
  - {type: segment, from: [14, 0], to: [14, 12], material: table3}  # toe wall downslope, 12 m high
  - {type: plane, point: [0, 0], normal: [0, 1], material: table3}
pore_springs:
  - {pairs: same_cde, set: table3}
