time: {dt: 1e308, end: 1e309}
materials: {m: {rho: 1e308, k_en: 1e308}}
elements:
  - {id: 1, x: [1e308, -1e308], r: 1e300, material: m}
