risec: train/090_Chicken_Marsala_with_Portobello_Mushrooms
title: Chicken Marsala with Portobello Mushrooms
ingredients:
- butter
- vegetable oil
- mushrooms
- garlic
- flour
- beef broth
- marsala wine
- kosher salt
- pepper
- browning sauce
- chicken
- salt
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 139]
  sha: efac59ae46
  plan: human
- span: [143, 205]
  sha: 423af15ed2
  plan: human; pour(mushrooms); mix
- span: [209, 261]
  sha: eab31aa8df
  plan: human; place(mixing_bowl)
- span: [265, 354]
  sha: 0eb5338fb7
  plan: human
- span: [358, 431]
  sha: 126130e646
  plan: human; pour(garlic); mix; pour(flour); mix
- span: [435, 502]
  sha: e90a037be2
  plan: human; pour(beef_broth); pour(marsala_wine)
- span: [506, 574]
  sha: b79d42182d
  plan: sprinkle(kosher_salt); sprinkle(pepper); pour(browning_sauce); mix
- span: [578, 618]
  sha: f848c795c7
  plan: human
- span: [623, 695]
  sha: 0e0d3124e2
  plan: mix
- span: [700, 748]
  sha: 4d10cc0918
  plan: human
- span: [753, 824]
  sha: 41b2377a65
  plan: sprinkle(salt); human
- span: [829, 880]
  sha: 93b0d32401
  plan: human
- span: [885, 993]
  sha: 603bcede72
  plan: pour(chicken); scrape
- span: [998, 1094]
  sha: 31f8310440
  plan: human; bake(25m)
