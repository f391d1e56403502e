# Resolved by edem from results-quick/repose/mu_r=0.2/a=1_seed=1.yaml
# (fnv1a64:62e77793d5fdc21c). Every parameter is written out; `edem run` on this file repeats the run.
description: column collapse at a = 1 (L0 = 0.1 m), packing seed 1, mu_r = 0.2, released after settling 0.1 s
time:
  dt: 1e-05
  end: 1.08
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
    mu_r: 0.2
    k_r_factor: 2.25
    eta_r: 0.3
generators:
  - element_line:
      from:
        - -0.6200000000000001
        - 0.0
      to:
        - 0.73
        - 0.0
      r: 0.005
      material: grain
      group: floor
planar_walls:
  - type: plane
    point:
      - 0.73
      - 0.0
    normal:
      - -1.0
      - 0.0
    material: grain
  - type: plane
    point:
      - -0.6200000000000001
      - 0.0
    normal:
      - 1.0
      - 0.0
    material: grain
contact_law:
  rolling: elastic_plastic
  normal: linear
  twisting: off
  expected_overlap: 0.02
elements:
  - id: 136
    x:
      - 0.072233380618949
      - 0.0353728963580285
    r: 0.0059954957850732
    material: grain
    group: column
  - id: 137
    x:
      - 0.0730879861410061
      - 0.0802531938408105
    r: 0.0059453760807576
    material: grain
    group: column
  - id: 138
    x:
      - 0.0513449978270502
      - 0.0621044770701692
    r: 0.0059420055071735
    material: grain
    group: column
  - id: 139
    x:
      - 0.0529798901396742
      - 0.0985875588528022
    r: 0.005916664206772
    material: grain
    group: column
  - id: 140
    x:
      - 0.0703861672985146
      - 0.0181846639772442
    r: 0.0059057813517043
    material: grain
    group: column
  - id: 141
    x:
      - 0.0149085751075032
      - 0.0712309421204891
    r: 0.0058816785994829
    material: grain
    group: column
  - id: 142
    x:
      - 0.0582689161333606
      - 0.0462680026281545
    r: 0.005880347834976
    material: grain
    group: column
  - id: 143
    x:
      - 0.0736555043945098
      - 0.0684974672855874
    r: 0.0058253803273581
    material: grain
    group: column
  - id: 144
    x:
      - 0.0231108741083689
      - 0.0502954238810491
    r: 0.0057878780598425
    material: grain
    group: column
  - id: 145
    x:
      - 0.0070190639966459
      - 0.0179510682196536
    r: 0.0057743335815181
    material: grain
    group: column
  - id: 146
    x:
      - 0.0342942157550494
      - 0.0473896436410099
    r: 0.0057686491270795
    material: grain
    group: column
  - id: 147
    x:
      - 0.0262109092413967
      - 0.0391774678820277
    r: 0.0057546973735283
    material: grain
    group: column
  - id: 148
    x:
      - 0.0623243110799219
      - 0.0661264293962329
    r: 0.0057512305464375
    material: grain
    group: column
  - id: 149
    x:
      - 0.0587475468421731
      - 0.0184825126706824
    r: 0.0057378178842478
    material: grain
    group: column
  - id: 150
    x:
      - 0.0698555354525242
      - 0.0468444040025364
    r: 0.0057236565693174
    material: grain
    group: column
  - id: 151
    x:
      - 0.0680493486643995
      - 0.0907738808164616
    r: 0.0057203102985364
    material: grain
    group: column
  - id: 152
    x:
      - 0.0942889828931548
      - 0.0722481390982953
    r: 0.0057119189550889
    material: grain
    group: column
  - id: 153
    x:
      - 0.0847361585202257
      - 0.0212171668338038
    r: 0.0056786626340231
    material: grain
    group: column
  - id: 154
    x:
      - 0.0848706820395158
      - 0.079114011030188
    r: 0.0056466711662499
    material: grain
    group: column
  - id: 155
    x:
      - 0.0170590450391516
      - 0.0266249085770358
    r: 0.0056360669967669
    material: grain
    group: column
  - id: 156
    x:
      - 0.0251860861381177
      - 0.0660505230340611
    r: 0.0056307011667362
    material: grain
    group: column
  - id: 157
    x:
      - 0.0152842323275229
      - 0.0906820459113137
    r: 0.0056115001750896
    material: grain
    group: column
  - id: 158
    x:
      - 0.0944065824665993
      - 0.0298051549240188
    r: 0.0055879932113246
    material: grain
    group: column
  - id: 159
    x:
      - 0.0055608227183489
      - 0.0291918016784378
    r: 0.005560831925771
    material: grain
    group: column
  - id: 160
    x:
      - 0.0829656229043631
      - 0.0101525139327419
    r: 0.0055257887838235
    material: grain
    group: column
  - id: 161
    x:
      - 0.0228757923313041
      - 0.0794842961292888
    r: 0.0055047028667633
    material: grain
    group: column
  - id: 162
    x:
      - 0.0915924386276223
      - 0.0611812208219238
    r: 0.0055011442006654
    material: grain
    group: column
  - id: 163
    x:
      - 0.041199077494687
      - 0.0568233208476452
    r: 0.0054964706576433
    material: grain
    group: column
  - id: 164
    x:
      - 0.0440397257830281
      - 0.0096784853919432
    r: 0.0054915635145254
    material: grain
    group: column
  - id: 165
    x:
      - 0.0232099002023125
      - 0.0984353366500343
    r: 0.0054761766706177
    material: grain
    group: column
  - id: 166
    x:
      - 0.0945614905152216
      - 0.0506503240349489
    r: 0.0054408143275461
    material: grain
    group: column
  - id: 167
    x:
      - 0.0287847525626555
      - 0.0886814127984772
    r: 0.0054275416056865
    material: grain
    group: column
  - id: 168
    x:
      - 0.0054152453921564
      - 0.0559183988284145
    r: 0.0054163585009666
    material: grain
    group: column
  - id: 169
    x:
      - 0.0698769564736286
      - 0.0579478293791011
    r: 0.0053821727402666
    material: grain
    group: column
  - id: 170
    x:
      - 0.09135304941523
      - 0.0403278436515101
    r: 0.0053701394416445
    material: grain
    group: column
  - id: 171
    x:
      - 0.034044197972305
      - 0.0981037351906549
    r: 0.0053634099467611
    material: grain
    group: column
  - id: 172
    x:
      - 0.0244418257126475
      - 0.0093319671899866
    r: 0.0053371469312084
    material: grain
    group: column
  - id: 173
    x:
      - 0.0946879893378209
      - 0.095724432463997
    r: 0.0053124710584643
    material: grain
    group: column
  - id: 174
    x:
      - 0.0152992551376144
      - 0.0374165660705117
    r: 0.0052991697500342
    material: grain
    group: column
  - id: 175
    x:
      - 0.0369646051323523
      - 0.036659469636785
    r: 0.005290669280439
    material: grain
    group: column
  - id: 176
    x:
      - 0.0123569925315296
      - 0.0478239252966833
    r: 0.0052479732286107
    material: grain
    group: column
  - id: 177
    x:
      - 0.0446781177868718
      - 0.043821966993736
    r: 0.0052140994694105
    material: grain
    group: column
  - id: 178
    x:
      - 0.0052072666835031
      - 0.0766039142096045
    r: 0.0052108407379506
    material: grain
    group: column
  - id: 179
    x:
      - 0.013909522846358
      - 0.0094152116249937
    r: 0.0051957043460911
    material: grain
    group: column
  - id: 180
    x:
      - 0.005191774639196
      - 0.0402300600826226
    r: 0.0051938780862282
    material: grain
    group: column
  - id: 181
    x:
      - 0.0788928203402377
      - 0.089735459791065
    r: 0.0051731902844203
    material: grain
    group: column
  - id: 182
    x:
      - 0.0936049373633568
      - 0.0094706162922238
    r: 0.0051369148851606
    material: grain
    group: column
  - id: 183
    x:
      - 0.0051330607347332
      - 0.0954349139263362
    r: 0.0051331231503445
    material: grain
    group: column
  - id: 184
    x:
      - 0.0392069074556116
      - 0.0869904322240909
    r: 0.0051312473567319
    material: grain
    group: column
  - id: 185
    x:
      - 0.09491286718202
      - 0.0830288862513255
    r: 0.0050873415788488
    material: grain
    group: column
  - id: 186
    x:
      - 0.0467535545326265
      - 0.0198815578995916
    r: 0.0050681329822402
    material: grain
    group: column
  - id: 187
    x:
      - 0.0358759086615244
      - 0.0659390110648783
    r: 0.0050601579950031
    material: grain
    group: column
  - id: 188
    x:
      - 0.0748517693638355
      - 0.0991362756757535
    r: 0.0050595147769617
    material: grain
    group: column
  - id: 189
    x:
      - 0.06415720982828
      - 0.0091497075977382
    r: 0.0050529119597574
    material: grain
    group: column
  - id: 190
    x:
      - 0.0276245006063943
      - 0.0284700513680162
    r: 0.0050461343597019
    material: grain
    group: column
  - id: 191
    x:
      - 0.0156297672996016
      - 0.0581103585686947
    r: 0.0050310397928229
    material: grain
    group: column
  - id: 192
    x:
      - 0.0523803319452095
      - 0.0371308776399039
    r: 0.0049917599031784
    material: grain
    group: column
  - id: 193
    x:
      - 0.0050566446603974
      - 0.0662695374332201
    r: 0.0049411777590437
    material: grain
    group: column
  - id: 194
    x:
      - 0.0446612638378878
      - 0.0706524016462758
    r: 0.0049098758149405
    material: grain
    group: column
  - id: 195
    x:
      - 0.0646423701549257
      - 0.0273240015173615
    r: 0.0048887184341115
    material: grain
    group: column
  - id: 196
    x:
      - 0.0491519228143535
      - 0.0882090151240141
    r: 0.0048885294016527
    material: grain
    group: column
  - id: 197
    x:
      - 0.0951264473391247
      - 0.0193655472925638
    r: 0.0048779734593278
    material: grain
    group: column
  - id: 198
    x:
      - 0.0843515849697493
      - 0.0686084721367104
    r: 0.0048719307996494
    material: grain
    group: column
  - id: 199
    x:
      - 0.0370829753751786
      - 0.0173212551530297
    r: 0.0048454689358243
    material: grain
    group: column
  - id: 200
    x:
      - 0.0543025121693643
      - 0.0088152362257587
    r: 0.0048082843381004
    material: grain
    group: column
  - id: 201
    x:
      - 0.0847906481794104
      - 0.0977704986815132
    r: 0.0047943385133294
    material: grain
    group: column
  - id: 202
    x:
      - 0.0531402976602891
      - 0.0273852198337355
    r: 0.0047873243144938
    material: grain
    group: column
  - id: 203
    x:
      - 0.0309427936887289
      - 0.0573847245267523
    r: 0.0047762159697975
    material: grain
    group: column
  - id: 204
    x:
      - 0.0276987287094394
      - 0.0187735422795762
    r: 0.0046513673014659
    material: grain
    group: column
  - id: 205
    x:
      - 0.0540529113079518
      - 0.0724302234308317
    r: 0.0046488664602382
    material: grain
    group: column
  - id: 206
    x:
      - 0.0371248881528684
      - 0.0267682841070129
    r: 0.0046037125510478
    material: grain
    group: column
  - id: 207
    x:
      - 0.0814140301294821
      - 0.0406071585039818
    r: 0.0045738227096474
    material: grain
    group: column
  - id: 208
    x:
      - 0.0843833463435335
      - 0.0314606122946549
    r: 0.0045710173687939
    material: grain
    group: column
  - id: 209
    x:
      - 0.063319198298843
      - 0.0763892302871708
    r: 0.0045598712448139
    material: grain
    group: column
  - id: 210
    x:
      - 0.055688649556419
      - 0.0814381232977706
    r: 0.0045065462953333
    material: grain
    group: column
  - id: 211
    x:
      - 0.0618140268502352
      - 0.0363762426190634
    r: 0.0044727210697475
    material: grain
    group: column
  - id: 212
    x:
      - 0.0341814712020398
      - 0.0084675419468741
    r: 0.0044415460853464
    material: grain
    group: column
  - id: 213
    x:
      - 0.0497490525417322
      - 0.0519342553419375
    r: 0.004353940185955
    material: grain
    group: column
  - id: 214
    x:
      - 0.0064760763102223
      - 0.0860636959129934
    r: 0.0043340699782811
    material: grain
    group: column
  - id: 215
    x:
      - 0.0044712440714472
      - 0.0081804278532133
    r: 0.0043234327578119
    material: grain
    group: column
  - id: 216
    x:
      - 0.0448780529416552
      - 0.031210286955135
    r: 0.0043183586495875
    material: grain
    group: column
  - id: 217
    x:
      - 0.0310617393785795
      - 0.0740690640773223
    r: 0.0043109550023378
    material: grain
    group: column
  - id: 218
    x:
      - 0.043296785082823
      - 0.0954474950619035
    r: 0.0042631698834235
    material: grain
    group: column
  - id: 219
    x:
      - 0.0779836844398283
      - 0.052627374991509
    r: 0.0042535002743798
    material: grain
    group: column
  - id: 220
    x:
      - 0.0604152045539006
      - 0.0561643555907054
    r: 0.0042462177738761
    material: grain
    group: column
  - id: 221
    x:
      - 0.0581338497684078
      - 0.0898359093103157
    r: 0.0042400331308937
    material: grain
    group: column
  - id: 222
    x:
      - 0.0388016607338242
      - 0.0776503819187879
    r: 0.004218096888243
    material: grain
    group: column
  - id: 223
    x:
      - 0.07338186398776
      - 0.008544010404917
    r: 0.0041936047517049
    material: grain
    group: column
  - id: 224
    x:
      - 0.0630567160008348
      - 0.0993318973082682
    r: 0.0041878104015272
    material: grain
    group: column
  - id: 225
    x:
      - 0.0131143747740495
      - 0.1002253059566614
    r: 0.004175461668127
    material: grain
    group: column
  - id: 226
    x:
      - 0.0470172004876188
      - 0.0794133683639869
    r: 0.0041628293080069
    material: grain
    group: column
  - id: 227
    x:
      - 0.0852465501008411
      - 0.0484288612781353
    r: 0.0041367399962918
    material: grain
    group: column
  - id: 228
    x:
      - 0.0133810115291165
      - 0.0811268825339524
    r: 0.0041319203862911
    material: grain
    group: column
  - id: 229
    x:
      - 0.0191110127012796
      - 0.0171131337305421
    r: 0.0040958023656884
    material: grain
    group: column
  - id: 230
    x:
      - 0.0802089504892916
      - 0.0606651535941506
    r: 0.0040874965513437
    material: grain
    group: column
  - id: 231
    x:
      - 0.076345889591045
      - 0.0261855902322676
    r: 0.0040748679287688
    material: grain
    group: column
  - id: 232
    x:
      - 0.0880870890986677
      - 0.0890937303161828
    r: 0.0040440332336616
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
  skin: 0.0012560268288393528
perturb:
  seed: 0
  amplitude: 0
