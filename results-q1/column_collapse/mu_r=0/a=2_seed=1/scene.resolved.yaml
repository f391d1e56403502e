# Resolved by edem from results-quick/column_collapse/mu_r=0/a=2_seed=1.yaml
# (fnv1a64:4fa92fd2e681069b). Every parameter is written out; `edem run` on this file repeats the run.
description: column collapse at a = 2 (L0 = 0.1 m), packing seed 1, mu_r = 0, released after settling 0.1 s
time:
  dt: 1e-05
  end: 1.32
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
        - 0.005
        - 0.0
      to:
        - 1.055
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
      - 1.055
      - 0.0
    normal:
      - -1.0
      - 0.0
    material: grain
elements:
  - id: 106
    x:
      - 0.0336134610160363
      - 0.0698767199786043
    r: 0.0059954957850732
    material: grain
    group: column
  - id: 107
    x:
      - 0.0225146917506631
      - 0.0916495980510294
    r: 0.0059806021391428
    material: grain
    group: column
  - id: 108
    x:
      - 0.042692909222912
      - 0.0899083056443973
    r: 0.0059769629914649
    material: grain
    group: column
  - id: 109
    x:
      - 0.0059611008464602
      - 0.1375355653012441
    r: 0.0059631113521475
    material: grain
    group: column
  - id: 110
    x:
      - 0.005945608339238
      - 0.0204289713475594
    r: 0.0059453760807576
    material: grain
    group: column
  - id: 111
    x:
      - 0.0232751418390551
      - 0.0758664789989177
    r: 0.0059420055071735
    material: grain
    group: column
  - id: 112
    x:
      - 0.0730316337283834
      - 0.145806185287696
    r: 0.0059402571300575
    material: grain
    group: column
  - id: 113
    x:
      - 0.081702844296425
      - 0.0209569931368225
    r: 0.005916664206772
    material: grain
    group: column
  - id: 114
    x:
      - 0.0059044181792443
      - 0.1757438006453387
    r: 0.0059057813517043
    material: grain
    group: column
  - id: 115
    x:
      - 0.0297103900716943
      - 0.1493052225445067
    r: 0.0058816785994829
    material: grain
    group: column
  - id: 116
    x:
      - 0.0941218063100572
      - 0.1198165325853471
    r: 0.005880347834976
    material: grain
    group: column
  - id: 117
    x:
      - 0.0472761765551831
      - 0.0185300560535278
    r: 0.0058704997909481
    material: grain
    group: column
  - id: 118
    x:
      - 0.0235126810276511
      - 0.1119461581514495
    r: 0.0058491973087502
    material: grain
    group: column
  - id: 119
    x:
      - 0.0803051950119763
      - 0.191307177797847
    r: 0.0058353052235682
    material: grain
    group: column
  - id: 120
    x:
      - 0.0747553400431856
      - 0.0108197787426046
    r: 0.0058253803273581
    material: grain
    group: column
  - id: 121
    x:
      - 0.0429776826314253
      - 0.048722088562439
    r: 0.0058195193011668
    material: grain
    group: column
  - id: 122
    x:
      - 0.0145140873088195
      - 0.1045274430746392
    r: 0.0058131985324253
    material: grain
    group: column
  - id: 123
    x:
      - 0.0419920032189988
      - 0.078165609856752
    r: 0.0057878780598425
    material: grain
    group: column
  - id: 124
    x:
      - 0.0057735565567723
      - 0.1236200756431892
    r: 0.0057743335815181
    material: grain
    group: column
  - id: 125
    x:
      - 0.0588961452456937
      - 0.1280444642548462
    r: 0.0057686491270795
    material: grain
    group: column
  - id: 126
    x:
      - 0.0626881560953902
      - 0.0571597972428091
    r: 0.005767532334526
    material: grain
    group: column
  - id: 127
    x:
      - 0.0471011892164611
      - 0.1622169362258965
    r: 0.005761267920152
    material: grain
    group: column
  - id: 128
    x:
      - 0.0942262194135336
      - 0.0607205775239432
    r: 0.0057546973735283
    material: grain
    group: column
  - id: 129
    x:
      - 0.0148709827363341
      - 0.19880161926994
    r: 0.0057512305464375
    material: grain
    group: column
  - id: 130
    x:
      - 0.0871923873832744
      - 0.1104900703291453
    r: 0.0057412121345738
    material: grain
    group: column
  - id: 131
    x:
      - 0.0421541249917194
      - 0.0290478166108232
    r: 0.0057378178842478
    material: grain
    group: column
  - id: 132
    x:
      - 0.0603429306391588
      - 0.0204889191903539
    r: 0.0057236565693174
    material: grain
    group: column
  - id: 133
    x:
      - 0.0847414569129452
      - 0.173052364134893
    r: 0.0057203102985364
    material: grain
    group: column
  - id: 134
    x:
      - 0.0498089091751556
      - 0.0394318815632551
    r: 0.0057159888818682
    material: grain
    group: column
  - id: 135
    x:
      - 0.0350220298943134
      - 0.1108735048977669
    r: 0.0057119189550889
    material: grain
    group: column
  - id: 136
    x:
      - 0.0230928650226703
      - 0.0528439966988363
    r: 0.0056956104141174
    material: grain
    group: column
  - id: 137
    x:
      - 0.0521026800414765
      - 0.1372685225697885
    r: 0.0056876089571506
    material: grain
    group: column
  - id: 138
    x:
      - 0.0233828192926148
      - 0.0642505186059697
    r: 0.0056786626340231
    material: grain
    group: column
  - id: 139
    x:
      - 0.0703701831668512
      - 0.0822015301638872
    r: 0.0056626885858772
    material: grain
    group: column
  - id: 140
    x:
      - 0.094344933864837
      - 0.0493086401869921
    r: 0.0056600189069765
    material: grain
    group: column
  - id: 141
    x:
      - 0.0631655318067538
      - 0.1397294893608818
    r: 0.0056467176492708
    material: grain
    group: column
  - id: 142
    x:
      - 0.0570723089670993
      - 0.1566760076480391
    r: 0.0056466711662499
    material: grain
    group: column
  - id: 143
    x:
      - 0.0600571759282568
      - 0.0775879600781317
    r: 0.0056360669967669
    material: grain
    group: column
  - id: 144
    x:
      - 0.0334138389101767
      - 0.0105037001567177
    r: 0.0056307011667362
    material: grain
    group: column
  - id: 145
    x:
      - 0.0492452725800304
      - 0.1028926999425035
    r: 0.0056166253807877
    material: grain
    group: column
  - id: 146
    x:
      - 0.005610718902305
      - 0.1632645378806469
    r: 0.0056115001750896
    material: grain
    group: column
  - id: 147
    x:
      - 0.0055790276349534
      - 0.0526017628047345
    r: 0.0055879932113246
    material: grain
    group: column
  - id: 148
    x:
      - 0.0329508778099746
      - 0.0583186905802981
    r: 0.0055816962759595
    material: grain
    group: column
  - id: 149
    x:
      - 0.0322751925295001
      - 0.1381565880075332
    r: 0.005560831925771
    material: grain
    group: column
  - id: 150
    x:
      - 0.0342197276830924
      - 0.189048138117584
    r: 0.0055494973951506
    material: grain
    group: column
  - id: 151
    x:
      - 0.0685733358405998
      - 0.103462471698022
    r: 0.0055257887838235
    material: grain
    group: column
  - id: 152
    x:
      - 0.0639087397044708
      - 0.1134630833530272
    r: 0.0055047028667633
    material: grain
    group: column
  - id: 153
    x:
      - 0.0509249624935024
      - 0.1766155354488837
    r: 0.0055011442006654
    material: grain
    group: column
  - id: 154
    x:
      - 0.0476801573820749
      - 0.1269970301638614
    r: 0.0054964706576433
    material: grain
    group: column
  - id: 155
    x:
      - 0.0860639614290169
      - 0.010427838632912
    r: 0.0054915635145254
    material: grain
    group: column
  - id: 156
    x:
      - 0.0804534377112827
      - 0.1544856920692913
    r: 0.0054804049666217
    material: grain
    group: column
  - id: 157
    x:
      - 0.015539943124308
      - 0.1875937337818038
    r: 0.0054768089515422
    material: grain
    group: column
  - id: 158
    x:
      - 0.0472471932288701
      - 0.1507907217107066
    r: 0.0054761766706177
    material: grain
    group: column
  - id: 159
    x:
      - 0.0945315143664747
      - 0.077528246316172
    r: 0.0054722596706416
    material: grain
    group: column
  - id: 160
    x:
      - 0.0159610009011299
      - 0.1430511357537666
    r: 0.0054588871680118
    material: grain
    group: column
  - id: 161
    x:
      - 0.0223479541087095
      - 0.0101017915801764
    r: 0.0054444967571657
    material: grain
    group: column
  - id: 162
    x:
      - 0.086834688804632
      - 0.0953733838232846
    r: 0.0054408143275461
    material: grain
    group: column
  - id: 163
    x:
      - 0.0783988545834752
      - 0.0387746526183158
    r: 0.0054275416056865
    material: grain
    group: column
  - id: 164
    x:
      - 0.0880530107009557
      - 0.1622953437187105
    r: 0.0054163585009666
    material: grain
    group: column
  - id: 165
    x:
      - 0.0053848826097718
      - 0.1112127534984989
    r: 0.0053874686943909
    material: grain
    group: column
  - id: 166
    x:
      - 0.0319774800324981
      - 0.0831064517241648
    r: 0.0053821727402666
    material: grain
    group: column
  - id: 167
    x:
      - 0.0932807349864996
      - 0.0185450796501366
    r: 0.0053701394416445
    material: grain
    group: column
  - id: 168
    x:
      - 0.0592924800335253
      - 0.1926842304764507
    r: 0.0053634099467611
    material: grain
    group: column
  - id: 169
    x:
      - 0.0053608584924508
      - 0.0411474465451571
    r: 0.0053615875918221
    material: grain
    group: column
  - id: 170
    x:
      - 0.0946646166845577
      - 0.0291623477589352
    r: 0.0053371469312084
    material: grain
    group: column
  - id: 171
    x:
      - 0.0590341865509014
      - 0.0455669936207241
    r: 0.005330013900875
    material: grain
    group: column
  - id: 172
    x:
      - 0.0698763272034024
      - 0.1827751683074737
    r: 0.0053238620792668
    material: grain
    group: column
  - id: 173
    x:
      - 0.0525415037592224
      - 0.0638484535861726
    r: 0.0053124710584643
    material: grain
    group: column
  - id: 174
    x:
      - 0.0697402774312058
      - 0.1948396823427947
    r: 0.0053046564263119
    material: grain
    group: column
  - id: 175
    x:
      - 0.0432523937457927
      - 0.1950561607486229
    r: 0.0052991697500342
    material: grain
    group: column
  - id: 176
    x:
      - 0.0386136764066102
      - 0.1004778720261617
    r: 0.005290669280439
    material: grain
    group: column
  - id: 177
    x:
      - 0.0208738049063048
      - 0.1242632675633391
    r: 0.0052805709522049
    material: grain
    group: column
  - id: 178
    x:
      - 0.0568083222854403
      - 0.1675910908324593
    r: 0.0052726133484965
    material: grain
    group: column
  - id: 179
    x:
      - 0.0947611390727578
      - 0.1025350665851612
    r: 0.0052479732286107
    material: grain
    group: column
  - id: 180
    x:
      - 0.08756262454944
      - 0.0694308803734099
    r: 0.0052140994694105
    material: grain
    group: column
  - id: 181
    x:
      - 0.0248081329301305
      - 0.1695181781196144
    r: 0.0052108407379506
    material: grain
    group: column
  - id: 182
    x:
      - 0.0637162526400216
      - 0.0101091314042716
    r: 0.0051957043460911
    material: grain
    group: column
  - id: 183
    x:
      - 0.031239198080313
      - 0.0284762090027068
    r: 0.0051949170773725
    material: grain
    group: column
  - id: 184
    x:
      - 0.0670626441743341
      - 0.1653366219722809
    r: 0.0051938780862282
    material: grain
    group: column
  - id: 185
    x:
      - 0.0534244605289109
      - 0.0929429598433817
    r: 0.005177714973836
    material: grain
    group: column
  - id: 186
    x:
      - 0.0776672570305687
      - 0.1647679890015895
    r: 0.0051735067890788
    material: grain
    group: column
  - id: 187
    x:
      - 0.050254044031909
      - 0.1872686421126398
    r: 0.0051733371067337
    material: grain
    group: column
  - id: 188
    x:
      - 0.0456803190330626
      - 0.1130745602228721
    r: 0.0051731902844203
    material: grain
    group: column
  - id: 189
    x:
      - 0.0282110842473706
      - 0.1011964709060955
    r: 0.0051369148851606
    material: grain
    group: column
  - id: 190
    x:
      - 0.0705597240866381
      - 0.0929925017964538
    r: 0.0051331231503445
    material: grain
    group: column
  - id: 191
    x:
      - 0.0051378181173071
      - 0.1485990538600499
    r: 0.0051312473567319
    material: grain
    group: column
  - id: 192
    x:
      - 0.0597570625292963
      - 0.0351370945179598
    r: 0.005125175333192
    material: grain
    group: column
  - id: 193
    x:
      - 0.0151704178965994
      - 0.0833580453481402
    r: 0.0050975533882112
    material: grain
    group: column
  - id: 194
    x:
      - 0.0858278161171375
      - 0.126994789384965
    r: 0.0050892251793199
    material: grain
    group: column
  - id: 195
    x:
      - 0.0050873800508215
      - 0.0632634214315292
    r: 0.0050873415788488
    material: grain
    group: column
  - id: 196
    x:
      - 0.0377829825107118
      - 0.1567005961161448
    r: 0.0050681329822402
    material: grain
    group: column
  - id: 197
    x:
      - 0.0414540334448901
      - 0.1812879612066079
    r: 0.0050601579950031
    material: grain
    group: column
  - id: 198
    x:
      - 0.0794136128304514
      - 0.0879531648151111
    r: 0.0050595147769617
    material: grain
    group: column
  - id: 199
    x:
      - 0.0050520628062682
      - 0.1866685376369549
    r: 0.0050529119597574
    material: grain
    group: column
  - id: 200
    x:
      - 0.0053843643305843
      - 0.0733904185974669
    r: 0.0050461343597019
    material: grain
    group: column
  - id: 201
    x:
      - 0.0050370071676602
      - 0.0834690855343987
    r: 0.0050404203624056
    material: grain
    group: column
  - id: 202
    x:
      - 0.0247192244179001
      - 0.1811824383315917
    r: 0.0050310397928229
    material: grain
    group: column
  - id: 203
    x:
      - 0.0141850116658197
      - 0.0587931804309453
    r: 0.0050200224284477
    material: grain
    group: column
  - id: 204
    x:
      - 0.0757978734357692
      - 0.1259459804434887
    r: 0.0049917599031784
    material: grain
    group: column
  - id: 205
    x:
      - 0.0330105126577355
      - 0.175596253715972
    r: 0.0049669244896943
    material: grain
    group: column
  - id: 206
    x:
      - 0.0134410882878234
      - 0.0283409163635562
    r: 0.0049545166165815
    material: grain
    group: column
  - id: 207
    x:
      - 0.0525904079773836
      - 0.0535738138298882
    r: 0.004947798935651
    material: grain
    group: column
  - id: 208
    x:
      - 0.0950577331616912
      - 0.1699237377970223
    r: 0.0049411777590437
    material: grain
    group: column
  - id: 209
    x:
      - 0.0774094463120334
      - 0.0696946337673419
    r: 0.0049238728153464
    material: grain
    group: column
  - id: 210
    x:
      - 0.0527501180708728
      - 0.02794319675772
    r: 0.0049198095482843
    material: grain
    group: column
  - id: 211
    x:
      - 0.0950938460082712
      - 0.0891392450699639
    r: 0.0049098758149405
    material: grain
    group: column
  - id: 212
    x:
      - 0.0595386856903375
      - 0.1824317748253504
    r: 0.0048924504708902
    material: grain
    group: column
  - id: 213
    x:
      - 0.0302172950234565
      - 0.0385020390927704
    r: 0.0048887184341115
    material: grain
    group: column
  - id: 214
    x:
      - 0.0433593590639493
      - 0.0594180749007952
    r: 0.0048885294016527
    material: grain
    group: column
  - id: 215
    x:
      - 0.0257011358801973
      - 0.1997370458134592
    r: 0.0048779734593278
    material: grain
    group: column
  - id: 216
    x:
      - 0.0302288917621492
      - 0.1203117148421555
    r: 0.0048758701579145
    material: grain
    group: column
  - id: 217
    x:
      - 0.0139681591875914
      - 0.1168252682213943
    r: 0.0048719307996494
    material: grain
    group: column
  - id: 218
    x:
      - 0.0274896547932799
      - 0.0191542910501276
    r: 0.0048590919013701
    material: grain
    group: column
  - id: 219
    x:
      - 0.0216659130733585
      - 0.1344603614347679
    r: 0.0048556537997568
    material: grain
    group: column
  - id: 220
    x:
      - 0.0951518076990028
      - 0.138659643910444
    r: 0.0048465810765119
    material: grain
    group: column
  - id: 221
    x:
      - 0.0143793693625099
      - 0.1691303073903555
    r: 0.0048454689358243
    material: grain
    group: column
  - id: 222
    x:
      - 0.0341507449395567
      - 0.1658860138680347
    r: 0.0048108792777177
    material: grain
    group: column
  - id: 223
    x:
      - 0.0323823065635046
      - 0.0479477017153172
    r: 0.0048082843381004
    material: grain
    group: column
  - id: 224
    x:
      - 0.0687713864281231
      - 0.048511475953711
    r: 0.0048063764939508
    material: grain
    group: column
  - id: 225
    x:
      - 0.0419812964433043
      - 0.1714477614113751
    r: 0.0047943385133294
    material: grain
    group: column
  - id: 226
    x:
      - 0.0766060868439248
      - 0.1356914796921768
    r: 0.0047901884466381
    material: grain
    group: column
  - id: 227
    x:
      - 0.051283132285263
      - 0.0832124519250142
    r: 0.0047873243144938
    material: grain
    group: column
  - id: 228
    x:
      - 0.004772694174793
      - 0.0097709733795025
    r: 0.0047786359466665
    material: grain
    group: column
  - id: 229
    x:
      - 0.0530375072850543
      - 0.0095769649041169
    r: 0.0047762159697975
    material: grain
    group: column
  - id: 230
    x:
      - 0.0140450498497788
      - 0.0466327764003299
    r: 0.0047741214507834
    material: grain
    group: column
  - id: 231
    x:
      - 0.0376880537256703
      - 0.129356144599867
    r: 0.0047723111643723
    material: grain
    group: column
  - id: 232
    x:
      - 0.0138335598436802
      - 0.0685128851693994
    r: 0.0047063028606721
    material: grain
    group: column
  - id: 233
    x:
      - 0.0953211763946516
      - 0.1795436622010451
    r: 0.0046787911477971
    material: grain
    group: column
  - id: 234
    x:
      - 0.0848547859929275
      - 0.0310399586814595
    r: 0.0046522372671974
    material: grain
    group: column
  - id: 235
    x:
      - 0.0696107986872563
      - 0.1558282889294833
    r: 0.0046513673014659
    material: grain
    group: column
  - id: 236
    x:
      - 0.0741974831834365
      - 0.0562510374641072
    r: 0.0046488664602382
    material: grain
    group: column
  - id: 237
    x:
      - 0.0520837320500208
      - 0.1996271298426604
    r: 0.0046450078501707
    material: grain
    group: column
  - id: 238
    x:
      - 0.0819954246995538
      - 0.0612992693949351
    r: 0.0046428476112645
    material: grain
    group: column
  - id: 239
    x:
      - 0.072826465599073
      - 0.1732779112772295
    r: 0.0046173687238292
    material: grain
    group: column
  - id: 240
    x:
      - 0.0616979313934437
      - 0.0877102352887043
    r: 0.0046138494178828
    material: grain
    group: column
  - id: 241
    x:
      - 0.036915019183715
      - 0.0201257838776811
    r: 0.0046111712345842
    material: grain
    group: column
  - id: 242
    x:
      - 0.0707036295811211
      - 0.0204267614216939
    r: 0.0046037125510478
    material: grain
    group: column
  - id: 243
    x:
      - 0.0811772874989046
      - 0.0784310497692833
    r: 0.004592189104955
    material: grain
    group: column
  - id: 244
    x:
      - 0.0867897150688899
      - 0.1831511491397336
    r: 0.0045840250799058
    material: grain
    group: column
  - id: 245
    x:
      - 0.0617226794265695
      - 0.0675112319832979
    r: 0.0045790146694652
    material: grain
    group: column
  - id: 246
    x:
      - 0.0197091657456934
      - 0.1523596470610276
    r: 0.0045774284571332
    material: grain
    group: column
  - id: 247
    x:
      - 0.0045726900600245
      - 0.101286545390785
    r: 0.0045738227096474
    material: grain
    group: column
  - id: 248
    x:
      - 0.0859454471690486
      - 0.1366537227607986
    r: 0.0045710173687939
    material: grain
    group: column
  - id: 249
    x:
      - 0.09543537412591
      - 0.1555828399126038
    r: 0.0045598712448139
    material: grain
    group: column
  - id: 250
    x:
      - 0.0395988091422745
      - 0.0389661181703638
    r: 0.0045065462953333
    material: grain
    group: column
  - id: 251
    x:
      - 0.0684787296454783
      - 0.0392092656337963
    r: 0.004504023835873
    material: grain
    group: column
  - id: 252
    x:
      - 0.0916719210599401
      - 0.1473342291342964
    r: 0.0044999302917743
    material: grain
    group: column
  - id: 253
    x:
      - 0.0754905248088847
      - 0.0292985790010329
    r: 0.0044907685170603
    material: grain
    group: column
  - id: 254
    x:
      - 0.0777527685324584
      - 0.0993761485439645
    r: 0.0044841873414579
    material: grain
    group: column
  - id: 255
    x:
      - 0.0181566168871804
      - 0.0191615467690157
    r: 0.0044777945588116
    material: grain
    group: column
  - id: 256
    x:
      - 0.07716286913252
      - 0.1085745221262815
    r: 0.0044727210697475
    material: grain
    group: column
  - id: 257
    x:
      - 0.0195547717653298
      - 0.1613963191653494
    r: 0.004462112759305
    material: grain
    group: column
  - id: 258
    x:
      - 0.0124873454596512
      - 0.09447521424296
    r: 0.0044415460853464
    material: grain
    group: column
  - id: 259
    x:
      - 0.0878471466586663
      - 0.0415878864400076
    r: 0.0044336841147684
    material: grain
    group: column
  - id: 260
    x:
      - 0.0666081293329887
      - 0.0284800243596683
    r: 0.0044336457999685
    material: grain
    group: column
  - id: 261
    x:
      - 0.0395003928996975
      - 0.1203737496059697
    r: 0.0043936901108579
    material: grain
    group: column
  - id: 262
    x:
      - 0.0133749604669595
      - 0.1303374732019824
    r: 0.0043699157623552
    material: grain
    group: column
  - id: 263
    x:
      - 0.0327789360383995
      - 0.0928056370570363
    r: 0.004353940185955
    material: grain
    group: column
  - id: 264
    x:
      - 0.0699814930679574
      - 0.0641718453579697
    r: 0.0043340699782811
    material: grain
    group: column
  - id: 265
    x:
      - 0.0538102409549879
      - 0.1193290295039786
    r: 0.0043234327578119
    material: grain
    group: column
  - id: 266
    x:
      - 0.0732650701860333
      - 0.116456452593822
    r: 0.0043210836850427
    material: grain
    group: column
  - id: 267
    x:
      - 0.0432737584159923
      - 0.0091585155174243
    r: 0.0043200644160116
    material: grain
    group: column
  - id: 268
    x:
      - 0.0391077992044855
      - 0.14534255765623
    r: 0.0043183586495875
    material: grain
    group: column
  - id: 269
    x:
      - 0.0637171769563192
      - 0.1742322751680821
    r: 0.0043109550023378
    material: grain
    group: column
  - id: 270
    x:
      - 0.0143373173402747
      - 0.0375577313793497
    r: 0.0043068040429602
    material: grain
    group: column
  - id: 271
    x:
      - 0.0421182053610308
      - 0.1372703779001038
    r: 0.0042984398187214
    material: grain
    group: column
  - id: 272
    x:
      - 0.0957406830014969
      - 0.0092315304784836
    r: 0.0042631698834235
    material: grain
    group: column
  - id: 273
    x:
      - 0.0832055796686311
      - 0.1450418389775752
    r: 0.0042535002743798
    material: grain
    group: column
  - id: 274
    x:
      - 0.0815291627383678
      - 0.1187083758371642
    r: 0.0042462177738761
    material: grain
    group: column
  - id: 275
    x:
      - 0.0851612586802752
      - 0.0530002032678296
    r: 0.0042400331308937
    material: grain
    group: column
  - id: 276
    x:
      - 0.0279850541316474
      - 0.1592705047338608
    r: 0.0042325000501793
    material: grain
    group: column
  - id: 277
    x:
      - 0.0222438315907947
      - 0.0429190761405207
    r: 0.0042291521373231
    material: grain
    group: column
  - id: 278
    x:
      - 0.0683266535064155
      - 0.1313254700286193
    r: 0.004218096888243
    material: grain
    group: column
  - id: 279
    x:
      - 0.0042148405739533
      - 0.1958836512786217
    r: 0.0042003104167605
    material: grain
    group: column
  - id: 280
    x:
      - 0.0558652655405357
      - 0.1464051558972937
    r: 0.0041936047517049
    material: grain
    group: column
  - id: 281
    x:
      - 0.0114922570025051
      - 0.1554218145547641
    r: 0.0041924932294989
    material: grain
    group: column
  - id: 282
    x:
      - 0.0041882778290073
      - 0.0304084536486108
    r: 0.0041878104015272
    material: grain
    group: column
  - id: 283
    x:
      - 0.0442309782720321
      - 0.0684487980081075
    r: 0.0041876547917506
    material: grain
    group: column
  - id: 284
    x:
      - 0.0781391157593739
      - 0.0483656520201615
    r: 0.004175461668127
    material: grain
    group: column
  - id: 285
    x:
      - 0.0246528128094452
      - 0.1907513457490295
    r: 0.0041688591096381
    material: grain
    group: column
  - id: 286
    x:
      - 0.0161046632216543
      - 0.1779710828812789
    r: 0.0041628293080069
    material: grain
    group: column
  - id: 287
    x:
      - 0.0673219218184707
      - 0.1225013442315848
    r: 0.0041563171013645
    material: grain
    group: column
  - id: 288
    x:
      - 0.0958638414665613
      - 0.03855961679391
    r: 0.0041367399962918
    material: grain
    group: column
  - id: 289
    x:
      - 0.0589301753551306
      - 0.1039995804231595
    r: 0.004135498495362
    material: grain
    group: column
  - id: 290
    x:
      - 0.0041272746674255
      - 0.092594107953881
    r: 0.0041319203862911
    material: grain
    group: column
  - id: 291
    x:
      - 0.0688207973602609
      - 0.0725448137598541
    r: 0.0041253555316049
    material: grain
    group: column
  - id: 292
    x:
      - 0.0636153011755699
      - 0.1494597962139857
    r: 0.0040958023656884
    material: grain
    group: column
  - id: 293
    x:
      - 0.051060490208569
      - 0.0731370059843343
    r: 0.004093555438703
    material: grain
    group: column
  - id: 294
    x:
      - 0.0346082120357151
      - 0.1987154342302442
    r: 0.0040874965513437
    material: grain
    group: column
  - id: 295
    x:
      - 0.0288460448079506
      - 0.1291538561841144
    r: 0.0040748679287688
    material: grain
    group: column
  - id: 296
    x:
      - 0.0620077852198934
      - 0.0963925187208714
    r: 0.0040745683809045
    material: grain
    group: column
  - id: 297
    x:
      - 0.0946222439113048
      - 0.1297565044021152
    r: 0.0040723384167476
    material: grain
    group: column
  - id: 298
    x:
      - 0.0546719164035019
      - 0.1109949011703455
    r: 0.0040586346956248
    material: grain
    group: column
  - id: 299
    x:
      - 0.0876735399512971
      - 0.0841257098654767
    r: 0.0040483425157645
    material: grain
    group: column
  - id: 300
    x:
      - 0.0221623965670814
      - 0.0346463017105922
    r: 0.0040440332336616
    material: grain
    group: column
  - id: 301
    x:
      - 0.0222323628013784
      - 0.0265991085962928
    r: 0.004005638531322
    material: grain
    group: column
  - id: 302
    x:
      - 0.0131678372107858
      - 0.0123134758073879
    r: 0.0040002283647748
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
  skin: 0.0012487545664270443
perturb:
  seed: 0
  amplitude: 0
