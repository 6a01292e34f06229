risec: train/016_E_Z_Cheezy_Pie
title: E Z Cheezy Pie
ingredients:
- cream cheese
- sugar
- vanilla extract
- eggs
- pastry shells
- sour cream
- strawberries
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 109]
  sha: f3d4f75d9e
  plan: pour(cream_cheese); mix
- span: [113, 151]
  sha: 4e7284f56f
  plan: pour(sugar); pour(vanilla_extract)
- span: [155, 172]
  sha: df0e84f687
  plan: mix
- span: [176, 185]
  sha: d20262b7fd
  plan: pour(eggs)
- span: [189, 240]
  sha: 02e6238aa6
  plan: mix
- span: [244, 276]
  sha: 1a8612963d
  plan: pour(pastry_shells); scrape
- span: [280, 318]
  sha: efb24df513
  plan: bake(20m)
- span: [322, 357]
  sha: e2ccab3402
  plan: wait(5m)
- span: [362, 422]
  sha: 7573befee7
  plan: pour(sour_cream); mix
- span: [427, 479]
  sha: 8fde6e162f
  plan: mix; human
- span: [484, 498]
  sha: 730f0ad788
  plan: human
- span: [503, 537]
  sha: 68bed439f7
  plan: bake(15m)
- span: [542, 569]
  sha: ab5b4186f5
  plan: refrigerate(8h)
- span: [574, 630]
  sha: 448549d14f
  plan: sprinkle(strawberries)
