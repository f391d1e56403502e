time: {dt: 1e-4, end: 1}
materials: {m: {rho: 1, k_en: 1}}
elements:
  - {id: 1, x: [0, 0], r: 1e-300, material: m}
