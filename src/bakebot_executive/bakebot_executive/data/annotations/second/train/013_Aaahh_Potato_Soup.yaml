risec: train/013_Aaahh_Potato_Soup
title: Aaahh Potato Soup
ingredients:
- potatoes
- potato mix
- chicken broth
- water
- cream
sentences:
- span: [3, 95]
  sha: 27ad124315
  plan: pour(potatoes); pour(potato_mix); pour(chicken_broth); pour(water); mix
- span: [99, 136]
  sha: 9e51b31c99
  plan: ''
  reason: adds nothing
- span: [140, 231]
  sha: 4e52f924e9
  plan: human; mix
- span: [235, 266]
  sha: 905e0124f8
  plan: pour(cream); mix; human
- span: [270, 276]
  sha: 9d7bdafcc1
  plan: human
