risec: dev/139_Golden_Cheese_Yeast_Bread
title: Golden Cheese Yeast Bread
ingredients:
- flour
- cheese
- sugar
- yeast
- salt
- milk
- egg
sentences:
- span: [3, 79]
  sha: 8d705727d1
  plan: pour(flour); pour(cheese); pour(sugar); pour(yeast); pour(salt); mix
- span: [83, 132]
  sha: 234493f476
  plan: pour(milk); pour(egg); mix
- span: [136, 188]
  sha: 3e8084b9a6
  plan: mix
- span: [192, 271]
  sha: ab29674c68
  plan: human
- span: [275, 327]
  sha: d4d7270cb1
  plan: human
- span: [331, 394]
  sha: 4126efd701
  plan: human; wait(1h)
- span: [398, 415]
  sha: 07c00a4150
  plan: human
- span: [419, 460]
  sha: 5f15ebb4f6
  plan: human
- span: [464, 490]
  sha: 5fd0ed1533
  plan: scrape
- span: [495, 546]
  sha: a27049eb82
  plan: human; wait(45m)
- span: [551, 613]
  sha: bc7e2fff0e
  plan: bake(25m, 375F)
- span: [618, 657]
  sha: fd8c3d439e
  plan: human; cool
