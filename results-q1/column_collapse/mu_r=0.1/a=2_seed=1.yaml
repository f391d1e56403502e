description: column collapse at a = 2 (L0 = 0.1 m), packing seed 1, mu_r = 0.1, released
  after settling 0.1 s
time:
  dt: 1.0e-05
  end: 1.32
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
    mu_r: 0.1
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
contact_law:
  rolling: elastic_plastic
elements:
- id: 106
  x:
  - 0.0336170488081094
  - 0.0698867153843018
  r: 0.0059954957850732
  material: grain
  group: column
- id: 107
  x:
  - 0.0225086753325019
  - 0.0916739255862997
  r: 0.0059806021391428
  material: grain
  group: column
- id: 108
  x:
  - 0.0426877361603323
  - 0.0899180920661634
  r: 0.0059769629914649
  material: grain
  group: column
- id: 109
  x:
  - 0.0059587210215668
  - 0.1375422993668081
  r: 0.0059631113521475
  material: grain
  group: column
- id: 110
  x:
  - 0.0059449190472852
  - 0.0204303997427814
  r: 0.0059453760807576
  material: grain
  group: column
- id: 111
  x:
  - 0.0232786225187609
  - 0.0758797252466884
  r: 0.0059420055071735
  material: grain
  group: column
- id: 112
  x:
  - 0.0729570504963597
  - 0.1458844810511256
  r: 0.0059402571300575
  material: grain
  group: column
- id: 113
  x:
  - 0.0817045144385552
  - 0.0209600154454313
  r: 0.005916664206772
  material: grain
  group: column
- id: 114
  x:
  - 0.0059046400017565
  - 0.1759064115796932
  r: 0.0059057813517043
  material: grain
  group: column
- id: 115
  x:
  - 0.0297027907781926
  - 0.1493217237971452
  r: 0.0058816785994829
  material: grain
  group: column
- id: 116
  x:
  - 0.0941219160222129
  - 0.1198397773909539
  r: 0.005880347834976
  material: grain
  group: column
- id: 117
  x:
  - 0.0472850762160707
  - 0.0185206064119856
  r: 0.0058704997909481
  material: grain
  group: column
- id: 118
  x:
  - 0.0235093512810542
  - 0.1119839502719391
  r: 0.0058491973087502
  material: grain
  group: column
- id: 119
  x:
  - 0.0807332030694666
  - 0.1918891252103877
  r: 0.0058353052235682
  material: grain
  group: column
- id: 120
  x:
  - 0.0747523730848112
  - 0.0108202492311248
  r: 0.0058253803273581
  material: grain
  group: column
- id: 121
  x:
  - 0.0429799478935847
  - 0.0487194739613662
  r: 0.0058195193011668
  material: grain
  group: column
- id: 122
  x:
  - 0.0145229015075231
  - 0.1045516350199737
  r: 0.0058131985324253
  material: grain
  group: column
- id: 123
  x:
  - 0.0419980647753754
  - 0.0781697641161846
  r: 0.0057878780598425
  material: grain
  group: column
- id: 124
  x:
  - 0.0057732664154876
  - 0.1236561308279951
  r: 0.0057743335815181
  material: grain
  group: column
- id: 125
  x:
  - 0.0589030894137303
  - 0.1280275855569968
  r: 0.0057686491270795
  material: grain
  group: column
- id: 126
  x:
  - 0.0626783052658977
  - 0.057177581623809
  r: 0.005767532334526
  material: grain
  group: column
- id: 127
  x:
  - 0.0467779704351537
  - 0.1626438634458389
  r: 0.005761267920152
  material: grain
  group: column
- id: 128
  x:
  - 0.0942339988027129
  - 0.0607465544972575
  r: 0.0057546973735283
  material: grain
  group: column
- id: 129
  x:
  - 0.0153456668603377
  - 0.198840599645291
  r: 0.0057512305464375
  material: grain
  group: column
- id: 130
  x:
  - 0.0871928632449771
  - 0.1105131449383747
  r: 0.0057412121345738
  material: grain
  group: column
- id: 131
  x:
  - 0.0421658174910598
  - 0.0290502258121326
  r: 0.0057378178842478
  material: grain
  group: column
- id: 132
  x:
  - 0.0603560629878903
  - 0.0204898567785698
  r: 0.0057236565693174
  material: grain
  group: column
- id: 133
  x:
  - 0.0846896079511557
  - 0.1736406425284384
  r: 0.0057203102985364
  material: grain
  group: column
- id: 134
  x:
  - 0.0498081645013774
  - 0.0394259049001546
  r: 0.0057159888818682
  material: grain
  group: column
- id: 135
  x:
  - 0.0350165592595949
  - 0.1108951102946727
  r: 0.0057119189550889
  material: grain
  group: column
- id: 136
  x:
  - 0.0230938964100382
  - 0.0528546761242605
  r: 0.0056956104141174
  material: grain
  group: column
- id: 137
  x:
  - 0.0520890358146499
  - 0.1372381508956307
  r: 0.0056876089571506
  material: grain
  group: column
- id: 138
  x:
  - 0.0233839434771857
  - 0.0642632747770811
  r: 0.0056786626340231
  material: grain
  group: column
- id: 139
  x:
  - 0.0703801752125058
  - 0.0822140273146054
  r: 0.0056626885858772
  material: grain
  group: column
- id: 140
  x:
  - 0.0943438382088367
  - 0.049332612273008
  r: 0.0056600189069765
  material: grain
  group: column
- id: 141
  x:
  - 0.0631432675639184
  - 0.1397292955050844
  r: 0.0056467176492708
  material: grain
  group: column
- id: 142
  x:
  - 0.0565673815982974
  - 0.156788638501847
  r: 0.0056466711662499
  material: grain
  group: column
- id: 143
  x:
  - 0.0600746737642369
  - 0.0775848542735756
  r: 0.0056360669967669
  material: grain
  group: column
- id: 144
  x:
  - 0.0334053684803293
  - 0.0105059084658473
  r: 0.0056307011667362
  material: grain
  group: column
- id: 145
  x:
  - 0.0492373425492028
  - 0.1028953746062909
  r: 0.0056166253807877
  material: grain
  group: column
- id: 146
  x:
  - 0.0056110775682645
  - 0.1632827919162453
  r: 0.0056115001750896
  material: grain
  group: column
- id: 147
  x:
  - 0.0055793146624907
  - 0.0526187010539594
  r: 0.0055879932113246
  material: grain
  group: column
- id: 148
  x:
  - 0.0329506551745594
  - 0.0583289873566364
  r: 0.0055816962759595
  material: grain
  group: column
- id: 149
  x:
  - 0.032287288121105
  - 0.1381766955218288
  r: 0.005560831925771
  material: grain
  group: column
- id: 150
  x:
  - 0.0342218793499584
  - 0.1895643094858881
  r: 0.0055494973951506
  material: grain
  group: column
- id: 151
  x:
  - 0.0685648546270398
  - 0.1034717122647135
  r: 0.0055257887838235
  material: grain
  group: column
- id: 152
  x:
  - 0.063897536973426
  - 0.1134656294125063
  r: 0.0055047028667633
  material: grain
  group: column
- id: 153
  x:
  - 0.0505902316636353
  - 0.1766578190597208
  r: 0.0055011442006654
  material: grain
  group: column
- id: 154
  x:
  - 0.0476619874404344
  - 0.1269684297100042
  r: 0.0054964706576433
  material: grain
  group: column
- id: 155
  x:
  - 0.0860616522543693
  - 0.0104284546492123
  r: 0.0054915635145254
  material: grain
  group: column
- id: 156
  x:
  - 0.0793086939255746
  - 0.1553714739317113
  r: 0.0054804049666217
  material: grain
  group: column
- id: 157
  x:
  - 0.0155521389594798
  - 0.1876147125102005
  r: 0.0054768089515422
  material: grain
  group: column
- id: 158
  x:
  - 0.0468061186468464
  - 0.1513931956345324
  r: 0.0054761766706177
  material: grain
  group: column
- id: 159
  x:
  - 0.0945321554202903
  - 0.0775425155976957
  r: 0.0054722596706416
  material: grain
  group: column
- id: 160
  x:
  - 0.0159482487215349
  - 0.1430746807914572
  r: 0.0054588871680118
  material: grain
  group: column
- id: 161
  x:
  - 0.0223192893747487
  - 0.0100942957077259
  r: 0.0054444967571657
  material: grain
  group: column
- id: 162
  x:
  - 0.0868032849695974
  - 0.0954286936531294
  r: 0.0054408143275461
  material: grain
  group: column
- id: 163
  x:
  - 0.0784043401394359
  - 0.0387823385150343
  r: 0.0054275416056865
  material: grain
  group: column
- id: 164
  x:
  - 0.0872814153487018
  - 0.1627947185308536
  r: 0.0054163585009666
  material: grain
  group: column
- id: 165
  x:
  - 0.0053834137045246
  - 0.1112303803414442
  r: 0.0053874686943909
  material: grain
  group: column
- id: 166
  x:
  - 0.0319853656988518
  - 0.083115245539466
  r: 0.0053821727402666
  material: grain
  group: column
- id: 167
  x:
  - 0.0932790254554031
  - 0.0185453832219047
  r: 0.0053701394416445
  material: grain
  group: column
- id: 168
  x:
  - 0.0595375484771393
  - 0.1926422771362741
  r: 0.0053634099467611
  material: grain
  group: column
- id: 169
  x:
  - 0.0053600110854287
  - 0.0412309252637853
  r: 0.0053615875918221
  material: grain
  group: column
- id: 170
  x:
  - 0.0946648975752931
  - 0.0291711232938288
  r: 0.0053371469312084
  material: grain
  group: column
- id: 171
  x:
  - 0.0590029063125682
  - 0.0455692121502785
  r: 0.005330013900875
  material: grain
  group: column
- id: 172
  x:
  - 0.0693688387994795
  - 0.1838622210103713
  r: 0.0053238620792668
  material: grain
  group: column
- id: 173
  x:
  - 0.0525401599678592
  - 0.0638502492470116
  r: 0.0053124710584643
  material: grain
  group: column
- id: 174
  x:
  - 0.0699829708449517
  - 0.1948084559554811
  r: 0.0053046564263119
  material: grain
  group: column
- id: 175
  x:
  - 0.043443480425906
  - 0.1952781615147313
  r: 0.0052991697500342
  material: grain
  group: column
- id: 176
  x:
  - 0.0386015915905716
  - 0.1004953242118217
  r: 0.005290669280439
  material: grain
  group: column
- id: 177
  x:
  - 0.0208750876289663
  - 0.1242770440918404
  r: 0.0052805709522049
  material: grain
  group: column
- id: 178
  x:
  - 0.0565839415680902
  - 0.1677066967958325
  r: 0.0052726133484965
  material: grain
  group: column
- id: 179
  x:
  - 0.0947612043530499
  - 0.1025574109906568
  r: 0.0052479732286107
  material: grain
  group: column
- id: 180
  x:
  - 0.0875561444389309
  - 0.0694492055494952
  r: 0.0052140994694105
  material: grain
  group: column
- id: 181
  x:
  - 0.0244268439889405
  - 0.1696908190163158
  r: 0.0052108407379506
  material: grain
  group: column
- id: 182
  x:
  - 0.0637303703351766
  - 0.0101106494297999
  r: 0.0051957043460911
  material: grain
  group: column
- id: 183
  x:
  - 0.0312513811570836
  - 0.0284830629891337
  r: 0.0051949170773725
  material: grain
  group: column
- id: 184
  x:
  - 0.0667722888094211
  - 0.1653116318334653
  r: 0.0051938780862282
  material: grain
  group: column
- id: 185
  x:
  - 0.0534227695895267
  - 0.0929384277384069
  r: 0.005177714973836
  material: grain
  group: column
- id: 186
  x:
  - 0.0771275654133973
  - 0.1657992950237179
  r: 0.0051735067890788
  material: grain
  group: column
- id: 187
  x:
  - 0.0502588619351901
  - 0.1873268731130354
  r: 0.0051733371067337
  material: grain
  group: column
- id: 188
  x:
  - 0.0456779245723633
  - 0.1130801456642651
  r: 0.0051731902844203
  material: grain
  group: column
- id: 189
  x:
  - 0.0281996482364609
  - 0.1012241424942538
  r: 0.0051369148851606
  material: grain
  group: column
- id: 190
  x:
  - 0.0705660472325075
  - 0.093005144159782
  r: 0.0051331231503445
  material: grain
  group: column
- id: 191
  x:
  - 0.0051309280460927
  - 0.1486054442429455
  r: 0.0051312473567319
  material: grain
  group: column
- id: 192
  x:
  - 0.0597630629438836
  - 0.0351433415455298
  r: 0.005125175333192
  material: grain
  group: column
- id: 193
  x:
  - 0.0151738606911929
  - 0.0833728469934539
  r: 0.0050975533882112
  material: grain
  group: column
- id: 194
  x:
  - 0.0858308794073706
  - 0.1270221521530082
  r: 0.0050892251793199
  material: grain
  group: column
- id: 195
  x:
  - 0.0051143554553737
  - 0.0632818264469901
  r: 0.0050873415788488
  material: grain
  group: column
- id: 196
  x:
  - 0.0375857704222605
  - 0.1569201315131113
  r: 0.0050681329822402
  material: grain
  group: column
- id: 197
  x:
  - 0.0412811020385602
  - 0.1816450569239417
  r: 0.0050601579950031
  material: grain
  group: column
- id: 198
  x:
  - 0.0794212248230802
  - 0.0879703645630965
  r: 0.0050595147769617
  material: grain
  group: column
- id: 199
  x:
  - 0.0050522487347451
  - 0.1868313433050564
  r: 0.0050529119597574
  material: grain
  group: column
- id: 200
  x:
  - 0.0054036957972519
  - 0.0734092940902505
  r: 0.0050461343597019
  material: grain
  group: column
- id: 201
  x:
  - 0.0050385595097424
  - 0.0834875610641165
  r: 0.0050404203624056
  material: grain
  group: column
- id: 202
  x:
  - 0.0245217658678618
  - 0.1816530382634341
  r: 0.0050310397928229
  material: grain
  group: column
- id: 203
  x:
  - 0.0141875067680118
  - 0.0588047019446668
  r: 0.0050200224284477
  material: grain
  group: column
- id: 204
  x:
  - 0.0758028012561174
  - 0.1259718725509393
  r: 0.0049917599031784
  material: grain
  group: column
- id: 205
  x:
  - 0.0325974681606532
  - 0.1757590791058935
  r: 0.0049669244896943
  material: grain
  group: column
- id: 206
  x:
  - 0.0134417546508744
  - 0.02834194176052
  r: 0.0049545166165815
  material: grain
  group: column
- id: 207
  x:
  - 0.0525809350409923
  - 0.053591811110316
  r: 0.004947798935651
  material: grain
  group: column
- id: 208
  x:
  - 0.0950616205908083
  - 0.1696267124467306
  r: 0.0049411777590437
  material: grain
  group: column
- id: 209
  x:
  - 0.0774216712520531
  - 0.0697132858244874
  r: 0.0049238728153464
  material: grain
  group: column
- id: 210
  x:
  - 0.0527618641791888
  - 0.0279422711572052
  r: 0.0049198095482843
  material: grain
  group: column
- id: 211
  x:
  - 0.0950938596365798
  - 0.0892380155428072
  r: 0.0049098758149405
  material: grain
  group: column
- id: 212
  x:
  - 0.0592591493506018
  - 0.1823906468236169
  r: 0.0048924504708902
  material: grain
  group: column
- id: 213
  x:
  - 0.0302151330488606
  - 0.0385092501820205
  r: 0.0048887184341115
  material: grain
  group: column
- id: 214
  x:
  - 0.0433593208239354
  - 0.059417258666922
  r: 0.0048885294016527
  material: grain
  group: column
- id: 215
  x:
  - 0.0259840469947785
  - 0.1998877764503097
  r: 0.0048779734593278
  material: grain
  group: column
- id: 216
  x:
  - 0.0302349890020247
  - 0.1203403565675191
  r: 0.0048758701579145
  material: grain
  group: column
- id: 217
  x:
  - 0.0139592575867007
  - 0.1168511747321692
  r: 0.0048719307996494
  material: grain
  group: column
- id: 218
  x:
  - 0.0274911704701983
  - 0.0191645421612208
  r: 0.0048590919013701
  material: grain
  group: column
- id: 219
  x:
  - 0.021658234933784
  - 0.1344874044584197
  r: 0.0048556537997568
  material: grain
  group: column
- id: 220
  x:
  - 0.0951538301728357
  - 0.1386815688732557
  r: 0.0048465810765119
  material: grain
  group: column
- id: 221
  x:
  - 0.0142793551332764
  - 0.1691668261476355
  r: 0.0048454689358243
  material: grain
  group: column
- id: 222
  x:
  - 0.0338139054809568
  - 0.1660574631501598
  r: 0.0048108792777177
  material: grain
  group: column
- id: 223
  x:
  - 0.0323824621329862
  - 0.0479564646518288
  r: 0.0048082843381004
  material: grain
  group: column
- id: 224
  x:
  - 0.0687604840031992
  - 0.0485283615651992
  r: 0.0048063764939508
  material: grain
  group: column
- id: 225
  x:
  - 0.0415168601344456
  - 0.1717941262263952
  r: 0.0047943385133294
  material: grain
  group: column
- id: 226
  x:
  - 0.0764227349034737
  - 0.1357315987700381
  r: 0.0047901884466381
  material: grain
  group: column
- id: 227
  x:
  - 0.0512964446717815
  - 0.0832040282227371
  r: 0.0047873243144938
  material: grain
  group: column
- id: 228
  x:
  - 0.0047752977522404
  - 0.0097709701026608
  r: 0.0047786359466665
  material: grain
  group: column
- id: 229
  x:
  - 0.0530709638978977
  - 0.009583574852136
  r: 0.0047762159697975
  material: grain
  group: column
- id: 230
  x:
  - 0.0140435682664611
  - 0.0466426063333768
  r: 0.0047741214507834
  material: grain
  group: column
- id: 231
  x:
  - 0.0376791142163156
  - 0.1293633453572704
  r: 0.0047723111643723
  material: grain
  group: column
- id: 232
  x:
  - 0.0138448180174721
  - 0.068524828187126
  r: 0.0047063028606721
  material: grain
  group: column
- id: 233
  x:
  - 0.0953216879194137
  - 0.1792424117204013
  r: 0.0046787911477971
  material: grain
  group: column
- id: 234
  x:
  - 0.0848545963961812
  - 0.0310432376314498
  r: 0.0046522372671974
  material: grain
  group: column
- id: 235
  x:
  - 0.0690867296947284
  - 0.1557429132262641
  r: 0.0046513673014659
  material: grain
  group: column
- id: 236
  x:
  - 0.0741983783594696
  - 0.0562621902067248
  r: 0.0046488664602382
  material: grain
  group: column
- id: 237
  x:
  - 0.0523806236662917
  - 0.1996380627990118
  r: 0.0046450078501707
  material: grain
  group: column
- id: 238
  x:
  - 0.0819966074755312
  - 0.0613117120168016
  r: 0.0046428476112645
  material: grain
  group: column
- id: 239
  x:
  - 0.0725010738122075
  - 0.1744275656464965
  r: 0.0046173687238292
  material: grain
  group: column
- id: 240
  x:
  - 0.0616962714332347
  - 0.0877049774297971
  r: 0.0046138494178828
  material: grain
  group: column
- id: 241
  x:
  - 0.0369267385580068
  - 0.0201231700925919
  r: 0.0046111712345842
  material: grain
  group: column
- id: 242
  x:
  - 0.0707056099564259
  - 0.0204299598253505
  r: 0.0046037125510478
  material: grain
  group: column
- id: 243
  x:
  - 0.0811998831832488
  - 0.0784464631122398
  r: 0.004592189104955
  material: grain
  group: column
- id: 244
  x:
  - 0.0872244232797568
  - 0.1837394990477716
  r: 0.0045840250799058
  material: grain
  group: column
- id: 245
  x:
  - 0.0617240429538717
  - 0.0675059488420872
  r: 0.0045790146694652
  material: grain
  group: column
- id: 246
  x:
  - 0.019702619938541
  - 0.1523795753140638
  r: 0.0045774284571332
  material: grain
  group: column
- id: 247
  x:
  - 0.0045729770890724
  - 0.1013045218000392
  r: 0.0045738227096474
  material: grain
  group: column
- id: 248
  x:
  - 0.0859511984139896
  - 0.136681393977437
  r: 0.0045710173687939
  material: grain
  group: column
- id: 249
  x:
  - 0.0953470420921443
  - 0.1555459091016932
  r: 0.0045598712448139
  material: grain
  group: column
- id: 250
  x:
  - 0.039597137929063
  - 0.0389654660292792
  r: 0.0045065462953333
  material: grain
  group: column
- id: 251
  x:
  - 0.0684834768000303
  - 0.0392234233463317
  r: 0.004504023835873
  material: grain
  group: column
- id: 252
  x:
  - 0.0915676709789111
  - 0.147312227824787
  r: 0.0044999302917743
  material: grain
  group: column
- id: 253
  x:
  - 0.0754962498548475
  - 0.0293054452179099
  r: 0.0044907685170603
  material: grain
  group: column
- id: 254
  x:
  - 0.07773723707272
  - 0.0994653951248083
  r: 0.0044841873414579
  material: grain
  group: column
- id: 255
  x:
  - 0.0181582324896719
  - 0.0192075238367186
  r: 0.0044777945588116
  material: grain
  group: column
- id: 256
  x:
  - 0.0771759060261614
  - 0.108543018939064
  r: 0.0044727210697475
  material: grain
  group: column
- id: 257
  x:
  - 0.0194237297806915
  - 0.1614126775610943
  r: 0.004462112759305
  material: grain
  group: column
- id: 258
  x:
  - 0.0124831083793442
  - 0.0945027223172002
  r: 0.0044415460853464
  material: grain
  group: column
- id: 259
  x:
  - 0.0878498640634678
  - 0.0416079347797222
  r: 0.0044336841147684
  material: grain
  group: column
- id: 260
  x:
  - 0.0666143071654249
  - 0.0284860359689
  r: 0.0044336457999685
  material: grain
  group: column
- id: 261
  x:
  - 0.0395025872201186
  - 0.1203823432783696
  r: 0.0043936901108579
  material: grain
  group: column
- id: 262
  x:
  - 0.0133956992177902
  - 0.1303717618805322
  r: 0.0043699157623552
  material: grain
  group: column
- id: 263
  x:
  - 0.032774394613071
  - 0.0928154594783568
  r: 0.004353940185955
  material: grain
  group: column
- id: 264
  x:
  - 0.0699926427194519
  - 0.0641901256637127
  r: 0.0043340699782811
  material: grain
  group: column
- id: 265
  x:
  - 0.0538120358911738
  - 0.119316178258835
  r: 0.0043234327578119
  material: grain
  group: column
- id: 266
  x:
  - 0.073268310685617
  - 0.116420769860922
  r: 0.0043210836850427
  material: grain
  group: column
- id: 267
  x:
  - 0.0432642240079017
  - 0.0091568446906405
  r: 0.0043200644160116
  material: grain
  group: column
- id: 268
  x:
  - 0.0390971842146683
  - 0.1453514947645126
  r: 0.0043183586495875
  material: grain
  group: column
- id: 269
  x:
  - 0.0635744984570519
  - 0.1742620202510785
  r: 0.0043109550023378
  material: grain
  group: column
- id: 270
  x:
  - 0.0143049075334084
  - 0.0375655386533429
  r: 0.0043068040429602
  material: grain
  group: column
- id: 271
  x:
  - 0.0421055506381579
  - 0.1372782569852488
  r: 0.0042984398187214
  material: grain
  group: column
- id: 272
  x:
  - 0.0957395163126284
  - 0.0092317818817702
  r: 0.0042631698834235
  material: grain
  group: column
- id: 273
  x:
  - 0.0831152008311053
  - 0.1450376711467303
  r: 0.0042535002743798
  material: grain
  group: column
- id: 274
  x:
  - 0.0815341422139658
  - 0.1187347792635621
  r: 0.0042462177738761
  material: grain
  group: column
- id: 275
  x:
  - 0.0851543137518942
  - 0.0530100664703487
  r: 0.0042400331308937
  material: grain
  group: column
- id: 276
  x:
  - 0.027847540209944
  - 0.1592629898531829
  r: 0.0042325000501793
  material: grain
  group: column
- id: 277
  x:
  - 0.0222588003457419
  - 0.0429610397115335
  r: 0.0042291521373231
  material: grain
  group: column
- id: 278
  x:
  - 0.0683230019945587
  - 0.1313383493309364
  r: 0.004218096888243
  material: grain
  group: column
- id: 279
  x:
  - 0.0042002882793514
  - 0.1960451160252214
  r: 0.0042003104167605
  material: grain
  group: column
- id: 280
  x:
  - 0.0552113527286712
  - 0.1466126417952452
  r: 0.0041936047517049
  material: grain
  group: column
- id: 281
  x:
  - 0.0114816687347908
  - 0.1554314229980471
  r: 0.0041924932294989
  material: grain
  group: column
- id: 282
  x:
  - 0.0041877671563802
  - 0.0304099139957648
  r: 0.0041878104015272
  material: grain
  group: column
- id: 283
  x:
  - 0.0442291850114751
  - 0.0684498420904182
  r: 0.0041876547917506
  material: grain
  group: column
- id: 284
  x:
  - 0.0781336699577261
  - 0.0483731157630669
  r: 0.004175461668127
  material: grain
  group: column
- id: 285
  x:
  - 0.0246030728887733
  - 0.1909471942206271
  r: 0.0041688591096381
  material: grain
  group: column
- id: 286
  x:
  - 0.0160889816821537
  - 0.1779906488178597
  r: 0.0041628293080069
  material: grain
  group: column
- id: 287
  x:
  - 0.0673433269172349
  - 0.1224907747771685
  r: 0.0041563171013645
  material: grain
  group: column
- id: 288
  x:
  - 0.0958633132011414
  - 0.0385687506494584
  r: 0.0041367399962918
  material: grain
  group: column
- id: 289
  x:
  - 0.0589234038023683
  - 0.1039887891949118
  r: 0.004135498495362
  material: grain
  group: column
- id: 290
  x:
  - 0.0041262781440097
  - 0.0926126786613134
  r: 0.0041319203862911
  material: grain
  group: column
- id: 291
  x:
  - 0.0688073285090744
  - 0.0725606412415917
  r: 0.0041253555316049
  material: grain
  group: column
- id: 292
  x:
  - 0.0629929613958351
  - 0.1494684518108418
  r: 0.0040958023656884
  material: grain
  group: column
- id: 293
  x:
  - 0.0510553805928023
  - 0.0731382298958369
  r: 0.004093555438703
  material: grain
  group: column
- id: 294
  x:
  - 0.0349245157167465
  - 0.1992195597002998
  r: 0.0040874965513437
  material: grain
  group: column
- id: 295
  x:
  - 0.0288380465317265
  - 0.129180461507866
  r: 0.0040748679287688
  material: grain
  group: column
- id: 296
  x:
  - 0.0620067819199427
  - 0.0963858473033218
  r: 0.0040745683809045
  material: grain
  group: column
- id: 297
  x:
  - 0.0946023028027695
  - 0.1297802234629697
  r: 0.0040723384167476
  material: grain
  group: column
- id: 298
  x:
  - 0.0546633489787202
  - 0.1109808121661804
  r: 0.0040586346956248
  material: grain
  group: column
- id: 299
  x:
  - 0.0876866390196132
  - 0.0841536545352275
  r: 0.0040483425157645
  material: grain
  group: column
- id: 300
  x:
  - 0.0221428255061419
  - 0.0346888895632631
  r: 0.0040440332336616
  material: grain
  group: column
- id: 301
  x:
  - 0.0222386512672356
  - 0.0266419161123054
  r: 0.004005638531322
  material: grain
  group: column
- id: 302
  x:
  - 0.0131534670933967
  - 0.0123720748079676
  r: 0.0040002283647748
  material: grain
  group: column
stability:
  overlap_tolerance: 0.05
