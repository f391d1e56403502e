time: {dt: 1e-4, end: 1}
materials: {m: {rho: 1, k_en: 1}}
generators:
  - polygon: {vertices: [[0, 0], [1e6, 0], [0, 1e6]], radii: [1e-6], material: m}
