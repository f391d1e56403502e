# Two disks meeting head on; the CLI tests run this scene.
time: {dt: -.inf, end: 0.05}
output: {series_interval: 0.005, frame_interval: 0.01}
materials:
  m: {rho: .nan, k_en: .inf, k_es: 1.5e5, eta_en: 200, eta_es: 100, mu: 1.0}
pore_spring_sets:
  bond: {k_pn: 3.0e5, k_ps: 1.5e5, beta: 1.5, cohesion: 7.0e6, mu: 1.0}
elements:
  - {id: 0, x: [-0.6, 0], r: 0.5, material: m, v: [2, 0], omega: 1}
  - {id: 1, x: [0.6, 0.1], r: 0.5, material: m, v: [-2, 0]}
  - {id: 2, x: [1.6, 0.1], r: 0.5, material: m}
pore_springs:
  - {list: [[1, 2]], set: bond}
