risec: train/040_Crustless_Spinach_Quiche
title: Crustless Spinach Quiche
ingredients:
- oil
- onions
- spinach
- eggs
- cheese
- salt
- pepper
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 85]
  sha: 6c8301fbd2
  plan: grease
- span: [89, 139]
  sha: 3f7e1092ac
  plan: human
- span: [143, 209]
  sha: ae34ddb62e
  plan: pour(onions); human; mix
- span: [213, 287]
  sha: b0c83baffe
  plan: pour(spinach); mix; human
- span: [291, 346]
  sha: bb07e39b5f
  plan: pour(eggs); pour(cheese); pour(salt); pour(pepper); mix
- span: [350, 388]
  sha: c7173df495
  plan: mix
- span: [392, 420]
  sha: 46209529d2
  plan: scrape
- span: [424, 485]
  sha: 7c698e8569
  plan: bake(30m)
- span: [490, 529]
  sha: 0d88a222d3
  plan: cool(10m)
