risec: dev/160_Elizabeths_Extreme_Chocolate_Lovers_Cake
title: Elizabeths Extreme Chocolate Lovers Cake
ingredients:
- flour
- baking soda
- salt
- chocolate
- butter
- brown sugar
- eggs
- vanilla
- sour cream
- water
- egg yolk
- confectioners sugar
- cream
- cream cheese
- chocolate chips
- heavy cream
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 86]
  sha: 050cfeebe8
  plan: grease; human
- span: [90, 136]
  sha: 1f7aba74c7
  plan: pour(flour); pour(baking_soda); pour(salt); mix
- span: [140, 150]
  sha: 7c7766b6ff
  plan: place(mixing_bowl)
- span: [154, 270]
  sha: 96096ab6e2
  plan: human; mix
- span: [274, 321]
  sha: 571f8ea08d
  plan: human; cool
- span: [325, 407]
  sha: bfdacd4672
  plan: pour(butter); pour(brown_sugar); mix
- span: [411, 479]
  sha: 3b1adbd57c
  plan: pour(eggs); mix; pour(vanilla); mix
- span: [483, 512]
  sha: c7088bcbc8
  plan: pour(chocolate); mix
- span: [517, 575]
  sha: 44e44e8f20
  plan: pour(sour_cream); mix
- span: [580, 624]
  sha: cc77d6580f
  plan: pour(water); mix
- span: [629, 660]
  sha: 192c6f35b7
  plan: scrape
- span: [665, 788]
  sha: d4bc9ca684
  plan: bake(35m)
- span: [793, 876]
  sha: cebfa3f948
  plan: cool(10m); human; cool
- span: [881, 1038]
  sha: 3170a1c9fe
  plan: human
- span: [1043, 1140]
  sha: 7a9966d951
  plan: pour(egg_yolk); mix
- span: [1145, 1289]
  sha: 7131ddd10d
  plan: pour(confectioners_sugar); pour(cream); mix; mix
- span: [1294, 1328]
  sha: 8736d1e197
  plan: pour(cream_cheese); mix
- span: [1333, 1418]
  sha: 3b5f94e1d3
  plan: pour(chocolate_chips); pour(heavy_cream); mix
- span: [1423, 1487]
  sha: 85d2c01cda
  plan: human; mix
- span: [1492, 1523]
  sha: 2dcddbf5f4
  plan: human
- span: [1528, 1639]
  sha: 50fc3f7c8c
  plan: human
- span: [1644, 1696]
  sha: 9ca0a994c8
  plan: refrigerate(5m)
- span: [1701, 1734]
  sha: b94634f51b
  plan: human
- span: [1739, 1768]
  sha: 48e6e18893
  plan: human
- span: [1773, 1841]
  sha: bf3f3327b9
  plan: human
