risec: train/053_Banana_Orange_Bars
title: Banana Orange Bars
ingredients:
- bananas
- sugar
- oil
- eggs
- butter
- orange juice
- orange peel
sentences:
- span: [3, 74]
  sha: 23f7b61c1e
  plan: pour(bananas); pour(sugar); pour(oil); pour(eggs); mix
- span: [78, 149]
  sha: bfa29899e4
  plan: mix; mix
- span: [153, 170]
  sha: d9dd1c2dc4
  plan: human
- span: [174, 212]
  sha: ea4b7d8800
  plan: scrape
- span: [216, 262]
  sha: 6fb75153a6
  plan: bake(25m, 350F); cool
- span: [266, 320]
  sha: 81fb4bbdeb
  plan: pour(butter); mix
- span: [324, 372]
  sha: 66e7bd67ba
  plan: pour(orange_juice); pour(orange_peel); mix
