risec: train/075_Fresh_Apple_Cake
title: Fresh Apple Cake
ingredients:
- oil
- eggs
- vanilla
- sugar
- flour
- baking soda
- salt
- cinnamon
- nutmeg
- apples
- nuts
- raisins
- cream cheese icing
sentences:
- span: [3, 49]
  sha: de8174c912
  plan: preheat(325F)
- span: [53, 81]
  sha: abf34a1378
  plan: grease
- span: [85, 132]
  sha: 799aa5afec
  plan: pour(oil); pour(eggs); pour(vanilla); pour(sugar); mix
- span: [136, 200]
  sha: 09c73ae259
  plan: pour(flour); pour(baking_soda); pour(salt); pour(cinnamon); pour(nutmeg); mix
- span: [204, 257]
  sha: ad10b051b1
  plan: pour(apples); pour(nuts); pour(raisins); mix
- span: [261, 402]
  sha: a10b332132
  plan: scrape; bake(90m, 325F)
- span: [406, 445]
  sha: 44f0592904
  plan: cool; human
- span: [449, 493]
  sha: a880dfff5a
  plan: ''
  reason: adds nothing
