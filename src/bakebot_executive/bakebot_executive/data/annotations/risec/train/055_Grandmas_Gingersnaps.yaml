risec: train/055_Grandmas_Gingersnaps
title: Grandmas Gingersnaps
ingredients:
- margarine
- white sugar
- egg
- molasses
- flour
- ginger
- cinnamon
- baking soda
- salt
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 135]
  sha: 7717dbf46d
  plan: pour(margarine); pour(white_sugar); mix
- span: [139, 187]
  sha: fbbe01aec8
  plan: pour(egg); pour(molasses); mix
- span: [191, 297]
  sha: e1b8ee935a
  plan: pour(flour); pour(ginger); pour(cinnamon); pour(baking_soda); pour(salt); mix; mix
- span: [301, 372]
  sha: 8527d41d0a
  plan: human
- span: [376, 434]
  sha: 7ac59ba47f
  plan: scrape
- span: [438, 485]
  sha: 63d781a2f9
  plan: bake(8m)
- span: [489, 591]
  sha: e736cdf676
  plan: cool(5m)
