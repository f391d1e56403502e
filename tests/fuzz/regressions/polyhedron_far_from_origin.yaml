# A small box far from the origin: a coordinate plus the fill grid's pitch rounds back to
# itself there, so the grid must be counted in integers (it looped forever).
dimension: 3
time: {dt: 1.0e-9, end: 1.0e-8}
materials:
  m: {rho: 2500, k_en: 1.0e6, k_es: 5.0e5, mu: 0.5}
generators:
  - polyhedron: {box: [[1.0e12, 0, 0], [1.000000000000002e12, 2.0e-3, 2.0e-3]], radii: [5.0e-4, 1.0e-4], material: m}
