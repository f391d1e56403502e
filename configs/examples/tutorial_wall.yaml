description: >-
  The tutorial's scene (docs/tutorial.md): a wall of bonded blocks, each a CDE of 3 x 3
  disks, struck by a heavy disk thrown at it.
time: {dt: 1.0e-4, end: 4.0}
output: {series_interval: 0.01, frame_interval: 0.25}
gravity: {magnitude: 9.81}
materials:
  rock: {rho: 2500, k_en: 5.0e7, k_es: 2.5e7, eta_en: 2.0e3, eta_es: 5.0e2, mu: 0.6}
pore_spring_sets:
  mortar: {k_pn: 1.0e7, k_ps: 5.0e6, beta: 1.02, cohesion: 2.0e5, mu: 0.6}
  stone: {k_pn: 2.5e7, k_ps: 1.25e7, beta: 1.5, cohesion: 1.0e6, mu: 1.0}
generators:
  # A wall of 6 rows in running bond (4 blocks, then 3 and a half-offset, ...), each block
  # 3 x 3 disks (one CDE), 9 m high.
  - assembly: {pattern: running_bond, origin: [4.25, 0.25], rows: 6, columns: 4,
               block: {shape: rectangle, nx: 3, ny: 3}, r: 0.25, material: rock, group: wall}
elements:
  - {id: 1000, x: [1.0, 4.0], r: 0.6, material: rock, v: [14.0, 0]}  # the striker
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: rock}  # the ground
pore_springs:
  - {pairs: same_cde, set: stone}
  # Between blocks up to 0.08 m apart: the running bond leaves a 0.06 m gap between rows,
  # and touching pairs alone would leave the rows unbonded (4 bodies at set-up, not 1).
  - {pairs: different_cde, gap: 0.08, set: mortar}
