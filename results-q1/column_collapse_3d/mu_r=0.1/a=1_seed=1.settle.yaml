contact_law:
  rolling: elastic_plastic
description: 'column collapse at a = 1: settling behind the gate'
dimension: 3
generators:
- random_packing:
    box:
    - - 0
      - 0
      - 0
    - - 0.05
      - 0.04
      - 0.05
    fraction: 0.5
    group: column
    material: grain
    radii:
      range:
      - 0.004
      - 0.006
    seed: 1
gravity:
  vector:
  - 0
  - 0
  - -9.81
materials:
  grain:
    eta_en: 3.6
    eta_es: 1.8
    k_en: 2.0e5
    k_es: 1.0e5
    mu: 0.5
    mu_r: 0.1
    rho: 2500
output:
  series_interval: 0.01
  frame_interval: 0.1
planar_walls:
- material: grain
  normal:
  - 0
  - 0
  - 1
  point:
  - 0
  - 0
  - 0
  type: plane
- material: grain
  normal:
  - 1
  - 0
  - 0
  point:
  - 0
  - 0
  - 0
  type: plane
- material: grain
  normal:
  - 0
  - 1
  - 0
  point:
  - 0
  - 0
  - 0
  type: plane
- material: grain
  normal:
  - 0
  - -1
  - 0
  point:
  - 0
  - 0.04
  - 0
  type: plane
- material: grain
  normal:
  - -1.0
  - 0.0
  - 0.0
  point:
  - 0.335
  - 0.0
  - 0.0
  type: plane
- type: plane
  point:
  - 0.05
  - 0.0
  - 0.0
  normal:
  - -1.0
  - 0.0
  - 0.0
  material: grain
time:
  dt: 6.0e-06
  end: 0.1
