# Resolved by edem from results-quick/column_collapse_3d/mu_r=0.1/a=1_seed=1.settle.yaml
# (fnv1a64:cfeb7dbb3f122345). Every parameter is written out; `edem run` on this file repeats the run.
contact_law:
  rolling: elastic_plastic
  normal: linear
  twisting: off
  expected_overlap: 0.02
description: "column collapse at a = 1: settling behind the gate"
dimension: 3
generators:
  - random_packing:
      box:
        -
          - 0
          - 0
          - 0
        -
          - 0.05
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
  vector: [0, 0, -9.81]
materials:
  grain:
    eta_en: 3.6
    eta_es: 1.8
    k_en: 2e+05
    k_es: 1e+05
    mu: 0.5
    mu_r: 0.1
    rho: 2500
    k_r_factor: 2.25
    eta_r: 0.3
output:
  series_interval: 0.01
  frame_interval: 0.1
  vtk: false
  contacts: false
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
  dt: 6e-06
  end: 0.1
  safety: 1
  force_dt: false
  dashpots: half_step
damping:
  translational: 0
  rotational: 0
neighbor:
  skin: 0.001264130452879062
stability:
  energy_growth: 0.5
  overlap_tolerance: 0.01
  max_overlap: 0.5
  check_every: 10
perturb:
  seed: 0
  amplitude: 0
