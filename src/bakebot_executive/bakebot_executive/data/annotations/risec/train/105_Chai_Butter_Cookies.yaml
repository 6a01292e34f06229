risec: train/105_Chai_Butter_Cookies
title: Chai Butter Cookies
ingredients:
- butter
- sugar
- chai tea mix
- eggs
- flour
- baking powder
- salt
sentences:
- span: [3, 105]
  sha: 9409c1d9c1
  plan: pour(butter); pour(sugar); pour(chai_tea_mix); mix
- span: [109, 164]
  sha: ecb2279e68
  plan: pour(eggs); mix; mix
- span: [168, 282]
  sha: d9661ee728
  plan: pour(flour); pour(baking_powder); pour(salt); mix; mix
- span: [286, 330]
  sha: ec490def8d
  plan: human; refrigerate(1h)
- span: [334, 384]
  sha: 5ca4d77c67
  plan: preheat(400F)
- span: [388, 463]
  sha: 8e7efc81b8
  plan: human
- span: [467, 581]
  sha: e1c1febd6d
  plan: scrape; human
- span: [585, 670]
  sha: a1cebf707b
  plan: bake(10m)
- span: [674, 722]
  sha: 395ef4d7b9
  plan: human; cool
