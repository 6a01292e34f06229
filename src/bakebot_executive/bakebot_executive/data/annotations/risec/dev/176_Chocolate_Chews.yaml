risec: dev/176_Chocolate_Chews
title: Chocolate Chews
ingredients:
- chocolate chips
- butter
- sugars
- eggs
- vanilla
- flour
- baking powder
- baking soda
sentences:
- span: [3, 67]
  sha: adf8008325
  plan: human
- span: [71, 91]
  sha: 82d3d4f81e
  plan: ''
  reason: no-op (stir of an empty working vessel)
- span: [95, 144]
  sha: efd3814aef
  plan: pour(butter); pour(sugars); mix
- span: [148, 180]
  sha: b99269c677
  plan: pour(eggs); mix
- span: [184, 225]
  sha: 37c212a6be
  plan: pour(chocolate_chips); pour(vanilla); mix
- span: [229, 296]
  sha: ea74ae97f6
  plan: pour(flour); pour(baking_powder); pour(baking_soda); mix
- span: [300, 333]
  sha: 37e33a6108
  plan: ''
  reason: no-op (both mixtures are in the one working vessel)
- span: [337, 354]
  sha: 7eb49027db
  plan: mix
- span: [358, 418]
  sha: 90293e5c28
  plan: human; scrape
- span: [423, 482]
  sha: 955cfc92ba
  plan: bake(12m, 350F)
- span: [487, 565]
  sha: fa3da6e35a
  plan: wait(1m)
