risec: train/049_Eggnog_Blend
title: Eggnog Blend
ingredients:
- half-and-half
- sugar
- egg yolks
- vanilla
- cream
- dark rum
- scotch
- vanilla ice cream
sentences:
- span: [3, 74]
  sha: be5871a74d
  plan: pour(half-and-half); pour(sugar); mix
- span: [78, 145]
  sha: 88a3e363f3
  plan: pour(egg_yolks); mix; human
- span: [149, 223]
  sha: 158168821c
  plan: human; cool; refrigerate; refrigerate(8h)
- span: [227, 317]
  sha: bb2e7d9f57
  plan: pour(vanilla); pour(cream); pour(dark_rum); pour(scotch); pour(vanilla_ice_cream); mix
- span: [321, 332]
  sha: 5b77b62378
  plan: human
