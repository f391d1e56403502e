description: >-
  Figs. 7-9, Model 1 (Table 3): square CDEs of 4 elements stacked in columns on a
  30-degree slope; no pore-springs between CDEs.
# Choices the paper leaves open (READING.md):
# - r = 0.25 m (m = 491 kg an element); blocks 2 x 2 (1 m), 4 columns x 6 rows;
# - the slope: a level model under gravity tilted by 30 degrees (downslope = +x);
# - the ground: a planar wall (with mu = 1 > tan 30 a block cannot slide on it, only
#   topple; a ground of equal circles would set every block at its tipping point, since
#   its dips meet the slope at exactly 30 degrees);
# - Model 2 (fig9_model2) stacks 8-element hollow squares in running bond instead;
# - a toe wall 14 m downslope (a planar wall segment 12 m high) stops the blocks (a rounded block tumbles down a
#   30-degree slope like a wheel once it has tipped); 4 s of motion.
time: {dt: 1.0e-4, end: 4.0}
output: {series_interval: 0.01, frame_interval: 0.5}
gravity: {magnitude: 9.81, slope_deg: 30}
materials:
  table3: {rho: 2500, k_en: 6.0e7, k_es: 1.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  table3: {k_pn: 1.2e7, k_ps: 3.0e6, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
generators:
  - assembly: {pattern: stacked, origin: [0.25, 0.25], rows: 6, columns: 4,
               block: {shape: rectangle, nx: 2, ny: 2}, r: 0.25, material: table3, group: blocks}
planar_walls:
  - {type: segment, from: [14, 0], to: [14, 12], material: table3}  # toe wall downslope, 12 m high
  - {type: plane, point: [0, 0], normal: [0, 1], material: table3}
pore_springs:
  - {pairs: same_cde, set: table3}
