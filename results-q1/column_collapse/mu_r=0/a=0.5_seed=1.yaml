description: column collapse at a = 0.5 (L0 = 0.1 m), packing seed 1, mu_r = 0, released
  after settling 0.1 s
time:
  dt: 1.0e-05
  end: 0.92
output:
  series_interval: 0.01
  frame_interval: 0.1
gravity:
  magnitude: 9.81
materials:
  grain:
    rho: 2500
    k_en: 1.0e7
    k_es: 5.0e6
    eta_en: 300
    eta_es: 150
    mu: 0.5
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
elements:
- id: 52
  x:
  - 0.0160553846196511
  - 0.0111807223001486
  r: 0.0059954957850732
  material: grain
  group: column
- id: 53
  x:
  - 0.0940444866178525
  - 0.019762763427263
  r: 0.0059420055071735
  material: grain
  group: column
- id: 54
  x:
  - 0.0084389373307298
  - 0.0203427103841402
  r: 0.0057686491270795
  material: grain
  group: column
- id: 55
  x:
  - 0.025524190731504
  - 0.0306116090835893
  r: 0.0057546973735283
  material: grain
  group: column
- id: 56
  x:
  - 0.006995913209659
  - 0.0387911872722478
  r: 0.0057378178842478
  material: grain
  group: column
- id: 57
  x:
  - 0.0535880167186653
  - 0.04139803570854
  r: 0.0057236565693174
  material: grain
  group: column
- id: 58
  x:
  - 0.032575181205761
  - 0.0396107327691463
  r: 0.0056786626340231
  material: grain
  group: column
- id: 59
  x:
  - 0.0297698255245606
  - 0.0200426592737425
  r: 0.0056360669967669
  material: grain
  group: column
- id: 60
  x:
  - 0.0856796499080618
  - 0.0117044804995526
  r: 0.0056307011667362
  material: grain
  group: column
- id: 61
  x:
  - 0.0627864140422475
  - 0.0219957759043547
  r: 0.0055879932113246
  material: grain
  group: column
- id: 62
  x:
  - 0.0836452788757352
  - 0.0394685347511271
  r: 0.0055257887838235
  material: grain
  group: column
- id: 63
  x:
  - 0.0160761205639011
  - 0.0495538782421641
  r: 0.0054964706576433
  material: grain
  group: column
- id: 64
  x:
  - 0.0369397345197032
  - 0.0285511428790652
  r: 0.0054915635145254
  material: grain
  group: column
- id: 65
  x:
  - 0.0893344607142499
  - 0.0301092927255996
  r: 0.0054275416056865
  material: grain
  group: column
- id: 66
  x:
  - 0.0945853269480001
  - 0.0395963211495961
  r: 0.0054163585009666
  material: grain
  group: column
- id: 67
  x:
  - 0.0180964563782122
  - 0.0388837948553194
  r: 0.0053634099467611
  material: grain
  group: column
- id: 68
  x:
  - 0.0747986423264108
  - 0.0103340205787961
  r: 0.0053371469312084
  material: grain
  group: column
- id: 69
  x:
  - 0.0427888943483694
  - 0.0436688648092609
  r: 0.0053124710584643
  material: grain
  group: column
- id: 70
  x:
  - 0.0052901738856859
  - 0.0496866707710284
  r: 0.005290669280439
  material: grain
  group: column
- id: 71
  x:
  - 0.0798582095617705
  - 0.0495148075370528
  r: 0.0052108407379506
  material: grain
  group: column
- id: 72
  x:
  - 0.0644994602233125
  - 0.0410237000204377
  r: 0.0051957043460911
  material: grain
  group: column
- id: 73
  x:
  - 0.0466222151933159
  - 0.0330197334719353
  r: 0.0051731902844203
  material: grain
  group: column
- id: 74
  x:
  - 0.0901969571979146
  - 0.0491894913423911
  r: 0.0051331231503445
  material: grain
  group: column
- id: 75
  x:
  - 0.019193944355242
  - 0.0218102707927518
  r: 0.0050873415788488
  material: grain
  group: column
- id: 76
  x:
  - 0.0691007188158198
  - 0.0305694447818409
  r: 0.0050601579950031
  material: grain
  group: column
- id: 77
  x:
  - 0.0050581614722477
  - 0.0100578335556138
  r: 0.0050595147769617
  material: grain
  group: column
- id: 78
  x:
  - 0.0733300573748845
  - 0.020612655503313
  r: 0.0050461343597019
  material: grain
  group: column
- id: 79
  x:
  - 0.0696228631253827
  - 0.049874335003193
  r: 0.0050310397928229
  material: grain
  group: column
- id: 80
  x:
  - 0.0269544849693573
  - 0.009796542696595
  r: 0.0049917599031784
  material: grain
  group: column
- id: 81
  x:
  - 0.0457941276097628
  - 0.0098775031665729
  r: 0.0049098758149405
  material: grain
  group: column
- id: 82
  x:
  - 0.0646639703050891
  - 0.0116893284672959
  r: 0.0048887184341115
  material: grain
  group: column
- id: 83
  x:
  - 0.0132006915236868
  - 0.0298765533368837
  r: 0.0048885294016527
  material: grain
  group: column
- id: 84
  x:
  - 0.0790293297682922
  - 0.0301441268526315
  r: 0.0048779734593278
  material: grain
  group: column
- id: 85
  x:
  - 0.0593356183316002
  - 0.0323815773813232
  r: 0.0048719307996494
  material: grain
  group: column
- id: 86
  x:
  - 0.0597837748615426
  - 0.0499144446857965
  r: 0.0048082843381004
  material: grain
  group: column
- id: 87
  x:
  - 0.0262409274750627
  - 0.0479506935269008
  r: 0.0047943385133294
  material: grain
  group: column
- id: 88
  x:
  - 0.0553495285600548
  - 0.0096418972573248
  r: 0.0046488664602382
  material: grain
  group: column
- id: 89
  x:
  - 0.0829066253550846
  - 0.0215245232793174
  r: 0.0045738227096474
  material: grain
  group: column
- id: 90
  x:
  - 0.0395023231877828
  - 0.0169691765587468
  r: 0.0045710173687939
  material: grain
  group: column
- id: 91
  x:
  - 0.0353068713153852
  - 0.0500271688757405
  r: 0.0045065462953333
  material: grain
  group: column
- id: 92
  x:
  - 0.0955285924689494
  - 0.0094559921108118
  r: 0.0044727210697475
  material: grain
  group: column
- id: 93
  x:
  - 0.0740123317137304
  - 0.0415643172275892
  r: 0.0043340699782811
  material: grain
  group: column
- id: 94
  x:
  - 0.0454143994625966
  - 0.0236058177156627
  r: 0.0043183586495875
  material: grain
  group: column
- id: 95
  x:
  - 0.0494889962253885
  - 0.0504861698553394
  r: 0.0042462177738761
  material: grain
  group: column
- id: 96
  x:
  - 0.0041622027331164
  - 0.0293052760250776
  r: 0.0041628293080069
  material: grain
  group: column
- id: 97
  x:
  - 0.0536753277344563
  - 0.0253801425082113
  r: 0.0041319203862911
  material: grain
  group: column
- id: 98
  x:
  - 0.0360097735436333
  - 0.0090383841072595
  r: 0.0040958023656884
  material: grain
  group: column
- id: 99
  x:
  - 0.0509979160040622
  - 0.0172172498700042
  r: 0.0040874965513437
  material: grain
  group: column
stability:
  overlap_tolerance: 0.05
