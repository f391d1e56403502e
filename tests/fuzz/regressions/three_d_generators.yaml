dimension: 3
time: {dt: 1.0e-5, end: 0.01}
gravity: {magnitude: 9.81, slope_deg: 30}
materials:
  m: {rho: 2500, k_en: 1.0e6, k_es: 5.0e5, mu: 0.5}
pore_spring_sets:
  b: {k_pn: 1.0e6, k_ps: 5.0e5, k_pt: 3, beta: 1.5, cohesion: 1.0e4, mu: 0.5}
elements:
  - {id: 0, x: [5, 5, 5], r: 0.1, material: m, omega: [0, 1, 0]}
generators:
  - lattice: {origin: [0, 0, 0.1], nx: 3, ny: 2, nz: 2, r: 0.1, pattern: hcp, material: m, cde: true}
  - element_plane: {origin: [-1, -1, -0.1], edges: [[3, 0, 0], [0, 3, 0]], r: 0.1, material: m}
  - polyhedron: {vertices: [[2, 0, 0.2], [3, 0, 0.2], [2.5, 0.9, 0.2], [2.5, 0.3, 1.0]], radii: [0.1, 0.05], material: m}
  - irregular_blocks: {origin: [0, 2, 0.2], nx: 4, ny: 4, nz: 3, r: 0.1, cdes: 6, sizes: [4, 10], material: m}
planar_walls:
  - {type: triangle, vertices: [[0, 0, -1], [1, 0, -1], [0, 1, -1]], material: m}
  - {type: rectangle, corner: [0, 0, -2], edges: [[1, 0, 0], [0, 1, 0]], material: m}
pore_springs:
  - {pairs: same_cde, gap: 0.01, set: b}
