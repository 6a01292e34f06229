risec: train/058_Fall_Harvest_Baked_Apples
title: Fall Harvest Baked Apples
ingredients:
- apples
- butter
- maple syrup
- cinnamon
- ginger
- lemon juice
- vanilla
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 93]
  sha: 46bd7a009e
  plan: pour(apples)
- span: [97, 206]
  sha: 36355792df
  plan: pour(butter); pour(maple_syrup); pour(cinnamon); pour(ginger); pour(lemon_juice); pour(vanilla); mix
- span: [210, 259]
  sha: '4478591832'
  plan: human; scrape
- span: [263, 322]
  sha: 531c245705
  plan: human; bake(20m)
- span: [326, 404]
  sha: d03c563e95
  plan: human; bake(10m)
- span: [408, 419]
  sha: 8c35330fcf
  plan: human
