risec: dev/140_Eclairs_II
title: Eclairs II
ingredients:
- butter
- water
- flour
- salt
- eggs
- pudding mix
- milk
- cream
- confectioners sugar
- vanilla
- chocolate
sentences:
- span: [3, 49]
  sha: bae053f580
  plan: preheat(450F)
- span: [53, 75]
  sha: 2a51be974e
  plan: grease
- span: [79, 140]
  sha: 8a85217cc5
  plan: pour(butter); pour(water); mix
- span: [144, 200]
  sha: c2764ec88c
  plan: human; mix
- span: [204, 247]
  sha: f0327b93e8
  plan: human; pour(flour); pour(salt)
- span: [251, 341]
  sha: 3bd2aea37e
  plan: mix
- span: [345, 362]
  sha: c698cc86bd
  plan: human
- span: [366, 450]
  sha: bce8636e82
  plan: pour(eggs); mix
- span: [454, 584]
  sha: 409cdba97b
  plan: scrape
- span: [589, 760]
  sha: ada13e36c2
  plan: bake(15m); preheat(325F); bake(20m, 325F)
- span: [765, 796]
  sha: f43ac04168
  plan: cool
- span: [801, 894]
  sha: a9cea4f025
  plan: pour(pudding_mix); pour(milk); mix
- span: [899, 979]
  sha: b05bf696d5
  plan: pour(cream); mix
- span: [984, 1044]
  sha: 54d0527723
  plan: pour(confectioners_sugar); pour(vanilla); mix
- span: [1049, 1081]
  sha: 77daac9135
  plan: mix
- span: [1086, 1142]
  sha: 5f54500143
  plan: human
- span: [1147, 1197]
  sha: 8221c7a76f
  plan: human
- span: [1202, 1296]
  sha: f8548125da
  plan: human
- span: [1301, 1359]
  sha: 2f46e2628b
  plan: mix
- span: [1364, 1467]
  sha: 0d524e6e2c
  plan: mix
- span: [1472, 1537]
  sha: 34a4e9f427
  plan: human; cool; human
- span: [1542, 1568]
  sha: 51badfd9a4
  plan: refrigerate
