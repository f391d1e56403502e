description: >-
  Virtual laboratory: the Brazilian test. A disk of Table 4's medium (a random packing cut
  into Voronoi CDEs, inside and between pore-springs as lab_biaxial's) between two
  frictionless platens, the top one moving down at a constant rate; the tensile strength is
  sigma_t = 2 F / (pi D t) at the peak force F (D = 10 m, t = 1 m of thickness).
# Choices: a disk of D = 10 m (a 48-gon) packed as lab_biaxial's specimen (r 0.2 to 0.3 m,
# fraction 0.8, 40 Voronoi CDEs); the platens at the packing's lowest and highest points;
# the top platen at 0.05 m/s (a diametral strain rate of 5e-3 /s); damping and dt as
# lab_biaxial's. The platens' area is 1 (their stress is the force per metre of
# thickness, N/m).
time: {dt: 2.5e-4, end: 8.0}
output: {series_interval: 0.02, frame_interval: 0.6}
damping: {translational: 2}
materials:
  table4: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}
pore_spring_sets:
  inside: {k_pn: 4.5e7, k_ps: 2.25e7, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1.0e6, mu: 1.0}
  between: {k_pn: 4.5e5, k_ps: 2.25e5, eta_pn: 0, eta_ps: 0, beta: 1.005, cohesion: 1.0e4, mu: 1.0}
generators:
  - random_packing: {polygon: [[5.0, 0.0], [5.652631, 0.042776], [6.294095, 0.170371], [6.913417, 0.380602], [7.5, 0.669873], [8.043807, 1.033233], [8.535534, 1.464466], [8.966767, 1.956193], [9.330127, 2.5], [9.619398, 3.086583], [9.829629, 3.705905], [9.957224, 4.347369], [10.0, 5.0], [9.957224, 5.652631], [9.829629, 6.294095], [9.619398, 6.913417], [9.330127, 7.5], [8.966767, 8.043807], [8.535534, 8.535534], [8.043807, 8.966767], [7.5, 9.330127], [6.913417, 9.619398], [6.294095, 9.829629], [5.652631, 9.957224], [5.0, 10.0], [4.347369, 9.957224], [3.705905, 9.829629], [3.086583, 9.619398], [2.5, 9.330127], [1.956193, 8.966767], [1.464466, 8.535534], [1.033233, 8.043807], [0.669873, 7.5], [0.380602, 6.913417], [0.170371, 6.294095], [0.042776, 5.652631], [0.0, 5.0], [0.042776, 4.347369], [0.170371, 3.705905], [0.380602, 3.086583], [0.669873, 2.5], [1.033233, 1.956193], [1.464466, 1.464466], [1.956193, 1.033233], [2.5, 0.669873], [3.086583, 0.380602], [3.705905, 0.170371], [4.347369, 0.042776]],
                     radii: {range: [0.2, 0.3]}, fraction: 0.8, seed: 7, material: table4,
                     group: specimen, regions: {voronoi: 40, seed: 7, bond_gap: 0.02}}
pore_springs:
  - {pairs: same_cde, gap: 0.02, set: inside}
  - {pairs: different_cde, gap: 0.02, set: between}
planar_walls:
  - {type: plane, point: [0, 0.00877284306313969], normal: [0, 1], material: table4, mu: 0}
  - {type: plane, point: [0, 9.987073098825658], normal: [0, -1], material: table4, mu: 0}
moving_walls:
  - {name: bottom, planar_wall: 0, velocity: 0, area: 1}
  - {name: top, planar_wall: 1, velocity: 0.05, area: 1}
measure:
  region: {box: [[0, 0], [10, 10]]}
  strains: {diametral: [top, bottom]}
