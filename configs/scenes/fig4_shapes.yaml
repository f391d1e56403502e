description: >-
  Fig. 4: CDEs of several shapes made of circular elements of one or several radii.
# An illustration scene (no gravity, a few steps): a pentagon and an L-shape filled with
# two and three radii, a triangle, the 8-element hollow square and a 3 x 2 rectangle.
time: {dt: 5.0e-5, end: 0.005}
output: {series_interval: 0.001, frame_interval: 0.005}
materials:
  table4: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 4.5e7, k_ps: 2.25e7, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1.0e6, mu: 1.0}
generators:
  - polygon: {vertices: [[0, 0], [2, 0], [2.6, 1.8], [1, 2.9], [-0.6, 1.8]], radii: [0.3, 0.15],
              material: table4}
  - polygon: {vertices: [[3.5, 0], [6, 0], [6, 1], [4.5, 1], [4.5, 3], [3.5, 3]],
              radii: [0.25, 0.12, 0.06], material: table4}
  - polygon: {vertices: [[7, 0], [9.5, 0], [8.25, 2.2]], radii: [0.2, 0.1], material: table4}
  - hollow_square: {origin: [10.5, 0.25], n: 3, r: 0.25, material: table4}
  - lattice: {origin: [10.5, 2.25], nx: 3, ny: 2, r: 0.25, material: table4, cde: true}
pore_springs:
  - {pairs: same_cde, gap: 0.03, set: inside}
