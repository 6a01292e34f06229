risec: train/103_Grandmas_Carrot_Cake
title: Grandmas Carrot Cake
ingredients:
- flour
- baking soda
- cinnamon
- sugar
- oil
- eggs
- vanilla
- pineapple
- carrots
- coconut
- walnuts
- butter
- buttermilk
sentences:
- span: [3, 49]
  sha: 5d45128f88
  plan: preheat(350F)
- span: [53, 76]
  sha: 3fe508667e
  plan: grease
- span: [80, 130]
  sha: dd7d50ee69
  plan: pour(flour); pour(baking_soda); pour(cinnamon); mix
- span: [134, 144]
  sha: 7c7766b6ff
  plan: place(mixing_bowl)
- span: [148, 205]
  sha: c7fe79065a
  plan: pour(sugar); pour(oil); mix
- span: [209, 266]
  sha: 17660255a3
  plan: pour(eggs); mix; pour(vanilla); mix
- span: [270, 320]
  sha: 9972d997f7
  plan: mix
- span: [324, 376]
  sha: ed232a450a
  plan: pour(pineapple); pour(carrots); pour(coconut); pour(walnuts); mix
- span: [380, 410]
  sha: 05c435a5ae
  plan: scrape
- span: [415, 532]
  sha: 53c5d872ff
  plan: bake(45m)
- span: [537, 590]
  sha: fa99249623
  plan: human
- span: [595, 671]
  sha: 29d5b3e7c2
  plan: pour(butter); pour(buttermilk); mix
- span: [676, 758]
  sha: 764de0f52d
  plan: human
- span: [763, 820]
  sha: 982d4e5727
  plan: scrape; cool
