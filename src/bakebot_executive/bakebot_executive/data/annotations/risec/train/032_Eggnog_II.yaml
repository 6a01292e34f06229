risec: train/032_Eggnog_II
title: Eggnog II
ingredients:
- eggs
- milk
- sugar
- vanilla
- cream
- nutmeg
sentences:
- span: [3, 65]
  sha: 33320b9569
  plan: pour(eggs); pour(milk); pour(sugar); mix
- span: [69, 134]
  sha: d3c68b63be
  plan: human; mix
- span: [138, 155]
  sha: c698cc86bd
  plan: human
- span: [159, 246]
  sha: dfc207f928
  plan: cool; human; mix
- span: [250, 270]
  sha: 037a793986
  plan: pour(vanilla); mix
- span: [274, 294]
  sha: e1a37a5f00
  plan: refrigerate(4h)
- span: [298, 375]
  sha: c5a42af356
  plan: pour(cream); mix
- span: [379, 424]
  sha: a2a5375014
  plan: human
- span: [428, 462]
  sha: 10ba1a96c3
  plan: sprinkle(nutmeg)
- span: [467, 515]
  sha: facb9eb292
  plan: mix; human
