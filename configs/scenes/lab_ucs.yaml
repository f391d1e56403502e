description: >-
  Virtual laboratory: unconfined compression (UCS) of the lab_biaxial specimen of Table 4's
  medium: sigma_3 = 0, no side walls; the top platen moves in at a constant rate to the
  peak (the UCS) and past it.
# Choices: those of lab_biaxial (specimen, rate, damping, dt), without the side walls.
# The platens' stress is their force over the specimen's initial width (area: 9 m per
# metre of thickness); the Love-Weber stress is taken over the specimen's initial box,
# which the specimen leaves as it bulges (the platens' stress is the UCS); the lateral
# strain is fitted to the elements (fit_strain_xx).
time: {dt: 2.5e-4, end: 12.0}
output: {series_interval: 0.05, frame_interval: 1.5}
damping: {translational: 2}
materials:
  table4: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 4.5e7, k_ps: 2.25e7, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1.0e6, mu: 1.0}
  between: {k_pn: 4.5e5, k_ps: 2.25e5, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 1.0e4, mu: 1.0}
generators:
  - random_packing: {box: [[0, 0], [9, 16]], radii: {range: [0.2, 0.3]}, fraction: 0.8,
                     seed: 7, material: table4, group: specimen,
                     regions: {voronoi: 100, seed: 7, bond_gap: 0.02}}
pore_springs:
  - {pairs: same_cde, gap: 0.02, set: inside}
  - {pairs: different_cde, gap: 0.02, set: between}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: table4, mu: 0}
  - {type: plane, point: [0, 16], normal: [0, -1], material: table4, mu: 0}
moving_walls:
  - {name: bottom, planar_wall: 0, velocity: 0, area: 9}
  - {name: top, planar_wall: 1, velocity: 0.05, area: 9}
measure:
  region: {box: [[0, 0], [9, 16]]}
  strains: {axial: [top, bottom]}
