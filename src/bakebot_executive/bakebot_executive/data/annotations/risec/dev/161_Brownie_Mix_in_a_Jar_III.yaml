risec: dev/161_Brownie_Mix_in_a_Jar_III
title: Brownie Mix in a Jar III
ingredients:
- flour
- salt
- baking powder
- butter
- eggs
- vanilla
sentences:
- span: [3, 46]
  sha: bbe1c86070
  plan: pour(flour); pour(salt); pour(baking_powder); mix
- span: [50, 109]
  sha: 617ce9c8aa
  plan: pour(butter)
- span: [113, 168]
  sha: 4ced247824
  plan: pour(eggs); pour(vanilla); mix
- span: [172, 223]
  sha: e70c141588
  plan: scrape
- span: [227, 280]
  sha: d4f7a73a22
  plan: bake(25m, 375F)
- span: [284, 314]
  sha: b39b3a470a
  plan: cool(15m)
- span: [318, 355]
  sha: f6d2463161
  plan: human
- span: [359, 382]
  sha: 56281b4677
  plan: cool
- span: [386, 408]
  sha: 78cb88531e
  plan: ''
  reason: yield
