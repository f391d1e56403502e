# Resolved by edem from results-quick/repose/mu_r=0.2/a=1_seed=1.settle.yaml
# (fnv1a64:a15e91ef5b8c61eb). Every parameter is written out; `edem run` on this file repeats the run.
contact_law:
  rolling: elastic_plastic
  normal: linear
  twisting: off
  expected_overlap: 0.02
description: "column collapse at a = 1: settling behind the gate"
generators:
  - element_line:
      from:
        - -0.6200000000000001
        - 0.0
      group: floor
      material: grain
      r: 0.005
      to:
        - 0.73
        - 0.0
  - random_packing:
      box:
        -
          - 0
          - 0.005
        -
          - 0.1
          - 0.10500000000000001
      fraction: 0.78
      group: column
      material: grain
      radii:
        range:
          - 0.004
          - 0.006
      seed: 1
gravity:
  vector: [0, -9.81]
materials:
  grain:
    eta_en: 300
    eta_es: 150
    k_en: 1e+07
    k_es: 5e+06
    mu: 0.5
    mu_r: 0.2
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
      - -1.0
      - 0.0
    point:
      - 0.73
      - 0.0
    type: plane
  - material: grain
    normal:
      - 1.0
      - 0.0
    point:
      - -0.6200000000000001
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
  - type: plane
    point:
      - 0.0
      - 0.0
    normal:
      - 1.0
      - 0.0
    material: grain
time:
  dt: 1e-05
  end: 0.1
  safety: 1
  force_dt: false
  dashpots: half_step
dimension: 2
damping:
  translational: 0
  rotational: 0
neighbor:
  skin: 0.0012560268288393612
stability:
  energy_growth: 0.5
  overlap_tolerance: 0.01
  max_overlap: 0.5
  check_every: 10
perturb:
  seed: 0
  amplitude: 0
