risec: train/067_Easy_Bake_Oven_Cookie_Mix
title: Easy Bake Oven Cookie Mix
ingredients:
- oats
- flour
- baking soda
- brown sugar
- shortening
- water
- raisins
- chocolate chips
sentences:
- span: [3, 80]
  sha: 80905f3c6a
  plan: pour(oats); pour(flour); pour(baking_soda); pour(brown_sugar); mix
- span: [84, 143]
  sha: fe8b80b13c
  plan: pour(shortening); mix
- span: [147, 191]
  sha: 83a529fc1e
  plan: ''
  reason: description
- span: [195, 274]
  sha: 3307d7294c
  plan: human
- span: [278, 302]
  sha: fb9cf3ac8d
  plan: human
- span: [306, 368]
  sha: bbb713c7e5
  plan: human
- span: [372, 477]
  sha: 6abb909a55
  plan: pour(water); pour(raisins); pour(chocolate_chips); mix
- span: [481, 539]
  sha: da3ce1e621
  plan: mix; human
- span: [543, 648]
  sha: a582951583
  plan: scrape; human
- span: [653, 695]
  sha: 327a27d33b
  plan: bake()
