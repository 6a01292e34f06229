risec: train/088_Chocolate_Madeleines
title: Chocolate Madeleines
ingredients:
- flour
- cocoa
- baking powder
- salt
- butter
- vanilla
- sugar
- egg
- egg yolks
- confectioners sugar
sentences:
- span: [3, 49]
  sha: 76eb6fe42a
  plan: preheat(375F)
- span: [53, 78]
  sha: 97bd021cd7
  plan: grease
- span: [82, 137]
  sha: 9fa440f1ce
  plan: pour(flour); pour(cocoa); pour(baking_powder); pour(salt); mix
- span: [141, 189]
  sha: 31aa79901b
  plan: pour(butter); pour(vanilla); pour(sugar); mix
- span: [193, 235]
  sha: 637392c0c8
  plan: pour(egg); pour(egg_yolks); mix
- span: [239, 309]
  sha: dc496f9516
  plan: mix
- span: [313, 386]
  sha: 30f1cb7d59
  plan: scrape
- span: [390, 443]
  sha: 4710af2d85
  plan: bake(12m, 375F)
- span: [447, 512]
  sha: 1149d4e05c
  plan: human; cool
- span: [517, 574]
  sha: 4eced8b3b8
  plan: sprinkle(confectioners_sugar)
