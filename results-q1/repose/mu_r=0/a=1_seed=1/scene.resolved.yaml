# Resolved by edem from results-quick/repose/mu_r=0/a=1_seed=1.yaml
# (fnv1a64:e4e835ab77cc64d4). Every parameter is written out; `edem run` on this file repeats the run.
description: column collapse at a = 1 (L0 = 0.1 m), packing seed 1, mu_r = 0, released after settling 0.1 s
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
elements:
  - id: 136
    x:
      - 0.0722960187643801
      - 0.0353805679966263
    r: 0.0059954957850732
    material: grain
    group: column
  - id: 137
    x:
      - 0.072678882335659
      - 0.0803400104642767
    r: 0.0059453760807576
    material: grain
    group: column
  - id: 138
    x:
      - 0.0511859841755283
      - 0.0620392695847884
    r: 0.0059420055071735
    material: grain
    group: column
  - id: 139
    x:
      - 0.0531394699472285
      - 0.0987301667975854
    r: 0.005916664206772
    material: grain
    group: column
  - id: 140
    x:
      - 0.0705999468937088
      - 0.0180724843560426
    r: 0.0059057813517043
    material: grain
    group: column
  - id: 141
    x:
      - 0.0148016627935307
      - 0.0706127508444605
    r: 0.0058816785994829
    material: grain
    group: column
  - id: 142
    x:
      - 0.0584558436478909
      - 0.0460867471759032
    r: 0.005880347834976
    material: grain
    group: column
  - id: 143
    x:
      - 0.073465674201325
      - 0.0685966986947534
    r: 0.0058253803273581
    material: grain
    group: column
  - id: 144
    x:
      - 0.0231674271417772
      - 0.0501623334298793
    r: 0.0057878780598425
    material: grain
    group: column
  - id: 145
    x:
      - 0.0072288835311071
      - 0.0178215900793794
    r: 0.0057743335815181
    material: grain
    group: column
  - id: 146
    x:
      - 0.0343548709791712
      - 0.0472353797648056
    r: 0.0057686491270795
    material: grain
    group: column
  - id: 147
    x:
      - 0.0262551058368065
      - 0.0390411756013186
    r: 0.0057546973735283
    material: grain
    group: column
  - id: 148
    x:
      - 0.062182084088678
      - 0.0660134404641648
    r: 0.0057512305464375
    material: grain
    group: column
  - id: 149
    x:
      - 0.0589385779345977
      - 0.0183319611899941
    r: 0.0057378178842478
    material: grain
    group: column
  - id: 150
    x:
      - 0.0700300690437672
      - 0.0468748324206798
    r: 0.0057236565693174
    material: grain
    group: column
  - id: 151
    x:
      - 0.0680811243066289
      - 0.0910608624383717
    r: 0.0057203102985364
    material: grain
    group: column
  - id: 152
    x:
      - 0.0942896136975317
      - 0.0718858583296684
    r: 0.0057119189550889
    material: grain
    group: column
  - id: 153
    x:
      - 0.0847312234873148
      - 0.0211194554710655
    r: 0.0056786626340231
    material: grain
    group: column
  - id: 154
    x:
      - 0.0846996081073526
      - 0.0793320480548782
    r: 0.0056466711662499
    material: grain
    group: column
  - id: 155
    x:
      - 0.0171401485563695
      - 0.0264746152190074
    r: 0.0056360669967669
    material: grain
    group: column
  - id: 156
    x:
      - 0.0253154761212161
      - 0.0659347434530018
    r: 0.0056307011667362
    material: grain
    group: column
  - id: 157
    x:
      - 0.0156074523542686
      - 0.0900404085534742
    r: 0.0056115001750896
    material: grain
    group: column
  - id: 158
    x:
      - 0.0943855382025592
      - 0.0297354842384047
    r: 0.0055879932113246
    material: grain
    group: column
  - id: 159
    x:
      - 0.005618697588489
      - 0.0290415562980139
    r: 0.005560831925771
    material: grain
    group: column
  - id: 160
    x:
      - 0.0832232353581
      - 0.0100183542522718
    r: 0.0055257887838235
    material: grain
    group: column
  - id: 161
    x:
      - 0.0229153474041849
      - 0.0786004018289842
    r: 0.0055047028667633
    material: grain
    group: column
  - id: 162
    x:
      - 0.0908521353429498
      - 0.0609037058443396
    r: 0.0055011442006654
    material: grain
    group: column
  - id: 163
    x:
      - 0.0412493531807869
      - 0.0563739849121835
    r: 0.0054964706576433
    material: grain
    group: column
  - id: 164
    x:
      - 0.0442967719007971
      - 0.0095665067025107
    r: 0.0054915635145254
    material: grain
    group: column
  - id: 165
    x:
      - 0.0231893494866521
      - 0.0981302115553781
    r: 0.0054761766706177
    material: grain
    group: column
  - id: 166
    x:
      - 0.0945616464117695
      - 0.0506106072683721
    r: 0.0054408143275461
    material: grain
    group: column
  - id: 167
    x:
      - 0.0286780753706437
      - 0.0878898375025292
    r: 0.0054275416056865
    material: grain
    group: column
  - id: 168
    x:
      - 0.0054158924073493
      - 0.0553992661064723
    r: 0.0054163585009666
    material: grain
    group: column
  - id: 169
    x:
      - 0.069885997161204
      - 0.0579774217862599
    r: 0.0053821727402666
    material: grain
    group: column
  - id: 170
    x:
      - 0.0913953870865144
      - 0.0402757145946226
    r: 0.0053701394416445
    material: grain
    group: column
  - id: 171
    x:
      - 0.0339953116899598
      - 0.0972794943486113
    r: 0.0053634099467611
    material: grain
    group: column
  - id: 172
    x:
      - 0.0246823421334962
      - 0.0092113558113096
    r: 0.0053371469312084
    material: grain
    group: column
  - id: 173
    x:
      - 0.0946879217827273
      - 0.0952759702012954
    r: 0.0053124710584643
    material: grain
    group: column
  - id: 174
    x:
      - 0.0153462696596519
      - 0.0372608483976676
    r: 0.0052991697500342
    material: grain
    group: column
  - id: 175
    x:
      - 0.0371703450463582
      - 0.0365432315505531
    r: 0.005290669280439
    material: grain
    group: column
  - id: 176
    x:
      - 0.0124801019580341
      - 0.047410594975327
    r: 0.0052479732286107
    material: grain
    group: column
  - id: 177
    x:
      - 0.044780577478879
      - 0.0437831896078622
    r: 0.0052140994694105
    material: grain
    group: column
  - id: 178
    x:
      - 0.0052062989347903
      - 0.0761694917702159
    r: 0.0052108407379506
    material: grain
    group: column
  - id: 179
    x:
      - 0.0141506638605092
      - 0.0093112383165109
    r: 0.0051957043460911
    material: grain
    group: column
  - id: 180
    x:
      - 0.0051929923807246
      - 0.0399058346389607
    r: 0.0051938780862282
    material: grain
    group: column
  - id: 181
    x:
      - 0.0788723406193125
      - 0.0895732145290462
    r: 0.0051731902844203
    material: grain
    group: column
  - id: 182
    x:
      - 0.0938641154699835
      - 0.0093673132630673
    r: 0.0051369148851606
    material: grain
    group: column
  - id: 183
    x:
      - 0.0051331044451844
      - 0.0949390739646994
    r: 0.0051331231503445
    material: grain
    group: column
  - id: 184
    x:
      - 0.0392123054059627
      - 0.0871713113263293
    r: 0.0051312473567319
    material: grain
    group: column
  - id: 185
    x:
      - 0.0949128340807846
      - 0.0826666745797205
    r: 0.0050873415788488
    material: grain
    group: column
  - id: 186
    x:
      - 0.0471540427300484
      - 0.0197301901335369
    r: 0.0050681329822402
    material: grain
    group: column
  - id: 187
    x:
      - 0.0361280381879047
      - 0.0656352813889635
    r: 0.0050601579950031
    material: grain
    group: column
  - id: 188
    x:
      - 0.0751291992643776
      - 0.0992171723199095
    r: 0.0050595147769617
    material: grain
    group: column
  - id: 189
    x:
      - 0.0644090026334741
      - 0.0090322993247256
    r: 0.0050529119597574
    material: grain
    group: column
  - id: 190
    x:
      - 0.02765894160037
      - 0.0283345872069835
    r: 0.0050461343597019
    material: grain
    group: column
  - id: 191
    x:
      - 0.0155683951932071
      - 0.0578627042336816
    r: 0.0050310397928229
    material: grain
    group: column
  - id: 192
    x:
      - 0.0524362718492905
      - 0.0370352585608085
    r: 0.0049917599031784
    material: grain
    group: column
  - id: 193
    x:
      - 0.0049614427726329
      - 0.0657466516104635
    r: 0.0049411777590437
    material: grain
    group: column
  - id: 194
    x:
      - 0.0446939232097894
      - 0.0707347627483056
    r: 0.0049098758149405
    material: grain
    group: column
  - id: 195
    x:
      - 0.0648148416016698
      - 0.0271855635259474
    r: 0.0048887184341115
    material: grain
    group: column
  - id: 196
    x:
      - 0.0491572848056822
      - 0.0883919157325601
    r: 0.0048885294016527
    material: grain
    group: column
  - id: 197
    x:
      - 0.0951269733544755
      - 0.0192980362496417
    r: 0.0048779734593278
    material: grain
    group: column
  - id: 198
    x:
      - 0.0841588796135755
      - 0.0688276073502133
    r: 0.0048719307996494
    material: grain
    group: column
  - id: 199
    x:
      - 0.0373407828448108
      - 0.0172074707507235
    r: 0.0048454689358243
    material: grain
    group: column
  - id: 200
    x:
      - 0.0545565057855399
      - 0.0086841812397688
    r: 0.0048082843381004
    material: grain
    group: column
  - id: 201
    x:
      - 0.0848417727215576
      - 0.0975551361232438
    r: 0.0047943385133294
    material: grain
    group: column
  - id: 202
    x:
      - 0.0534490030995775
      - 0.0273109079066024
    r: 0.0047873243144938
    material: grain
    group: column
  - id: 203
    x:
      - 0.0310154280048317
      - 0.0572334666072926
    r: 0.0047762159697975
    material: grain
    group: column
  - id: 204
    x:
      - 0.0279556035721677
      - 0.0186443823657682
    r: 0.0046513673014659
    material: grain
    group: column
  - id: 205
    x:
      - 0.0540809308238819
      - 0.0725334693822766
    r: 0.0046488664602382
    material: grain
    group: column
  - id: 206
    x:
      - 0.0372023922132024
      - 0.0266521412717376
    r: 0.0046037125510478
    material: grain
    group: column
  - id: 207
    x:
      - 0.0814592086214325
      - 0.0406462077913999
    r: 0.0045738227096474
    material: grain
    group: column
  - id: 208
    x:
      - 0.0837875278931174
      - 0.031325435688596
    r: 0.0045710173687939
    material: grain
    group: column
  - id: 209
    x:
      - 0.0629849447886827
      - 0.0762927588172938
    r: 0.0045598712448139
    material: grain
    group: column
  - id: 210
    x:
      - 0.055606104553655
      - 0.0815602344001424
    r: 0.0045065462953333
    material: grain
    group: column
  - id: 211
    x:
      - 0.0618505290930596
      - 0.0360649950923768
    r: 0.0044727210697475
    material: grain
    group: column
  - id: 212
    x:
      - 0.03444098571343
      - 0.0083315015735796
    r: 0.0044415460853464
    material: grain
    group: column
  - id: 213
    x:
      - 0.0499784933423148
      - 0.0518153651662916
    r: 0.004353940185955
    material: grain
    group: column
  - id: 214
    x:
      - 0.0066808491695288
      - 0.0855994742005147
    r: 0.0043340699782811
    material: grain
    group: column
  - id: 215
    x:
      - 0.0047168419512515
      - 0.0080416064331034
    r: 0.0043234327578119
    material: grain
    group: column
  - id: 216
    x:
      - 0.0450662996553188
      - 0.0308663631821703
    r: 0.0043183586495875
    material: grain
    group: column
  - id: 217
    x:
      - 0.0314519517041699
      - 0.0737559750951914
    r: 0.0043109550023378
    material: grain
    group: column
  - id: 218
    x:
      - 0.0434664946063789
      - 0.0955587787733635
    r: 0.0042631698834235
    material: grain
    group: column
  - id: 219
    x:
      - 0.0780333528563642
      - 0.0528292809422875
    r: 0.0042535002743798
    material: grain
    group: column
  - id: 220
    x:
      - 0.0604602565860321
      - 0.0560127629849953
    r: 0.0042462177738761
    material: grain
    group: column
  - id: 221
    x:
      - 0.0581870591622453
      - 0.0899168517626828
    r: 0.0042400331308937
    material: grain
    group: column
  - id: 222
    x:
      - 0.0389468567857554
      - 0.077826021960838
    r: 0.004218096888243
    material: grain
    group: column
  - id: 223
    x:
      - 0.0736348152406598
      - 0.0084421608313144
    r: 0.0041936047517049
    material: grain
    group: column
  - id: 224
    x:
      - 0.0631988958231836
      - 0.099682432944229
    r: 0.0041878104015272
    material: grain
    group: column
  - id: 225
    x:
      - 0.0132286928241921
      - 0.0995337435803096
    r: 0.004175461668127
    material: grain
    group: column
  - id: 226
    x:
      - 0.0471962279683174
      - 0.079455361337848
    r: 0.0041628293080069
    material: grain
    group: column
  - id: 227
    x:
      - 0.0852204089545813
      - 0.0485028554396737
    r: 0.0041367399962918
    material: grain
    group: column
  - id: 228
    x:
      - 0.0134655902395591
      - 0.0805359915874415
    r: 0.0041319203862911
    material: grain
    group: column
  - id: 229
    x:
      - 0.0193640652135177
      - 0.0170013960688019
    r: 0.0040958023656884
    material: grain
    group: column
  - id: 230
    x:
      - 0.0798612728394032
      - 0.0609668218138726
    r: 0.0040874965513437
    material: grain
    group: column
  - id: 231
    x:
      - 0.0764020292963084
      - 0.0261897076876585
    r: 0.0040748679287688
    material: grain
    group: column
  - id: 232
    x:
      - 0.0880464319325811
      - 0.0886856546371063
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
