risec: train/009_Dziriat_Algerian_Almond_Tarts
title: Dziriat Algerian Almond Tarts
ingredients:
- almonds
- sugar
- water
- lemon juice
- orange blossom water
- flour
- salt
- oil
- egg
- baking powder
- vanilla powder
- lemon zest
- pine nut
sentences:
- span: [3, 35]
  sha: d1fcbe76c1
  plan: human
- span: [39, 77]
  sha: 7fdd70d214
  plan: human
- span: [81, 152]
  sha: 38dffe179e
  plan: wait(5m); drain(almonds); peel(almonds)
- span: [156, 266]
  sha: cfe6cfe05a
  plan: pour(almonds); preheat(200F); bake()
- span: [270, 327]
  sha: 631133a1d1
  plan: ''
  reason: note
- span: [331, 412]
  sha: 8a0a801ec1
  plan: ''
  reason: warning
- span: [416, 487]
  sha: 1fda786831
  plan: pour(sugar); pour(water); mix; human
- span: [491, 594]
  sha: 9c8c0266a6
  plan: pour(lemon_juice); human
- span: [598, 649]
  sha: d2e0d2cee1
  plan: pour(orange_blossom_water); mix; human
- span: [654, 676]
  sha: c478c2f441
  plan: place(mixing_bowl)
- span: [681, 727]
  sha: fb09778f16
  plan: pour(flour); pour(salt); mix
- span: [732, 858]
  sha: 3797cfedba
  plan: human; pour(oil); pour(egg)
- span: [863, 920]
  sha: 52cc4c620e
  plan: mix
- span: [925, 1014]
  sha: 2f25b96460
  plan: mix
- span: [1019, 1048]
  sha: 53ed84e712
  plan: human
- span: [1053, 1097]
  sha: e27d2f0e82
  plan: human
- span: [1102, 1148]
  sha: d8a5e27359
  plan: human
- span: [1153, 1334]
  sha: a508700db1
  plan: pour(baking_powder); pour(vanilla_powder); pour(lemon_zest); mix
- span: [1339, 1440]
  sha: 9c17dc78bb
  plan: mix; mix; mix
- span: [1445, 1508]
  sha: db8f054db5
  plan: human
- span: [1513, 1584]
  sha: e3d49021ac
  plan: human
- span: [1589, 1675]
  sha: 34e699e7f2
  plan: human
- span: [1680, 1804]
  sha: fefa7b70c2
  plan: human
- span: [1809, 1912]
  sha: 4c0ba41caa
  plan: human
- span: [1917, 1974]
  sha: 699edfe905
  plan: scrape
- span: [1979, 2121]
  sha: 736d3343bc
  plan: bake(20m, 350F)
- span: [2126, 2195]
  sha: 344ec49ddd
  plan: human
- span: [2200, 2249]
  sha: d4453d003d
  plan: human
- span: [2254, 2315]
  sha: 41355fc651
  plan: human
- span: [2320, 2350]
  sha: becb9587c4
  plan: human
