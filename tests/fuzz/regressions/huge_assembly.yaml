time: {dt: 1e-4, end: 1}
materials: {m: {rho: 1, k_en: 1}}
generators:
  - assembly: {origin: [0, 0], rows: 100000, columns: 100000, block: {nx: 1000, ny: 1000}, r: 0.1, material: m}
