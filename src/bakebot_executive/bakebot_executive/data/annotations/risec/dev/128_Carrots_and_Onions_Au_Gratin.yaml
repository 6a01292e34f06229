risec: dev/128_Carrots_and_Onions_Au_Gratin
title: Carrots and Onions Au Gratin
ingredients:
- carrots
- onions
- cheese
- butter
- flour
- milk
- salt
- pepper
- bread crumbs
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 150]
  sha: 7f9226fa1f
  plan: pour(carrots); pour(onions); human
- span: [154, 195]
  sha: 93223fe992
  plan: human
- span: [199, 261]
  sha: d85b07d9a7
  plan: human; scrape
- span: [265, 363]
  sha: 6746f8ab07
  plan: sprinkle(cheese)
- span: [367, 438]
  sha: 342cb8ecc7
  plan: human; pour(flour); mix
- span: [442, 514]
  sha: 720f52cf5c
  plan: pour(milk); mix; sprinkle(salt); sprinkle(pepper)
- span: [518, 579]
  sha: 03d19a6e58
  plan: scrape
- span: [583, 648]
  sha: a922acd176
  plan: human; pour(bread_crumbs); mix
- span: [653, 688]
  sha: 272bdee5f5
  plan: scrape
- span: [693, 768]
  sha: 94c4f6469d
  plan: bake(20m)
