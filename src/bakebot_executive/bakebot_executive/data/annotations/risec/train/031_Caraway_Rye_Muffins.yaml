risec: train/031_Caraway_Rye_Muffins
title: Caraway Rye Muffins
ingredients:
- flours
- sugar
- baking powder
- salt
- caraway seeds
- cheese
- egg
- milk
- oil
sentences:
- span: [3, 85]
  sha: dbab5eaf3b
  plan: pour(flours); pour(sugar); pour(baking_powder); pour(salt); pour(caraway_seeds); mix
- span: [89, 104]
  sha: 8bd5b809cb
  plan: pour(cheese); mix
- span: [108, 190]
  sha: 648e0b7ed5
  plan: pour(egg); pour(milk); pour(oil); mix; mix
- span: [194, 250]
  sha: 480806d2cb
  plan: scrape
- span: [254, 350]
  sha: 33b8adb2f1
  plan: bake(20m, 400F)
- span: [354, 413]
  sha: e691cd7da4
  plan: cool(5m)
- span: [417, 428]
  sha: 8c35330fcf
  plan: human
