# Resolved by edem from results-quick/column_collapse/mu_r=0.1/a=0.5_seed=1.yaml
# (fnv1a64:2dddb640813ad844). Every parameter is written out; `edem run` on this file repeats the run.
description: column collapse at a = 0.5 (L0 = 0.1 m), packing seed 1, mu_r = 0.1, released after settling 0.1 s
time:
  dt: 1e-05
  end: 0.92
  safety: 1
  force_dt: false
  dashpots: half_step
output:
  series_interval: 0.01
  frame_interval: 0.1
  vtk: false
  contacts: false
gravity:
  vector: [0, -9.81]
materials:
  grain:
    rho: 2500
    k_en: 1e+07
    k_es: 5e+06
    eta_en: 300
    eta_es: 150
    mu: 0.5
    mu_r: 0.1
    k_r_factor: 2.25
    eta_r: 0.3
generators:
  - element_line:
      from:
        - 0.005
        - 0.0
      to:
        - 0.515
        - 0.0
      r: 0.005
      material: grain
      group: floor
planar_walls:
  - type: plane
    point:
      - 0
      - 0
    normal:
      - 1
      - 0
    material: grain
  - type: plane
    point:
      - 0.515
      - 0.0
    normal:
      - -1.0
      - 0.0
    material: grain
contact_law:
  rolling: elastic_plastic
  normal: linear
  twisting: off
  expected_overlap: 0.02
elements:
  - id: 52
    x:
      - 0.0160486738795635
      - 0.0112237071967971
    r: 0.0059954957850732
    material: grain
    group: column
  - id: 53
    x:
      - 0.0940491955776469
      - 0.0197645275253022
    r: 0.0059420055071735
    material: grain
    group: column
  - id: 54
    x:
      - 0.0084191262444483
      - 0.0203494702293397
    r: 0.0057686491270795
    material: grain
    group: column
  - id: 55
    x:
      - 0.0257605350715079
      - 0.0306966125444562
    r: 0.0057546973735283
    material: grain
    group: column
  - id: 56
    x:
      - 0.0070839884344489
      - 0.0387816496361486
    r: 0.0057378178842478
    material: grain
    group: column
  - id: 57
    x:
      - 0.0535831106364692
      - 0.0414493392905603
    r: 0.0057236565693174
    material: grain
    group: column
  - id: 58
    x:
      - 0.032654238543621
      - 0.0398171957058955
    r: 0.0056786626340231
    material: grain
    group: column
  - id: 59
    x:
      - 0.0297811052610221
      - 0.0200400683648039
    r: 0.0056360669967669
    material: grain
    group: column
  - id: 60
    x:
      - 0.0856801497186913
      - 0.011707236968833
    r: 0.0056307011667362
    material: grain
    group: column
  - id: 61
    x:
      - 0.0627279893285113
      - 0.0220373720845501
    r: 0.0055879932113246
    material: grain
    group: column
  - id: 62
    x:
      - 0.0836449662159038
      - 0.0394672834830294
    r: 0.0055257887838235
    material: grain
    group: column
  - id: 63
    x:
      - 0.0160754235462174
      - 0.0494863786811991
    r: 0.0054964706576433
    material: grain
    group: column
  - id: 64
    x:
      - 0.0369224647808723
      - 0.0285735484147238
    r: 0.0054915635145254
    material: grain
    group: column
  - id: 65
    x:
      - 0.0893462056385253
      - 0.0301151212445498
    r: 0.0054275416056865
    material: grain
    group: column
  - id: 66
    x:
      - 0.0945849924637507
      - 0.039609567085218
    r: 0.0054163585009666
    material: grain
    group: column
  - id: 67
    x:
      - 0.0181849592096679
      - 0.0388337251257294
    r: 0.0053634099467611
    material: grain
    group: column
  - id: 68
    x:
      - 0.0747994928788815
      - 0.0103340144669263
    r: 0.0053371469312084
    material: grain
    group: column
  - id: 69
    x:
      - 0.0428360753160707
      - 0.0439555771436768
    r: 0.0053124710584643
    material: grain
    group: column
  - id: 70
    x:
      - 0.0052901866523217
      - 0.0496631995076155
    r: 0.005290669280439
    material: grain
    group: column
  - id: 71
    x:
      - 0.0798975305995024
      - 0.0495283382478984
    r: 0.0052108407379506
    material: grain
    group: column
  - id: 72
    x:
      - 0.06449553841177
      - 0.0410838548767055
    r: 0.0051957043460911
    material: grain
    group: column
  - id: 73
    x:
      - 0.0466715298546097
      - 0.0330261190614769
    r: 0.0051731902844203
    material: grain
    group: column
  - id: 74
    x:
      - 0.090236789966689
      - 0.0492209743972451
    r: 0.0051331231503445
    material: grain
    group: column
  - id: 75
    x:
      - 0.0192108598406878
      - 0.0218456403580042
    r: 0.0050873415788488
    material: grain
    group: column
  - id: 76
    x:
      - 0.0690978657969948
      - 0.0305698171639872
    r: 0.0050601579950031
    material: grain
    group: column
  - id: 77
    x:
      - 0.0050574575832149
      - 0.0100575837696842
    r: 0.0050595147769617
    material: grain
    group: column
  - id: 78
    x:
      - 0.073264883204091
      - 0.0206030319759002
    r: 0.0050461343597019
    material: grain
    group: column
  - id: 79
    x:
      - 0.0696633030076984
      - 0.0499156016410575
    r: 0.0050310397928229
    material: grain
    group: column
  - id: 80
    x:
      - 0.0269412589824825
      - 0.0098001314209231
    r: 0.0049917599031784
    material: grain
    group: column
  - id: 81
    x:
      - 0.0458141087263598
      - 0.0098758709313398
    r: 0.0049098758149405
    material: grain
    group: column
  - id: 82
    x:
      - 0.0646719876946622
      - 0.0117431268116935
    r: 0.0048887184341115
    material: grain
    group: column
  - id: 83
    x:
      - 0.0132499560545726
      - 0.0298482144457673
    r: 0.0048885294016527
    material: grain
    group: column
  - id: 84
    x:
      - 0.0790262423905518
      - 0.0301456592670513
    r: 0.0048779734593278
    material: grain
    group: column
  - id: 85
    x:
      - 0.0593429946998156
      - 0.0324348879858227
    r: 0.0048719307996494
    material: grain
    group: column
  - id: 86
    x:
      - 0.0598243179113147
      - 0.0499322860805126
    r: 0.0048082843381004
    material: grain
    group: column
  - id: 87
    x:
      - 0.0262751107770041
      - 0.0481230507064707
    r: 0.0047943385133294
    material: grain
    group: column
  - id: 88
    x:
      - 0.0553695990476207
      - 0.0096412136337048
    r: 0.0046488664602382
    material: grain
    group: column
  - id: 89
    x:
      - 0.0828983653626653
      - 0.0215242944603651
    r: 0.0045738227096474
    material: grain
    group: column
  - id: 90
    x:
      - 0.0395115167610169
      - 0.0169580632644967
    r: 0.0045710173687939
    material: grain
    group: column
  - id: 91
    x:
      - 0.0353228633259883
      - 0.050276787468099
    r: 0.0045065462953333
    material: grain
    group: column
  - id: 92
    x:
      - 0.0955282835881273
      - 0.0094562380840302
    r: 0.0044727210697475
    material: grain
    group: column
  - id: 93
    x:
      - 0.0740121952403459
      - 0.041567113905913
    r: 0.0043340699782811
    material: grain
    group: column
  - id: 94
    x:
      - 0.0453911320850211
      - 0.0236224774606786
    r: 0.0043183586495875
    material: grain
    group: column
  - id: 95
    x:
      - 0.0496835781437923
      - 0.0506248471776303
    r: 0.0042462177738761
    material: grain
    group: column
  - id: 96
    x:
      - 0.0041626600745111
      - 0.0293221609852492
    r: 0.0041628293080069
    material: grain
    group: column
  - id: 97
    x:
      - 0.0536355157513972
      - 0.0254719665779314
    r: 0.0041319203862911
    material: grain
    group: column
  - id: 98
    x:
      - 0.035994936248756
      - 0.0090389465423037
    r: 0.0040958023656884
    material: grain
    group: column
  - id: 99
    x:
      - 0.0510172020981211
      - 0.0172161167787919
    r: 0.0040874965513437
    material: grain
    group: column
stability:
  overlap_tolerance: 0.05
  energy_growth: 0.5
  max_overlap: 0.5
  check_every: 10
dimension: 2
damping:
  translational: 0
  rotational: 0
neighbor:
  skin: 0.001258238232845147
perturb:
  seed: 0
  amplitude: 0
