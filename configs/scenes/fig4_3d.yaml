description: >-
  Fig. 4 in 3-D: CDEs of spherical elements of one or several radii (a box, a
  tetrahedron, a triangular prism, an octahedron and an FCC brick), dropped together
  onto a plane: each turns and bounces as one body.
# Choices the paper leaves open: Table 4's element parameters; the shapes and radii; the
# drop of 0.1 m onto a frictional plane; the bonds' bending and twisting stiffnesses
# (k_pb, k_pt) are the circular-bond defaults of READING.md.
dimension: 3
time: {dt: 2.0e-5, end: 0.6}
output: {series_interval: 0.005, frame_interval: 0.05}
gravity: {magnitude: 9.81}
materials:
  table4: {rho: 2500, k_en: 9.0e7, k_es: 4.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 0.5}
pore_spring_sets:
  inside: {k_pn: 4.5e7, k_ps: 2.25e7, eta_pn: 0, eta_ps: 0, beta: 1.5, cohesion: 1.0e6, mu: 1.0}
generators:
  - polyhedron: {box: [[0, 0, 0.1], [1.2, 0.8, 0.7]], radii: [0.15, 0.075], material: table4}
  - polyhedron: {vertices: [[1.8, 0, 0.1], [3.0, 0, 0.1], [2.4, 1.04, 0.1], [2.4, 0.35, 1.08]],
                 radii: [0.12, 0.06], material: table4}
  - polyhedron: {vertices: [[3.6, 0, 0.1], [4.6, 0, 0.1], [4.1, 0.87, 0.1],
                            [3.6, 0, 1.3], [4.6, 0, 1.3], [4.1, 0.87, 1.3]],
                 radii: [0.12, 0.06], material: table4}
  - polyhedron: {vertices: [[6.0, 0.5, 0.1], [5.4, 0.5, 0.7], [6.6, 0.5, 0.7], [6.0, -0.1, 0.7],
                            [6.0, 1.1, 0.7], [6.0, 0.5, 1.3]],
                 radii: [0.1, 0.05], material: table4}
  - lattice: {origin: [7.4, 0.1, 0.2], nx: 5, ny: 3, nz: 3, r: 0.1, pattern: fcc,
              material: table4, cde: true}
planar_walls:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: table4}
pore_springs:
  - {pairs: same_cde, gap: 0.03, set: inside}
