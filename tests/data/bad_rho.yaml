time: {dt: 1.0e-4, end: 0.05}
materials:
  m: {rho: -5, k_en: 3.0e5}
elements:
  - {id: 0, x: [0, 0], r: 0.5, material: m}
