contact_law:
  rolling: elastic_plastic
description: 'column collapse at a = 0.5: settling behind the gate'
generators:
- element_line:
    from:
    - 0.005
    - 0.0
    group: floor
    material: grain
    r: 0.005
    to:
    - 0.515
    - 0.0
- random_packing:
    box:
    - - 0
      - 0.005
    - - 0.1
      - 0.055
    fraction: 0.78
    group: column
    material: grain
    radii:
      range:
      - 0.004
      - 0.006
    seed: 1
gravity:
  magnitude: 9.81
materials:
  grain:
    eta_en: 300
    eta_es: 150
    k_en: 1.0e7
    k_es: 5.0e6
    mu: 0.5
    mu_r: 0.1
    rho: 2500
output:
  series_interval: 0.01
  frame_interval: 0.1
planar_walls:
- material: grain
  normal:
  - 1
  - 0
  point:
  - 0
  - 0
  type: plane
- material: grain
  normal:
  - -1.0
  - 0.0
  point:
  - 0.515
  - 0.0
  type: plane
- type: plane
  point:
  - 0.1
  - 0.0
  normal:
  - -1.0
  - 0.0
  material: grain
time:
  dt: 1.0e-05
  end: 0.1
