# Resolved by edem from results-quick/column_collapse/mu_r=0.1/a=0.5_seed=1.settle.yaml
# (fnv1a64:599b0444bf77b373). Every parameter is written out; `edem run` on this file repeats the run.
contact_law:
  rolling: elastic_plastic
  normal: linear
  twisting: off
  expected_overlap: 0.02
description: "column collapse at a = 0.5: settling behind the gate"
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
        -
          - 0
          - 0.005
        -
          - 0.1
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
  vector: [0, -9.81]
materials:
  grain:
    eta_en: 300
    eta_es: 150
    k_en: 1e+07
    k_es: 5e+06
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
  skin: 0.0012582382328451534
stability:
  energy_growth: 0.5
  overlap_tolerance: 0.01
  max_overlap: 0.5
  check_every: 10
perturb:
  seed: 0
  amplitude: 0
