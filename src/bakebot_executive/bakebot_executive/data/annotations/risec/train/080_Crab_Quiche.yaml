risec: train/080_Crab_Quiche
title: Crab Quiche
ingredients:
- pie crust
- eggs
- cream
- salt
- pepper
- hot sauce
- cheese
- onion
- imitation crab
sentences:
- span: [3, 53]
  sha: d0ab4fbf94
  plan: preheat(350F)
- span: [57, 127]
  sha: 848db61654
  plan: pour(pie_crust); bake(10m)
- span: [131, 171]
  sha: 65e90f1d68
  plan: cool
- span: [175, 252]
  sha: 4be498aeaf
  plan: pour(eggs); pour(cream); pour(salt); pour(pepper); pour(hot_sauce); mix
- span: [256, 306]
  sha: 911754d11e
  plan: pour(cheese); pour(onion); pour(imitation_crab); mix
- span: [310, 334]
  sha: d1769a3ab3
  plan: scrape
- span: [338, 437]
  sha: 52b2174480
  plan: bake(25m); human
- span: [441, 512]
  sha: 4032659ca7
  plan: wait(20m)
